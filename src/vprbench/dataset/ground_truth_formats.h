#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vprbench/dataset/ground_truth.h"
#include "vprbench/dataset/ground_truth_reading.h"
#include "vprbench/io/npy.h"

// The open table of ground-truth file formats. Each format is one entry in its own file under
// dataset/formats/, declared in formats/entries.h and listed in ground_truth_formats.cc; nothing else
// names a format, so adding one touches only those (docs/datasets.md, "Adding a dataset format").
namespace vprbench {

// A ground-truth file as the detectors see it. What a detector needs beyond the name is read on first
// use and kept, so the reader that accepts the file does not read it again.
class GroundTruthFile {
 public:
  explicit GroundTruthFile(std::filesystem::path path);

  const std::filesystem::path& path() const { return path_; }
  const std::string& extension() const { return extension_; }  // lower case with the dot: ".npy"
  // Up to the first 512 bytes, for formats known by a magic number or a header line.
  std::string_view head() const;
  // The file read as .npy (object arrays through the restricted unpickler). Throws read_npy's error, so a
  // file named .npy that cannot be read says why rather than "unknown format".
  const NpyArray& npy() const;

 private:
  std::filesystem::path path_;
  std::string extension_;
  mutable std::optional<std::string> head_;
  mutable std::optional<NpyArray> npy_;
};

struct GroundTruthFormat {
  std::string name;                     // e.g. "vprbench-npy"
  std::string description;              // one line for `vprbench formats`
  std::vector<std::string> file_names;  // what a dataset folder's ground truth is called in this format
  // Does this format read `file`? May throw the file's own read error (see GroundTruthFile::npy).
  std::function<bool(const GroundTruthFile& file)> detect;
  // The rows of `file`, each through `cleaner`; throws vprbench::Error naming the file on anything malformed.
  std::function<GroundTruth(const GroundTruthFile& file, ListCleaner& cleaner)> read;
};

// All ground-truth formats, in the order they are tried (detection and file names).
const std::vector<GroundTruthFormat>& ground_truth_formats();

// The first format whose detector accepts `file`; throws vprbench::Error "<file>: unknown ground-truth
// format (known: ...)" naming every format when none does.
const GroundTruthFormat& detect_ground_truth_format(const GroundTruthFile& file);

// The file names the formats look for in a dataset folder, in table order, each once.
std::vector<std::string> ground_truth_file_names();
// The same as one phrase for messages: "ground_truth_new.npy or ground_truth.csv".
std::string ground_truth_file_names_phrase();

// The first of ground_truth_file_names() that is a file in `dir`; empty when there is none.
std::filesystem::path ground_truth_file_in(const std::filesystem::path& dir);

}  // namespace vprbench
