#pragma once
#include <stdexcept>
#include <string>

namespace vprbench {

// The one exception type for bad input and failed work. Its message is a single line that names the file
// (or spec, or option) and the problem, so the CLI can print it as is.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vprbench
