#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace vprbench {

struct PyValue;  // io/pickle.h

// A numpy array read from a .npy file (v1, v2, v3) or rebuilt from a pickle.
struct NpyArray {
  enum class Kind { kBool, kInt, kUInt, kFloat, kComplex, kString, kObject };
  Kind kind = Kind::kFloat;
  std::size_t item_size = 8;       // bytes per element (numeric kinds)
  std::vector<std::size_t> shape;  // empty = a scalar
  bool fortran_order = false;
  std::string descr;  // the dtype as numpy writes it, e.g. "<f8", "|O"
  // Numeric payload, converted to host byte order and C order (fortran arrays are transposed on read).
  std::vector<std::uint8_t> data;
  // Object payload (kind == kObject), C order.
  std::vector<std::shared_ptr<PyValue>> objects;

  std::size_t size() const;  // number of elements (product of shape; 1 for a scalar)
  bool is_numeric() const { return kind != Kind::kObject && kind != Kind::kString && kind != Kind::kComplex; }
  // Element i as a double / int64 (numeric kinds only; throws vprbench::Error otherwise). Integers given
  // as floats (VPR-Bench's float64 index arrays) convert exactly; as_int64 throws on a non-integral float.
  double as_double(std::size_t i) const;
  std::int64_t as_int64(std::size_t i) const;
  std::vector<double> to_doubles() const;
  std::vector<float> to_floats() const;
};

// Reads a .npy file. `allow_objects` permits object arrays, decoded by the restricted unpickler (never
// executes anything). Throws vprbench::Error "<file>: <problem>" on a malformed header, truncated data,
// an unsupported dtype, or a refused pickle global.
NpyArray read_npy(const std::filesystem::path& file, bool allow_objects = true);
// The same from bytes already in memory; `name` is used in error messages.
NpyArray parse_npy(std::span<const std::uint8_t> bytes, const std::string& name, bool allow_objects = true);

// A numeric .npy read as float32, for descriptor matrices that can fill much of memory. A little-endian C-order
// float32 file is read in one call straight into `values` (no byte buffer, no per-element conversion); any
// other dtype or layout goes through read_npy. `values` is filled only for 2-d float arrays: the caller checks
// `is_float` and `shape` and words its own error. Throws vprbench::Error "<file>: <problem>" as read_npy does.
struct NpyFloatMatrix {
  std::vector<float> values;
  std::vector<std::size_t> shape;
  std::string descr;  // as stored, e.g. "<f4", "<f8", "<i8"
  std::size_t item_size = 4;
  bool is_float = false;
};
NpyFloatMatrix read_npy_float_matrix(const std::filesystem::path& file);
// An array already read (e.g. from an .npz) in the same form: `values` filled only for a 2-d float array.
NpyFloatMatrix float_matrix_of(const NpyArray& array);

// Shared by read_npy and the unpickler (io/pickle.cc), which rebuilds arrays from numpy's pickled state.
// An empty array of the numpy dtype `descr` ("<f8", ">u2", "|b1", "|O", "|S5", "<U3", "<c16"); throws
// vprbench::Error "<name>: unsupported dtype ..." for anything else (structured, datetime, f16). float16
// ("<f2") is kept as it is stored and widened exactly to float32 / float64 by as_double and to_floats.
NpyArray npy_array_of_dtype(const std::string& descr, const std::string& name);
// Sets `array.shape` and fills `array.data` from `raw` (exactly size() * item_size bytes, Fortran order when
// `fortran_order`), converted to host byte order and C order. Not for object arrays. Throws on a size mismatch.
void set_npy_payload(NpyArray& array, std::vector<std::size_t> shape, bool fortran_order, std::vector<std::uint8_t> raw,
                     const std::string& name);

// The NPY v1.0 magic, version, length and header (padded to 64 bytes) of a C-order array of dtype `descr`
// ("<f8", "|O"); the payload follows it. Throws vprbench::Error naming `name` when the header is too long.
std::string npy_v1_header(const std::string& descr, const std::vector<std::size_t>& shape, const std::string& name);

// Writes a float32 / float64 C-order array as NPY v1.0, atomically (temporary name, then rename).
void write_npy(const std::filesystem::path& file, const float* data, const std::vector<std::size_t>& shape);
void write_npy(const std::filesystem::path& file, const double* data, const std::vector<std::size_t>& shape);

}  // namespace vprbench
