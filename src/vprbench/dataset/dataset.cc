#include "vprbench/dataset/dataset.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset_layouts.h"

namespace vprbench {

namespace {

bool is_image_extension(std::string ext) {
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".bmp";
}

// The integer in a file stem such as "0000042" (any zero padding). Throws on anything else.
long long image_index(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  if (stem.empty() || stem.size() > 18 ||
      !std::all_of(stem.begin(), stem.end(), [](unsigned char c) { return std::isdigit(c); }))
    throw Error(file.string() +
                ": image name is not an integer (the VPR-Bench template names images 0.jpg, 1.jpg, ...)");
  return std::stoll(stem);
}

}  // namespace

std::vector<std::filesystem::path> list_images_by_index(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) throw Error(folder.string() + ": folder does not exist");
  std::map<long long, std::filesystem::path> by_index;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file() || !is_image_extension(entry.path().extension().string())) continue;
    const long long index = image_index(entry.path());
    const auto [it, inserted] = by_index.emplace(index, entry.path());
    if (!inserted)
      throw Error(entry.path().string() + ": same image index " + std::to_string(index) + " as " + it->second.string());
  }
  if (ec) throw Error(folder.string() + ": cannot list folder (" + ec.message() + ")");
  // Ground-truth rows are matched to images by position, so a gap would shift every later image against
  // its row (the original's silent misalignment). Indices must run without gaps from the first one.
  long long expected = by_index.empty() ? 0 : by_index.begin()->first;
  for (const auto& [index, path] : by_index) {
    if (index != expected)
      throw Error((folder / (std::to_string(expected) + path.extension().string())).string() +
                  ": image missing (indices jump from " + std::to_string(expected - 1) + " to " +
                  std::to_string(index) + "; images must be numbered without gaps)");
    ++expected;
  }
  std::vector<std::filesystem::path> files;
  files.reserve(by_index.size());
  for (auto& [index, path] : by_index) files.push_back(std::move(path));
  return files;
}

Dataset load_dataset(const std::filesystem::path& dir, const DatasetLoadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw Error(dir.string() + ": dataset folder does not exist");
  Dataset dataset;
  dataset.root = std::filesystem::absolute(dir).lexically_normal();
  dataset.name = dataset.root.filename().empty() ? dataset.root.parent_path().filename().string()
                                                 : dataset.root.filename().string();
  detect_dataset_layout(dir).load(dir, options, dataset);
  return dataset;
}

}  // namespace vprbench
