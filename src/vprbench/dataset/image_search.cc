#include "vprbench/dataset/image_search.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>

#include "vprbench/core/error.h"
#include "vprbench/core/file_error.h"
#include "vprbench/io/text_fields.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

std::string lower_extension_of(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool is_vpr_methods_image(const fs::path& p) {
  const std::string ext = lower_extension_of(p);
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png";
}

bool is_frame_image(const fs::path& p) { return is_vpr_methods_image(p) || lower_extension_of(p) == ".bmp"; }

fs::path images_paths_file_of(const fs::path& folder) {
  fs::path f = folder;
  if (f.filename().empty()) f = f.parent_path();  // "DIR/database/" names the same list as "DIR/database"
  return fs::path(f.string() + "_images_paths.txt");
}

void require_image_search_folder(const fs::path& folder) {
  std::error_code ec;
  const auto status = fs::status(folder, ec);
  if (status.type() == fs::file_type::not_found) throw Error(folder.string() + ": folder does not exist");
  if (ec) throw Error(folder.string() + ": cannot open folder: " + describe_file_error(ec));
  if (!fs::is_directory(status)) throw Error(folder.string() + ": is not a folder of images");
}

std::vector<fs::path> read_images_paths_file(const fs::path& folder, const fs::path& list) {
  std::ifstream in(list);
  if (!in) throw Error(list.string() + ": cannot open the list of images");
  std::vector<fs::path> out;
  std::string line;
  while (std::getline(in, line)) {
    const auto name = trim_field(line);
    if (name.empty()) continue;
    out.push_back(folder / std::string(name));
  }
  if (out.empty()) throw Error(list.string() + ": the list of images is empty");
  // VPR-methods-evaluation checks the first path only; a missing image is named here whichever it is.
  for (const auto& p : out) {
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      throw Error(list.string() + ": lists " + p.string() + ", which is not an image file");
  }
  return out;
}

}  // namespace

std::vector<fs::path> list_images_like_vpr_methods_evaluation(const fs::path& folder) {
  const fs::path list = images_paths_file_of(folder);
  std::error_code ec;
  if (fs::exists(list, ec)) return read_images_paths_file(folder, list);
  require_image_search_folder(folder);
  std::vector<fs::path> out;
  for (fs::recursive_directory_iterator it(folder, fs::directory_options::follow_directory_symlink, ec), end;
       !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!name.empty() && name[0] == '.') {  // glob's "**" does not enter or list hidden entries
      std::error_code dir_error;
      if (it->is_directory(dir_error)) it.disable_recursion_pending();
      continue;
    }
    std::error_code file_error;
    if (is_vpr_methods_image(it->path()) && it->is_regular_file(file_error)) out.push_back(it->path());
  }
  if (ec) throw Error(folder.string() + ": cannot list folder: " + describe_file_error(ec));
  if (out.empty()) throw Error(folder.string() + ": no images (jpg, jpeg, png) in this folder or below");
  std::sort(out.begin(), out.end(), [](const fs::path& a, const fs::path& b) { return a.string() < b.string(); });
  return out;
}

std::vector<fs::path> list_images_in_frame_order(const fs::path& folder) {
  require_image_search_folder(folder);
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code file_error;
    if (is_frame_image(it->path()) && it->is_regular_file(file_error)) out.push_back(it->path());
  }
  if (ec) throw Error(folder.string() + ": cannot list folder: " + describe_file_error(ec));
  if (out.empty()) throw Error(folder.string() + ": no images (jpg, jpeg, png, bmp) in this folder");
  const auto integer_of = [](const fs::path& p) { return parse_integer(p.stem().string()); };
  const bool all_integers = std::all_of(out.begin(), out.end(), [&](const fs::path& p) {
    const auto v = integer_of(p);
    return v && *v >= 0;
  });
  if (all_integers)
    std::sort(out.begin(), out.end(),
              [&](const fs::path& a, const fs::path& b) { return *integer_of(a) < *integer_of(b); });
  else
    std::sort(out.begin(), out.end(), [](const fs::path& a, const fs::path& b) { return a.string() < b.string(); });
  return out;
}

fs::path first_image_name_in(const fs::path& folder) {
  std::error_code ec;
  const fs::path list = images_paths_file_of(folder);
  if (fs::exists(list, ec)) {
    std::ifstream in(list);
    std::string line;
    while (std::getline(in, line))
      if (!trim_field(line).empty()) return fs::path(std::string(trim_field(line)));
    return {};
  }
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (is_vpr_methods_image(it->path()) && it->path().filename().string()[0] != '.') return it->path();
  return {};
}

}  // namespace vprbench
