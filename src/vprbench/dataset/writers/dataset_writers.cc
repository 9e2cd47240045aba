#include "vprbench/dataset/writers/dataset_writers.h"

#include <cstdio>

#include "vprbench/core/error.h"
#include "vprbench/dataset/writers/entries.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/pickle_writer.h"

namespace vprbench {

namespace fs = std::filesystem;

const std::vector<DatasetWriter>& dataset_writers() {
  static const std::vector<DatasetWriter> entries = {
      vprbench_template_writer(),
      gmberton_writer(),
      csv_lists_writer(),
  };
  return entries;
}

const DatasetWriter& dataset_writer_named(const std::string& name) {
  std::string known;
  for (const auto& writer : dataset_writers()) {
    if (writer.name == name) return writer;
    known += (known.empty() ? "" : ", ") + writer.name;
  }
  throw Error("--to: no dataset writer named \"" + name + "\" (known: " + known + ")");
}

void write_vprbench_ground_truth(const fs::path& file, const GroundTruth& ground_truth) {
  std::vector<PyValue> items;
  items.reserve(2 * ground_truth.num_queries());
  for (std::size_t q = 0; q < ground_truth.num_queries(); ++q) {
    PyValue index;
    index.type = PyValue::Type::kInt;
    index.integer = static_cast<std::int64_t>(q);
    PyValue refs;
    refs.type = PyValue::Type::kList;
    const auto add_ref = [&refs](std::int64_t r) {
      auto v = std::make_shared<PyValue>();
      v->type = PyValue::Type::kInt;
      v->integer = r;
      refs.items.push_back(std::move(v));
    };
    if (ground_truth.is_true_negative(q)) add_ref(-1);  // the original's marker of a new place
    for (int r : ground_truth.refs[q]) add_ref(r);
    items.push_back(std::move(index));
    items.push_back(std::move(refs));
  }
  write_npy_object_array(file, {ground_truth.num_queries(), 2}, items);
}

void write_csv_ground_truth(const fs::path& file, const GroundTruth& ground_truth) {
  std::string text = "query,refs\n";
  for (std::size_t q = 0; q < ground_truth.num_queries(); ++q) {
    text.append(std::to_string(q)).push_back(',');
    for (std::size_t i = 0; i < ground_truth.refs[q].size(); ++i) {
      if (i) text.push_back(' ');
      text.append(std::to_string(ground_truth.refs[q][i]));
    }
    text.push_back('\n');
  }
  write_file_atomically(file, text);
}

void place_dataset_image(const fs::path& source, const fs::path& target, bool copy) {
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw Error(target.parent_path().string() + ": cannot create folder (" + ec.message() + ")");
  const fs::path absolute_source = fs::absolute(source, ec).lexically_normal();
  if (ec) throw Error(source.string() + ": cannot resolve the path (" + ec.message() + ")");
  if (copy)
    fs::copy_file(absolute_source, target, fs::copy_options::none, ec);
  else
    fs::create_symlink(absolute_source, target, ec);
  if (ec)
    throw Error(target.string() + ": cannot " + (copy ? "copy " : "link to ") + source.string() + " (" + ec.message() +
                ")");
}

std::string indexed_image_name(std::size_t index, const fs::path& source) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%07zu", index);
  std::string name = digits;
  name.append(source.extension().string());
  return name;
}

}  // namespace vprbench
