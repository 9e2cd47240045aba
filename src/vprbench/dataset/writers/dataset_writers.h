#pragma once
// The open table of dataset writers (`vprbench convert --to NAME`): each writes a loaded Dataset, whatever
// layout read it, into an empty folder in one of the field's layouts. One entry per file in this folder,
// declared in writers/entries.h and listed in dataset_writers.cc (docs/datasets.md, "Converting").
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "vprbench/dataset/dataset.h"

namespace vprbench {

struct DatasetWriteOptions {
  bool copy_images = false;  // copies instead of symbolic links to the source images (--copy)
};

struct DatasetWriter {
  std::string name;         // the --to value, e.g. "vprbench"
  std::string description;  // one line for `vprbench formats` and the docs
  std::string writes;       // what the output folder holds
  // Writes `dataset` into `out`, an existing empty folder, and returns how many images it linked or copied.
  // Throws vprbench::Error (one line naming the file or the dataset and the problem) when the dataset cannot
  // be written in this layout.
  std::function<std::size_t(const Dataset& dataset, const std::filesystem::path& out,
                            const DatasetWriteOptions& options)>
      write;
};

// All writers, in `vprbench formats` order.
const std::vector<DatasetWriter>& dataset_writers();

// The writer of that name; throws vprbench::Error "--to: no dataset writer named ... (known: ...)".
const DatasetWriter& dataset_writer_named(const std::string& name);

// VPR-Bench's ground_truth_new.npy: an object array (Q, 2) of [query index, list of ref indices], pickled as
// Python 2's numpy did (protocol 2, no global but numpy's reconstruction); a true negative is the list [-1],
// as in VPR-Bench's GardensPoint_TN. Written atomically.
void write_vprbench_ground_truth(const std::filesystem::path& file, const GroundTruth& ground_truth);

// ground_truth.csv as dataset/formats/csv_ground_truth.cc reads it: 'query,refs', then 'q,r1 r2 ...' for
// q = 0..Q-1; a true negative has no refs. Written atomically.
void write_csv_ground_truth(const std::filesystem::path& file, const GroundTruth& ground_truth);

// Puts `source` at `target` (parent folders created): a symbolic link to its absolute path, or a copy.
// Throws vprbench::Error naming the file on failure.
void place_dataset_image(const std::filesystem::path& source, const std::filesystem::path& target, bool copy);

// "0000042.jpg": the index zero-padded to at least 7 digits (as VPR-Bench's shipped datasets name images, so
// that sorting by name and by number agree) with the source's extension.
std::string indexed_image_name(std::size_t index, const std::filesystem::path& source);

}  // namespace vprbench
