// libFuzzer target for the NPY reader and the restricted unpickler. Any input must end in a value or a
// vprbench::Error: another exception, a sanitizer report, a leak or a timeout is a bug. See fuzz/README.md.
#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_set>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"
#include "vprbench/io/pickle.h"

namespace {

// Touches every value once (the result is a DAG: shared objects are visited once, so this stays linear).
void walk(const vprbench::PyValue* v, std::unordered_set<const void*>& seen, double& sink) {
  if (!v || !seen.insert(v).second) return;
  try {
    sink += v->to_double();
  } catch (const vprbench::Error&) {
  }
  sink += static_cast<double>(v->text.size() + v->items.size());
  for (const auto& item : v->items) walk(item.get(), seen, sink);
  if (v->array && seen.insert(v->array.get()).second) {
    const vprbench::NpyArray& a = *v->array;
    if (a.is_numeric() && a.size() > 0) sink += a.as_double(a.size() - 1);
    for (const auto& item : a.objects) walk(item.get(), seen, sink);
  }
}

// Keeps the walk from being optimised away.
volatile double g_sink = 0;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  double local = 0;
  std::unordered_set<const void*> seen;
  try {
    const vprbench::NpyArray a = vprbench::parse_npy(bytes, "fuzz.npy", /*allow_objects=*/true);
    if (a.is_numeric() && a.size() > 0) local += a.as_double(0) + a.as_double(a.size() - 1);
    for (const auto& item : a.objects) walk(item.get(), seen, local);
  } catch (const vprbench::Error&) {
  }
  // The same bytes as a bare pickle, so that mutations reach the unpickler without a valid npy header.
  try {
    const auto v = vprbench::unpickle(bytes, "fuzz.pkl");
    seen.clear();
    walk(v.get(), seen, local);
  } catch (const vprbench::Error&) {
  }
  g_sink = local;
  return 0;
}
