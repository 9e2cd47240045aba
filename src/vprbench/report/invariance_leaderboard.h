#pragma once
// The invariance leaderboard: one table per variation set, one row per technique (in the document's order: the
// table is read across a row, not ranked) and, per axis, the area between the curves as "ABC / n" (n = the
// number of steps, the ideal), the limit as the step's value and unit ("none" when the technique never fails),
// the images missing on the axis and, under the vprbench protocol only, the original's shoelace value. The best
// ABC (highest) and the best limit (latest step; "none" beats every step) of each axis are bold; ties are all
// bold. Missing counts and the original's value are not ranked: the first is a fact of the set, the second is
// not a measure of separation (docs/metrics.md, "Invariance").
#include <cstddef>
#include <string>
#include <vector>

#include "vprbench/results/invariance_record.h"

namespace vprbench::report {

enum class InvarianceColumnKind { kAreaBetween, kLimit, kMissingImages, kShoelace };

struct InvarianceColumn {
  std::string axis, unit;
  std::size_t steps = 0;
  InvarianceColumnKind kind = InvarianceColumnKind::kAreaBetween;
};

struct InvarianceCell {
  std::string text;   // as shown: "11.84 / 16", "21 deg", "none", "0", "3.20"; empty when missing
  std::string title;  // the tooltip: the step of a limit, or why a value is missing
  bool missing = false;
  bool best = false;
};

struct InvarianceLeaderboard {
  results::VariationSetFacts set;
  std::string protocol;
  bool shoelace = false;                // the protocol is vprbench: a column per axis for the original's value
  std::vector<std::string> techniques;  // every technique of the document, in its order
  std::vector<InvarianceColumn> columns;
  std::vector<std::vector<InvarianceCell>> cells;  // [technique][column]
};

// `set` must name one of document.sets.
InvarianceLeaderboard build_invariance_leaderboard(const results::InvarianceDocument& document, const std::string& set);

// The table as an HTML fragment in a sideways-scrolling box (as the evaluation leaderboard), a two-row head
// (axis, then its columns), and, with the shoelace column, the footnote saying why the original's value
// differs. Every value cell carries data-set, data-technique, data-axis and data-column ("abc", "limit",
// "missing", "shoelace") attributes; best cells have class "best" and their text in <b>.
std::string invariance_leaderboard_html(const InvarianceLeaderboard& board, const std::string& id);

}  // namespace vprbench::report
