#include "vprbench/core/text_table.h"

#include <algorithm>
#include <cstddef>

namespace vprbench {

namespace {

std::size_t shown_width(const std::string& text) {
  std::size_t shown = 0;
  for (const unsigned char c : text) shown += (c & 0xC0) != 0x80;  // not a UTF-8 continuation byte
  return shown;
}

}  // namespace

std::string text_table(const std::vector<std::vector<std::string>>& rows, const std::string& indent) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    if (widths.size() < row.size()) widths.resize(row.size(), 0);
    for (std::size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], shown_width(row[i]));
  }
  std::string out;
  for (const auto& row : rows) {
    std::string line = indent;
    for (std::size_t i = 0; i < row.size(); ++i) line.append(row[i]).append(widths[i] + 2 - shown_width(row[i]), ' ');
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out.append(line).append("\n");
  }
  return out;
}

}  // namespace vprbench
