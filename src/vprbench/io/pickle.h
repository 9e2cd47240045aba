#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vprbench/io/npy.h"

namespace vprbench {

// A value rebuilt by the restricted unpickler. Only what numpy writes into .npy object arrays exists
// here; anything else in a pickle is refused with an error (nothing is ever executed).
struct PyValue {
  enum class Type { kNone, kBool, kInt, kFloat, kString, kBytes, kList, kTuple, kDict, kArray };
  Type type = Type::kNone;
  bool boolean = false;
  std::int64_t integer = 0;                     // kInt (values beyond int64 are refused)
  double number = 0.0;                          // kFloat
  std::string text;                             // kString (UTF-8) or kBytes
  std::vector<std::shared_ptr<PyValue>> items;  // kList, kTuple; kDict as key, value, key, value, ...
  std::shared_ptr<NpyArray> array;              // kArray (numpy.ndarray, or a numpy scalar as a 0-d array)

  bool is_number() const { return type == Type::kInt || type == Type::kFloat || type == Type::kBool; }
  double to_double() const;  // kInt/kFloat/kBool, or a 0-d numeric array; throws otherwise
};

// Unpickles `bytes` (protocols 0-5 as far as numpy uses them; Python 2 and 3 files; Python 2 str read
// as latin-1). Allowed globals: numpy.core.multiarray._reconstruct, numpy.ndarray, numpy.dtype,
// numpy.core.multiarray.scalar, (numpy._core.* spellings too), builtins/__builtin__ object-free
// containers as numpy writes them, _codecs.encode (Python 3 bytes of a Python 2 str). Any other global
// throws vprbench::Error "<name>: pickle refers to <module>.<name>, which vprbench refuses to load".
std::shared_ptr<PyValue> unpickle(std::span<const std::uint8_t> bytes, const std::string& name);

}  // namespace vprbench
