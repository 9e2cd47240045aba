// layout.json: any variation-quantified set, as a list of axes of quantified steps (docs/invariance.md has
// the schema). Read strictly: every problem is one line naming the file, the field ("axes[1].steps[4].same")
// and what is wrong. Keys this version does not know are ignored, so that a writer may add provenance.
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/dataset/variations/layouts/entries.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFileName = "layout.json";
constexpr const char* kFormat = "vprbench-variations";
constexpr int kVersion = 1;

bool detect_layout_json(const fs::path& dir) { return entry_exists(dir / kFileName); }

class Reader {
 public:
  explicit Reader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    std::string message = file_.string();
    message.append(": ");
    if (!where.empty()) message.append(where).append(": ");
    throw Error(message.append(problem));
  }

  // object[key], which must be there.
  const json& field(const json& object, const std::string& key, const std::string& where) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(where, "missing field \"" + key + "\"");
    return *it;
  }

  std::string string_at(const json& value, const std::string& where) const {
    if (!value.is_string()) fail(where, std::string("expected a string, found ").append(value.type_name()));
    return value.get<std::string>();
  }

  const json& array_at(const json& value, const std::string& where) const {
    if (!value.is_array()) fail(where, std::string("expected an array, found ").append(value.type_name()));
    return value;
  }

  const json& object_at(const json& value, const std::string& where) const {
    if (!value.is_object()) fail(where, std::string("expected an object, found ").append(value.type_name()));
    return value;
  }

  // A path relative to the set's folder, inside it: forward slashes, not absolute, no "..". Returned
  // normalised ("./a//b.png" -> "a/b.png") so that the same file is one image however it is spelt.
  std::string image_path_at(const json& value, const std::string& where) const {
    const std::string text = string_at(value, where);
    if (text.empty()) fail(where, "empty path");
    if (text.find('\\') != std::string::npos)
      fail(where, "\"" + text + "\" has a backslash (paths use forward slashes)");
    const fs::path path(text);
    if (path.is_absolute() || path.has_root_name() || path.has_root_directory())
      fail(where, "\"" + text + "\" is absolute (paths are relative to the folder of layout.json)");
    for (const auto& part : path)
      if (part == "..") fail(where, "\"" + text + "\" escapes the folder of layout.json (\"..\")");
    std::string normal = path.lexically_normal().generic_string();
    if (normal.empty() || normal == "." || normal.back() == '/') fail(where, "\"" + text + "\" names no file");
    return normal;
  }

 private:
  fs::path file_;
};

VariationStep read_step(const Reader& r, const json& value, const std::string& where) {
  r.object_at(value, where);
  VariationStep step;
  const json& number = r.field(value, "value", where);
  if (!number.is_number())
    r.fail(where + ".value", std::string("expected a number, found ").append(number.type_name()));
  step.value = number.get<double>();
  if (const auto it = value.find("label"); it != value.end()) step.label = r.string_at(*it, where + ".label");
  step.same_image = r.image_path_at(r.field(value, "same", where), where + ".same");
  step.different_image = r.image_path_at(r.field(value, "different", where), where + ".different");
  return step;
}

VariationAxis read_axis(const Reader& r, const json& value, const std::string& where) {
  r.object_at(value, where);
  VariationAxis axis;
  axis.name = r.string_at(r.field(value, "name", where), where + ".name");
  if (axis.name.empty()) r.fail(where + ".name", "empty axis name");
  axis.unit = r.string_at(r.field(value, "unit", where), where + ".unit");
  const json& steps = r.array_at(r.field(value, "steps", where), where + ".steps");
  if (steps.empty()) r.fail(where + ".steps", "axis \"" + axis.name + "\" has no steps");
  for (std::size_t i = 0; i < steps.size(); ++i)
    axis.steps.push_back(
        read_step(r, steps[i], std::string(where).append(".steps[").append(std::to_string(i)).append("]")));
  return axis;
}

void load_layout_json(const fs::path& dir, VariationSet& set) {
  const fs::path file = dir / kFileName;
  const Reader r(file);
  std::ifstream in(file, std::ios::binary);
  if (!in) r.fail("", "cannot open");
  json root;
  try {
    root = json::parse(in);
  } catch (const json::parse_error& e) {
    r.fail("", std::string("not valid JSON (").append(e.what()).append(")"));
  }
  r.object_at(root, "");

  const std::string format = r.string_at(r.field(root, "format", ""), "format");
  if (format != kFormat) r.fail("format", "\"" + format + "\" is not \"" + kFormat + "\"");
  const json& version = r.field(root, "version", "");
  if (!version.is_number_integer())
    r.fail("version", std::string("expected an integer, found ").append(version.type_name()));
  if (version.get<long long>() != kVersion)
    r.fail("version", std::string("version ")
                          .append(version.dump())
                          .append(" is not supported (this vprbench reads version ")
                          .append(std::to_string(kVersion))
                          .append(")"));
  // "name" describes the set for people; the set is named by its folder, as every layout names it, so that
  // a copy of a folder under another name is another set.
  if (const auto it = root.find("name"); it != root.end()) r.string_at(*it, "name");
  set.keyframe = r.image_path_at(r.field(root, "keyframe", ""), "keyframe");

  const json& axes = r.array_at(r.field(root, "axes", ""), "axes");
  if (axes.empty()) r.fail("axes", "no axes");
  std::set<std::string> names;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::string where = std::string("axes[").append(std::to_string(i)).append("]");
    VariationAxis axis = read_axis(r, axes[i], where);
    if (!names.insert(axis.name).second) r.fail(where + ".name", "axis \"" + axis.name + "\" appears twice");
    set.axes.push_back(std::move(axis));
  }
}

}  // namespace

VariationLayout layout_json_layout() {
  return {"layout.json",
          "any variation-quantified set: a keyframe and axes of (value, same-place image, different-place image) "
          "steps",
          "a layout.json file (format \"vprbench-variations\", version 1; schema in docs/invariance.md)",
          detect_layout_json, load_layout_json};
}

}  // namespace vprbench
