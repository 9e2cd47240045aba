#include "vprbench/io/pickle.h"

#include "vprbench/core/error.h"

namespace vprbench {

// Placeholder until the restricted unpickler lands (issue 2): refuses every pickle.
std::shared_ptr<PyValue> unpickle(std::span<const std::uint8_t>, const std::string& name) {
  throw Error(name + ": pickled data is not supported yet");
}

double PyValue::to_double() const {
  throw Error("not a number");
}

}  // namespace vprbench
