#include "vprbench/dataset/ground_truth_formats.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <utility>

#include "vprbench/core/error.h"
#include "vprbench/dataset/formats/entries.h"

namespace vprbench {

namespace fs = std::filesystem;

const std::vector<GroundTruthFormat>& ground_truth_formats() {
  static const std::vector<GroundTruthFormat> entries = {
      vprbench_npy_ground_truth(),
      plain_npy_ground_truth(),
      csv_ground_truth(),
  };
  return entries;
}

GroundTruthFile::GroundTruthFile(fs::path path) : path_(std::move(path)), extension_(path_.extension().string()) {
  std::transform(extension_.begin(), extension_.end(), extension_.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
}

std::string_view GroundTruthFile::head() const {
  if (!head_) {
    std::ifstream in(path_, std::ios::binary);
    std::string bytes(512, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
    head_ = std::move(bytes);
  }
  return *head_;
}

const NpyArray& GroundTruthFile::npy() const {
  if (!npy_) npy_ = read_npy(path_, /*allow_objects=*/true);
  return *npy_;
}

const GroundTruthFormat& detect_ground_truth_format(const GroundTruthFile& file) {
  for (const auto& format : ground_truth_formats())
    if (format.detect(file)) return format;
  std::string names;
  for (const auto& format : ground_truth_formats()) names += (names.empty() ? "" : ", ") + format.name;
  throw Error(file.path().string() + ": unknown ground-truth format (known: " + names + "; see `vprbench formats`)");
}

std::vector<std::string> ground_truth_file_names() {
  std::vector<std::string> names;
  for (const auto& format : ground_truth_formats())
    for (const auto& name : format.file_names)
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  return names;
}

std::string ground_truth_file_names_phrase() {
  std::string phrase;
  for (const auto& name : ground_truth_file_names()) phrase += (phrase.empty() ? "" : " or ") + name;
  return phrase;
}

fs::path ground_truth_file_in(const fs::path& dir) {
  std::error_code ec;
  for (const auto& name : ground_truth_file_names())
    if (fs::is_regular_file(dir / name, ec)) return dir / name;
  return {};
}

}  // namespace vprbench
