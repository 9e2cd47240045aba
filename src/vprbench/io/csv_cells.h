#pragma once
// CSV cells as RFC 4180 (and pandas) write them, for every tidy CSV of results/ (summary.csv, sweep.csv,
// gt_sweep.csv, timing.csv): a text cell is quoted when it holds a comma, a quote or a line break, with a quote
// doubled inside; a reader splits a line honouring those quotes.
#include <optional>
#include <string>
#include <vector>

namespace vprbench {

std::string csv_cell(const std::string& text);

// The cells of one line (a trailing '\r' of a CRLF file dropped); nullopt when a quoted cell is left open.
std::optional<std::vector<std::string>> split_csv_line(const std::string& line);

}  // namespace vprbench
