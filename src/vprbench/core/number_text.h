#pragma once
// The one place numbers become text for people (tables, labels, messages); files keep full precision.
#include <string>

namespace vprbench {

// Shortest general form: "0.5", "1e+06", "95".
std::string number_text(double v);
// Fixed decimals: fixed_text(0.65466, 3) = "0.655".
std::string fixed_text(double v, int decimals);
// For files: the shortest text that reads back (strtod) to exactly `v`: "0.1", "1e-300", "nan", "inf", "-inf".
std::string exact_number_text(double v);

}  // namespace vprbench
