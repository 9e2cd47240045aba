#pragma once
// The figures of an invariance analysis: one per variation set and axis, with every technique run on that set.
// x is the step's quantity in the axis unit, y the score on the common scale (the keyframe against itself
// scores 1). Each technique draws, in its colour (its position in InvarianceDocument::techniques(), as in the
// evaluation figures), the same-place curve solid and the different-place curve dashed, and a diamond at its
// limit (the first step where place A no longer outscores every place-B image). The legend names each
// technique with its ABC / n, then what the line styles and marks mean.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "vprbench/report/plots/chart.h"
#include "vprbench/results/invariance_record.h"

namespace vprbench::report {

// An axis of a set as its runs report it: the first run holding it gives the unit and the number of steps.
struct InvarianceAxisKey {
  std::string name, unit;
  std::size_t steps = 0;
};

// The axes of `set` in order of first appearance over its runs (empty when the set has no run).
std::vector<InvarianceAxisKey> invariance_axes(const results::InvarianceDocument& document, const std::string& set);

// "yaw (deg)", or just "yaw" for an axis without a unit.
std::string axis_with_unit(const std::string& axis, const std::string& unit);

plots::Figure invariance_figure(const results::InvarianceDocument& document, const std::string& set,
                                const std::string& axis);

struct InvarianceFigureFile {
  std::string set, axis, title;
  std::filesystem::path png, svg;
};

// Draws every set × axis figure as FIGURES/invariance_<set>_<axis>.png and .svg (file-safe names, unique within
// the document), in set order, then axis order.
std::vector<InvarianceFigureFile> write_invariance_figures(const results::InvarianceDocument& document,
                                                           const std::filesystem::path& figures);

}  // namespace vprbench::report
