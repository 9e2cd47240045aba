#include "vprbench/dataset/dataset.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "vprbench/core/error.h"
#include "vprbench/core/file_error.h"
#include "vprbench/dataset/dataset_layouts.h"
#include "vprbench/dataset/formats/entries.h"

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
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status folder_status = fs::status(folder, ec);
  if (folder_status.type() == fs::file_type::not_found) throw Error(folder.string() + ": folder does not exist");
  if (ec) throw Error(folder.string() + ": cannot open folder: " + describe_file_error(ec));
  if (fs::is_regular_file(folder_status)) throw Error(folder.string() + ": is a file, not a folder of images");
  if (!fs::is_directory(folder_status)) throw Error(folder.string() + ": is not a folder of images");
  std::map<long long, fs::path> by_index;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& path = it->path();
    if (!is_image_extension(path.extension().string())) continue;
    // Anything named like an image must be one: skipping a directory "5.jpg" or a dangling link would
    // report a gap in the numbering instead of the real fault.
    std::error_code status_error;
    const fs::file_status status = it->status(status_error);  // follows symbolic links
    if (status_error) {
      std::error_code link_error;
      if (status.type() == fs::file_type::not_found && it->is_symlink(link_error))
        throw Error(path.string() + ": broken symbolic link (its target does not exist)");
      throw Error(path.string() + ": cannot read: " + describe_file_error(status_error));
    }
    if (fs::is_directory(status)) throw Error(path.string() + ": is a directory, not an image");
    if (!fs::is_regular_file(status)) throw Error(path.string() + ": is not a regular file, not an image");
    const long long index = image_index(path);
    const auto [known, inserted] = by_index.emplace(index, path);
    if (!inserted)
      throw Error(path.string() + ": same image index " + std::to_string(index) + " as " + known->second.string());
  }
  if (ec) throw Error(folder.string() + ": cannot list folder: " + describe_file_error(ec));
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

bool entry_exists(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::symlink_status(path, ec).type() != std::filesystem::file_type::not_found;
}

std::filesystem::path loose_dataset_root(const std::filesystem::path& database_dir,
                                         const std::filesystem::path& queries_dir) {
  namespace fs = std::filesystem;
  const fs::path db = fs::absolute(database_dir).lexically_normal(), q = fs::absolute(queries_dir).lexically_normal();
  const auto without_slash = [](const fs::path& p) { return p.filename().empty() ? p.parent_path() : p; };
  const fs::path a = without_slash(db).parent_path(), b = without_slash(q).parent_path();
  fs::path common;
  for (auto ia = a.begin(), ib = b.begin(); ia != a.end() && ib != b.end() && *ia == *ib; ++ia, ++ib) common /= *ia;
  return common;
}

namespace {

Dataset load_loose_gmberton(const std::filesystem::path& root, const DatasetLoadOptions& options) {
  namespace fs = std::filesystem;
  if (options.database_dir.empty() || options.queries_dir.empty())
    throw Error("--database and --queries: give both loose folders (database images and query images)");
  for (const fs::path& dir : {options.database_dir, options.queries_dir}) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw Error(dir.string() + ": is not a folder of images");
  }
  Dataset dataset;
  dataset.root = root.empty() ? loose_dataset_root(options.database_dir, options.queries_dir)
                              : fs::absolute(root).lexically_normal();
  const auto without_slash = [](const fs::path& p) {
    const fs::path n = fs::absolute(p).lexically_normal();
    return n.filename().empty() ? n.parent_path() : n;
  };
  const fs::path db = without_slash(options.database_dir), q = without_slash(options.queries_dir);
  dataset.name = db.parent_path() == q.parent_path() && !db.parent_path().filename().empty()
                     ? db.parent_path().filename().string()
                     : db.filename().string() + "+" + q.filename().string();
  dataset.load_options = options;
  const DatasetLayout& layout = dataset_layout_named("gmberton");
  dataset.layout = layout.name;
  check_ground_truth_flags(layout, options, options.database_dir);
  try {
    load_gmberton_folders(options.database_dir, options.queries_dir, options, dataset);
    dataset.ground_truth_notes.back() += "; read from the loose folders --database " + options.database_dir.string() +
                                         " --queries " + options.queries_dir.string();
  } catch (const fs::filesystem_error& e) {
    throw Error((e.path1().empty() ? options.database_dir : e.path1()).string() + ": " + describe_file_error(e.code()));
  }
  return dataset;
}

}  // namespace

Dataset load_dataset(const std::filesystem::path& dir, const DatasetLoadOptions& options) {
  namespace fs = std::filesystem;
  if (!options.database_dir.empty() || !options.queries_dir.empty()) return load_loose_gmberton(dir, options);
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (status.type() == fs::file_type::not_found) throw Error(dir.string() + ": dataset folder does not exist");
  if (ec) throw Error(dir.string() + ": cannot open dataset folder: " + describe_file_error(ec));
  if (!fs::is_directory(status)) throw Error(dir.string() + ": is not a folder (a dataset is a folder)");
  Dataset dataset;
  dataset.root = fs::absolute(dir).lexically_normal();
  dataset.name = dataset.root.filename().empty() ? dataset.root.parent_path().filename().string()
                                                 : dataset.root.filename().string();
  dataset.load_options = options;
  try {
    const DatasetLayout& layout =
        options.format.empty() ? detect_dataset_layout(dir) : dataset_layout_named(options.format);
    dataset.layout = layout.name;
    check_ground_truth_flags(layout, options, dir);
    layout.load(dir, options, dataset);
  } catch (const fs::filesystem_error& e) {
    // The throwing std::filesystem calls of the layouts and readers (a symbolic-link loop where a file
    // is looked up): the path and the cause, not "internal error: filesystem error".
    throw Error((e.path1().empty() ? dir : e.path1()).string() + ": " + describe_file_error(e.code()));
  }
  return dataset;
}

std::string settle_map_size(Dataset& dataset, std::size_t num_refs) {
  if (dataset.num_refs != 0) return {};
  DatasetLoadOptions options = dataset.load_options;
  options.num_refs_hint = num_refs;
  dataset = load_dataset(dataset.root, options);
  return ground_truth_cleaning_warning(dataset.ground_truth_report, dataset.num_refs);
}

}  // namespace vprbench
