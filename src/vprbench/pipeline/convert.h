#pragma once
// `vprbench convert --from DIR --to NAME --out OUT`: loads DIR through any dataset layout (dataset/dataset_layouts.h)
// and writes it with a dataset writer (dataset/writers/dataset_writers.h) into OUT, with convert.json saying how
// OUT was made. OUT is filled as a hidden folder beside it and renamed into place, so an interrupted or failed
// conversion leaves no half-written folder.
#include <filesystem>
#include <string>

#include "vprbench/dataset/dataset.h"

namespace vprbench::pipeline {

struct ConvertOptions {
  std::filesystem::path from, out;
  DatasetLoadOptions load;  // --format and the other dataset flags
  std::string to;           // a writer's name: vprbench, gmberton, csv
  bool copy_images = false;
  bool force = false;   // replace an OUT that an earlier convert wrote (it holds convert.json)
  std::string command;  // the command line, for convert.json
};

struct ConvertSummary {
  std::filesystem::path out;
  std::string source_layout, to;
  std::size_t queries = 0, refs = 0, true_negatives = 0, images_placed = 0;
};

// Throws vprbench::Error (one line) when OUT is a file, is not empty (without --force, or with it on a folder
// that convert did not write), lies inside the source, the source cannot be read, --to names no writer, or
// the writer cannot represent the source.
ConvertSummary convert_dataset(const ConvertOptions& options);

}  // namespace vprbench::pipeline
