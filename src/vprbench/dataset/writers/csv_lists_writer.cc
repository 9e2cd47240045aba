// --to csv: plain-text lists for tools of any language. database.txt and queries.txt name the source images
// (absolute paths, one per line, line i = index i), ground_truth.csv holds the ground truth by those indices
// in the format dataset/formats/csv_ground_truth.cc reads. No image is linked or copied.
#include "vprbench/core/error.h"
#include "vprbench/dataset/writers/entries.h"
#include "vprbench/io/atomic_file.h"

namespace vprbench {

namespace {

std::string csv_lists_image_list(const std::vector<std::filesystem::path>& images) {
  std::string text;
  for (const auto& image : images) {
    std::error_code ec;
    const std::string path = std::filesystem::absolute(image, ec).lexically_normal().string();
    if (ec) throw Error(image.string() + ": cannot resolve the path (" + ec.message() + ")");
    if (path.find_first_of("\n\r") != std::string::npos)
      throw Error(image.string() + ": the image's path holds a line break, which a list of lines cannot carry");
    text.append(path).push_back('\n');
  }
  return text;
}

std::size_t write_csv_lists(const Dataset& dataset, const std::filesystem::path& out, const DatasetWriteOptions&) {
  if (dataset.has_images()) {
    write_file_atomically(out / "database.txt", csv_lists_image_list(dataset.ref_images));
    write_file_atomically(out / "queries.txt", csv_lists_image_list(dataset.query_images));
  }
  write_csv_ground_truth(out / "ground_truth.csv", dataset.ground_truth);
  return 0;
}

}  // namespace

DatasetWriter csv_lists_writer() {
  return {"csv", "image lists and ground_truth.csv, for tools of any language",
          "database.txt and queries.txt (the source images' absolute paths, line i = index i) and ground_truth.csv",
          write_csv_lists};
}

}  // namespace vprbench
