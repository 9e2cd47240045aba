// VPR-Bench's ground_truth_new.npy: a pickled object array of shape (Q, 2), rows [query index, refs],
// decoded by the restricted unpickler (io/pickle.h), which never runs anything from the file.
#include <cmath>

#include "vprbench/core/error.h"
#include "vprbench/dataset/formats/entries.h"
#include "vprbench/io/pickle.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

// An integer ref index from a pickled value: int, bool, integral float, or a numpy integer scalar.
std::int64_t index_of(const PyValue& v, const fs::path& file, std::size_t row) {
  const auto where = "row " + std::to_string(row) + ": ";
  switch (v.type) {
    case PyValue::Type::kInt:
      return v.integer;
    case PyValue::Type::kFloat:
      if (std::isfinite(v.number) && v.number == std::floor(v.number) && std::fabs(v.number) < 9.007199254740992e15)
        return static_cast<std::int64_t>(v.number);
      fail_file(file, where + "ref index " + std::to_string(v.number) + " is not an integer");
    case PyValue::Type::kArray:
      if (v.array && v.array->shape.empty() && v.array->is_numeric()) {
        try {
          return v.array->as_int64(0);
        } catch (const Error& e) {
          fail_file(file, where + e.what());
        }
      }
      break;
    default:
      break;
  }
  fail_file(file, where + "ground-truth list holds something other than integer ref indices");
}

// The ref indices of one row's second column: a list, tuple, ndarray, or a lone integer.
std::vector<std::int64_t> indices_of(const PyValue& v, const fs::path& file, std::size_t row) {
  std::vector<std::int64_t> out;
  if (v.type == PyValue::Type::kList || v.type == PyValue::Type::kTuple) {
    out.reserve(v.items.size());
    for (const auto& item : v.items) {
      if (!item) fail_file(file, "row " + std::to_string(row) + ": empty item");
      out.push_back(index_of(*item, file, row));
    }
    return out;
  }
  if (v.type == PyValue::Type::kArray && v.array && !v.array->shape.empty()) {
    const NpyArray& a = *v.array;
    if (a.shape.size() != 1) fail_file(file, "row " + std::to_string(row) + ": ref index array is not 1-d");
    if (!a.is_numeric())
      fail_file(file, "row " + std::to_string(row) + ": ref index array of dtype '" + a.descr + "' is not numeric");
    for (std::size_t i = 0; i < a.size(); ++i) {
      try {
        out.push_back(a.as_int64(i));
      } catch (const Error& e) {
        fail_file(file, "row " + std::to_string(row) + ": " + e.what());
      }
    }
    return out;
  }
  out.push_back(index_of(v, file, row));
  return out;
}

GroundTruth read_object_array(const GroundTruthFile& source, ListCleaner& cleaner) {
  const NpyArray& a = source.npy();
  const fs::path& file = source.path();
  // VPR-Bench: (Q, 2) rows [query index (unused), refs]. A (Q,) array of ref lists is accepted too.
  std::size_t stride = 0;
  if (a.shape.size() == 2 && a.shape[1] == 2)
    stride = 2;
  else if (a.shape.size() == 1)
    stride = 1;
  else
    fail_file(
        file, "object array of shape " + [&] {
          std::string s = "(";
          for (auto d : a.shape) s += std::to_string(d) + ",";
          return s + ")";
        }() + " is not VPR-Bench ground truth (expected (Q, 2) rows [query, refs])");
  GroundTruth gt;
  const std::size_t q = a.shape[0];
  if (a.objects.size() != q * stride) fail_file(file, "object array holds fewer items than its shape");
  gt.refs.reserve(q);
  for (std::size_t i = 0; i < q; ++i) {
    const auto& value = a.objects[i * stride + stride - 1];
    if (!value) fail_file(file, "row " + std::to_string(i) + ": missing refs");
    gt.refs.push_back(cleaner.clean(i, indices_of(*value, file, i), /*minus_one_is_padding=*/false));
  }
  return gt;
}

bool is_object_npy(const GroundTruthFile& file) {
  return file.extension() == ".npy" && file.npy().kind == NpyArray::Kind::kObject;
}

}  // namespace

GroundTruthFormat vprbench_npy_ground_truth() {
  return {"vprbench-npy",
          "VPR-Bench's pickled (Q, 2) object array, rows [query, list of refs]; a (Q,) array of lists is read too",
          {"ground_truth_new.npy"},
          is_object_npy,
          read_object_array};
}

}  // namespace vprbench
