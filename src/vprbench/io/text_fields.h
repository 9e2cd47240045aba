#pragma once
// Fields of the small text formats we read (CSV ground truth, per-query CSV, summary.csv): one strict
// parser for each kind of field, so every reader accepts and refuses the same things.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vprbench {

// Without leading/trailing spaces, tabs and a trailing '\r'.
std::string_view trim_field(std::string_view s);
// The whole of `s` as a decimal integer (an optional leading '+'), or nothing.
std::optional<std::int64_t> parse_integer(std::string_view s);
// The whole of `s` as a number ("nan", "inf" too), or nothing.
std::optional<double> parse_number(std::string_view s);
// Splits on `separator`; a trailing separator gives a last empty field ("a,b," -> a, b, "").
std::vector<std::string> split_fields(const std::string& line, char separator = ',');

}  // namespace vprbench
