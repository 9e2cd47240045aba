#pragma once
// A plain-text table for the console: columns padded to their widest cell (in code points, so "—" and
// accented names pad like one character each), two spaces apart, trailing spaces trimmed.
#include <string>
#include <vector>

namespace vprbench {

// One line per row, each prefixed with `indent`; rows may differ in length.
std::string text_table(const std::vector<std::vector<std::string>>& rows, const std::string& indent = "");

}  // namespace vprbench
