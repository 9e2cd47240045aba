// A plain integer .npy: (Q,) one ref per query, or (Q, K) padded with -1.
#include "vprbench/core/error.h"
#include "vprbench/dataset/formats/entries.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

GroundTruth read_numeric_array(const GroundTruthFile& source, ListCleaner& cleaner) {
  const NpyArray& a = source.npy();
  const fs::path& file = source.path();
  if (a.kind == NpyArray::Kind::kBool || !a.is_numeric())
    fail_file(file, "ground-truth array of dtype '" + a.descr + "' is not integer ref indices");
  if (a.shape.empty() || a.shape.size() > 2)
    fail_file(file, "ground-truth array must be (Q,) or (Q, K), not " + std::to_string(a.shape.size()) + "-d");
  GroundTruth gt;
  const std::size_t q = a.shape[0];
  const std::size_t k = a.shape.size() == 2 ? a.shape[1] : 1;
  gt.refs.reserve(q);
  std::vector<std::int64_t> row(k);
  for (std::size_t i = 0; i < q; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      try {
        row[j] = a.as_int64(i * k + j);
      } catch (const Error& e) {
        fail_file(file, "row " + std::to_string(i) + ": " + e.what());
      }
    }
    gt.refs.push_back(cleaner.clean(i, row, /*minus_one_is_padding=*/true));
  }
  return gt;
}

// Any array that is not of objects: a wrong dtype then gets the reader's error naming it.
bool is_plain_npy(const GroundTruthFile& file) {
  return file.extension() == ".npy" && file.npy().kind != NpyArray::Kind::kObject;
}

}  // namespace

GroundTruthFormat plain_npy_ground_truth() {
  return {"plain-npy",
          "an integer array: (Q,) one ref per query, or (Q, K) padded with -1",
          {"ground_truth_new.npy"},
          is_plain_npy,
          read_numeric_array};
}

}  // namespace vprbench
