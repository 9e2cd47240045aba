#include "vprbench/dataset/variations/variation_layouts.h"

#include <system_error>

#include "vprbench/core/error.h"
#include "vprbench/core/file_error.h"
#include "vprbench/dataset/variations/layouts/entries.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

// "a, b and c"
std::string and_list(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += i + 1 == items.size() ? " and " : ", ";
    text += items[i];
  }
  return text;
}

// The folder's own name, also for "dir/" and ".".
std::string folder_name(const fs::path& dir) {
  fs::path normal = fs::absolute(dir).lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();
  return normal.filename().string();
}

const VariationLayout& layout_named(const std::string& name) {
  std::vector<std::string> names;
  for (const auto& layout : variation_layouts()) {
    if (layout.name == name) return layout;
    names.push_back(layout.name);
  }
  std::string message = "unknown variation-set layout '";
  message.append(name).append("' (known: ").append(and_list(names)).append(")");
  throw Error(message);
}

const VariationLayout& detect_layout(const fs::path& dir) {
  std::vector<const VariationLayout*> fits;
  for (const auto& layout : variation_layouts())
    if (layout.detect(dir)) fits.push_back(&layout);
  if (fits.size() == 1) return *fits.front();
  if (fits.empty()) {
    std::string known;
    for (const auto& layout : variation_layouts()) {
      if (!known.empty()) known += "; ";
      known.append(layout.name).append(": ").append(layout.looks_for);
    }
    throw Error(dir.string() + ": no known variation-set layout fits this folder (" + known + ")");
  }
  // Two readings of one folder would give two different analyses: refuse to guess.
  std::vector<std::string> names;
  for (const auto* layout : fits) names.push_back(layout->name);
  throw Error(dir.string() + ": fits more than one variation-set layout (" + and_list(names) +
              "); name one with --layout or remove the files of the other");
}

void check_keyframe(const VariationSet& set) {
  const fs::path file = set.resolve(set.keyframe);
  std::error_code error;
  const auto status = fs::status(file, error);
  if (status.type() == fs::file_type::not_found) throw Error(file.string() + ": keyframe not found");
  if (error) throw Error(file.string() + ": keyframe cannot be read (" + describe_file_error(error) + ")");
  if (!fs::is_regular_file(status)) throw Error(file.string() + ": keyframe is not a file");
}

}  // namespace

const std::vector<VariationLayout>& variation_layouts() {
  static const std::vector<VariationLayout> entries = {
      pointfeatures_layout(),
      qut_multilane_layout(),
      mit_multiillum_layout(),
      layout_json_layout(),
  };
  return entries;
}

VariationSet load_variation_set(const fs::path& dir, const std::string& layout) {
  // The layout name is checked first: a typo in it is the user's first problem whatever the folder holds.
  const VariationLayout* chosen = layout.empty() ? nullptr : &layout_named(layout);
  std::error_code error;
  const auto status = fs::status(dir, error);
  if (status.type() == fs::file_type::not_found) throw Error(dir.string() + ": variation set folder not found");
  if (error) throw Error(dir.string() + ": cannot be read (" + describe_file_error(error) + ")");
  if (!fs::is_directory(status)) throw Error(dir.string() + ": is not a folder (a variation set is a folder)");
  if (!chosen) chosen = &detect_layout(dir);

  VariationSet set;
  set.root = dir;
  set.name = folder_name(dir);
  set.layout = chosen->name;
  chosen->load(dir, set);
  check_keyframe(set);
  return set;
}

}  // namespace vprbench
