#include "vprbench/analysis/gt_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <optional>
#include <set>

#include "vprbench/core/error.h"
#include "vprbench/io/text_fields.h"
#include "vprbench/metrics/statistics/kendall_tau.h"
#include "vprbench/results/metric_table.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/search/soft_exclusion.h"

namespace vprbench::analysis {

namespace {

[[noreturn]] void gt_sweep_tolerance_error(const std::string& text, const std::string& what) {
  std::string message = "--tolerance '";
  message.append(text).append("': ").append(what);
  throw Error(message);
}

int gt_sweep_tolerance_value(const std::string& text, std::string_view field) {
  const auto v = parse_integer(trim_field(field));
  if (!v) {
    std::string what = "'";
    what.append(field).append("' is not a whole number (expected e.g. 0..5 or 0,1,3)");
    gt_sweep_tolerance_error(text, what);
  }
  if (*v < 0 || *v > 1000000)
    gt_sweep_tolerance_error(text, std::to_string(*v) + " is out of range (a tolerance is 0 to 1000000 frames)");
  return static_cast<int>(*v);
}

std::string gt_sweep_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out.append(i ? ", " : "").append(names[i]);
  return out;
}

// The value of the ranking metric (values[rank]) of technique t at a level: undefined where it is not there.
const MetricValue& gt_sweep_rank_value(const results::GtSweepLevel& level, std::size_t t, std::size_t rank) {
  static const MetricValue none;
  return t < level.scores.size() && rank < level.scores[t].values.size() ? level.scores[t].values[rank] : none;
}

std::vector<std::string> gt_sweep_top(const results::GtSweepLevel& level, const std::vector<std::string>& names,
                                      std::size_t rank, bool higher_is_better) {
  std::optional<double> best;
  for (std::size_t t = 0; t < level.scores.size(); ++t) {
    const auto& v = gt_sweep_rank_value(level, t, rank).value;
    if (v && (!best || (higher_is_better ? *v > *best : *v < *best))) best = v;
  }
  std::vector<std::string> top;
  if (!best) return top;
  for (std::size_t t = 0; t < level.scores.size(); ++t) {
    const auto& v = gt_sweep_rank_value(level, t, rank).value;
    if (v && *v == *best) top.push_back(names[t]);
  }
  return top;
}

MetricValue gt_sweep_tau(const results::GtSweepLevel& given, const results::GtSweepLevel& level,
                         const std::vector<std::string>& names, std::size_t rank, const std::string& label) {
  if (names.size() < 2) return MetricValue::undefined("fewer than 2 techniques (a rank correlation needs at least 2)");
  std::vector<double> x, y;
  std::vector<std::string> missing;
  for (std::size_t t = 0; t < names.size(); ++t) {
    const auto& a = gt_sweep_rank_value(given, t, rank);
    const auto& b = gt_sweep_rank_value(level, t, rank);
    if (!a.value || !b.value || std::isnan(*a.value) || std::isnan(*b.value)) {
      missing.push_back(names[t]);
      continue;
    }
    x.push_back(*a.value);
    y.push_back(*b.value);
  }
  if (!missing.empty())
    return MetricValue::undefined(label + " undefined for " + gt_sweep_names(missing) +
                                  (level.tolerance ? " at tolerance " + level.tolerance_text() + " or" : "") +
                                  " at the given ground truth");
  const double tau = stats::kendall_tau_b(x, y);
  if (std::isnan(tau)) {
    const bool given_tied = std::all_of(x.begin(), x.end(), [&](double v) { return v == x.front(); });
    return MetricValue::undefined(
        "every technique has the same " + label + " " +
        (given_tied ? "at the given ground truth" : "at tolerance " + level.tolerance_text()) + " (tau-b is 0 / 0)");
  }
  return MetricValue::of(tau);
}

std::size_t gt_sweep_pairs(const GroundTruth& gt) {
  std::size_t n = 0;
  for (const auto& refs : gt.refs) n += refs.size();
  return n;
}

}  // namespace

GtCentre parse_gt_centre(const std::string& text) {
  if (text == "diagonal") return GtCentre::kDiagonal;
  if (text == "given") return GtCentre::kGiven;
  std::string message = "--centre '";
  message.append(text).append(
      "': expected diagonal (the ground truth of query q is refs q-k..q+k) or given (the dataset's ground truth "
      "widened by k)");
  throw Error(message);
}

const char* gt_centre_name(GtCentre centre) { return centre == GtCentre::kDiagonal ? "diagonal" : "given"; }

std::vector<int> parse_tolerances(const std::string& text) {
  if (trim_field(text).empty()) gt_sweep_tolerance_error(text, "no tolerance given (expected e.g. 0..5 or 0,1,3)");
  std::vector<int> out;
  std::set<int> seen;
  const auto add = [&](int k) {
    if (!seen.insert(k).second) gt_sweep_tolerance_error(text, std::to_string(k) + " is listed twice");
    if (out.size() >= kMaxGtTolerances)
      gt_sweep_tolerance_error(text, "more than " + std::to_string(kMaxGtTolerances) + " tolerances");
    out.push_back(k);
  };
  for (const auto& part : split_fields(text, ',')) {
    const std::string_view field = trim_field(part);
    if (field.empty()) gt_sweep_tolerance_error(text, "an empty item between commas");
    const auto dots = field.find("..");
    if (dots == std::string_view::npos) {
      add(gt_sweep_tolerance_value(text, field));
      continue;
    }
    const int a = gt_sweep_tolerance_value(text, field.substr(0, dots));
    const int b = gt_sweep_tolerance_value(text, field.substr(dots + 2));
    if (a > b) {
      std::string what = "the range ";
      what.append(field).append(" starts after it ends (write the smaller value first)");
      gt_sweep_tolerance_error(text, what);
    }
    if (static_cast<std::size_t>(b - a) >= kMaxGtTolerances)
      gt_sweep_tolerance_error(text, "more than " + std::to_string(kMaxGtTolerances) + " tolerances");
    for (int k = a; k <= b; ++k) add(k);
  }
  return out;
}

GroundTruth diagonal_ground_truth(std::size_t num_queries, std::size_t num_refs, int k) {
  GroundTruth gt;
  gt.refs.resize(num_queries);
  const auto r_max = static_cast<std::int64_t>(num_refs) - 1;
  for (std::size_t q = 0; q < num_queries; ++q) {
    const auto lo = std::max<std::int64_t>(0, static_cast<std::int64_t>(q) - k);
    const auto hi = std::min<std::int64_t>(r_max, static_cast<std::int64_t>(q) + k);
    for (auto r = lo; r <= hi; ++r) gt.refs[q].push_back(static_cast<int>(r));
  }
  return gt;
}

GroundTruth widened_ground_truth(const GroundTruth& given, std::size_t num_refs, int k) {
  GroundTruth gt;
  gt.refs.resize(given.refs.size());
  const auto r_max = static_cast<std::int64_t>(num_refs) - 1;
  for (std::size_t q = 0; q < given.refs.size(); ++q) {
    // The sets are sorted, so the widened intervals come in order: merge them as they come.
    auto& out = gt.refs[q];
    for (const int g : given.refs[q]) {
      const auto lo = std::max<std::int64_t>(0, std::int64_t{g} - k);
      const auto hi = std::min<std::int64_t>(r_max, std::int64_t{g} + k);
      for (auto r = std::max<std::int64_t>(lo, out.empty() ? lo : std::int64_t{out.back()} + 1); r <= hi; ++r)
        out.push_back(static_cast<int>(r));
    }
  }
  return gt;
}

GroundTruth inverted_ground_truth(const GroundTruth& given, std::size_t num_refs) {
  GroundTruth gt;
  gt.refs.resize(num_refs);
  // Queries visited in order, so every new set comes out sorted and unique.
  for (std::size_t q = 0; q < given.refs.size(); ++q)
    for (const int r : given.refs[q])
      if (r >= 0 && static_cast<std::size_t>(r) < num_refs) gt.refs[r].push_back(static_cast<int>(q));
  // Soft pairs are symmetric too: query q soft for ref r is ref r soft for query q.
  if (!given.soft_refs.empty()) {
    gt.soft_refs.resize(num_refs);
    for (std::size_t q = 0; q < given.soft_refs.size(); ++q)
      for (const int r : given.soft_refs[q])
        if (r >= 0 && static_cast<std::size_t>(r) < num_refs) gt.soft_refs[r].push_back(static_cast<int>(q));
  }
  return gt;
}

ScoreMatrix transposed_scores(const ScoreMatrix& scores) {
  ScoreMatrix out(scores.cols, scores.rows);
  for (std::size_t q = 0; q < scores.rows; ++q)
    for (std::size_t r = 0; r < scores.cols; ++r) out.at(r, q) = scores.at(q, r);
  return out;
}

GroundTruth sweep_ground_truth(const GroundTruth& given, std::size_t num_refs, GtCentre centre,
                               std::optional<int> tolerance) {
  if (!tolerance) return given;
  GroundTruth gt;
  if (centre == GtCentre::kGiven) {
    gt = widened_ground_truth(given, num_refs, *tolerance);
  } else {
    if (given.num_queries() != num_refs)
      throw Error("--centre diagonal: the dataset has " + std::to_string(given.num_queries()) + " queries but " +
                  std::to_string(num_refs) +
                  " references; the diagonal (ref q for query q) only means the same place on frame-aligned "
                  "traversals of equal length; use --centre given to widen the dataset's own ground truth instead");
    gt = diagonal_ground_truth(given.num_queries(), num_refs, *tolerance);
  }
  // The dataset's soft refs (--soft-radius, --soft-tolerance) stay soft at every level, but for those that the
  // level has made positives.
  if (!given.soft_refs.empty()) {
    gt.soft_refs.resize(gt.refs.size());
    for (std::size_t q = 0; q < gt.refs.size() && q < given.soft_refs.size(); ++q)
      std::set_difference(given.soft_refs[q].begin(), given.soft_refs[q].end(), gt.refs[q].begin(), gt.refs[q].end(),
                          std::back_inserter(gt.soft_refs[q]));
  }
  return gt;
}

results::GtSweepScores sweep_scores(const ScoreMatrix& scores, const GroundTruth& gt, const TechniqueTiming& timing,
                                    const MetricsOptions& metrics, std::size_t depth,
                                    const std::vector<results::MetricRef>& recorded) {
  // Soft refs count neither way, as in an eval (pipeline/evaluate_one.cc): ranked below every other ref, from a copy.
  std::optional<ScoreMatrix> moved;
  if (!gt.soft_refs.empty()) {
    moved = scores;
    move_soft_refs_to_bottom(*moved, gt.soft_refs);
  }
  const auto rankings = rank_queries(moved ? *moved : scores, gt, depth);
  results::RunRecord record;
  record.metrics = compute_metrics(rankings, gt, scores.cols, timing, metrics);
  record.timing = timing;
  results::GtSweepScores out;
  for (const auto& metric : recorded) out.values.push_back(results::column_of(metric).get(record));
  return out;
}

results::GtSweepOrientation gt_sweep_skeleton(const std::string& name, const GroundTruth& given, std::size_t num_refs,
                                              const GtSweepSettings& settings) {
  results::GtSweepOrientation out;
  out.name = name;
  out.num_queries = given.num_queries();
  out.num_refs = num_refs;
  std::vector<std::optional<int>> tolerances{std::nullopt};
  tolerances.insert(tolerances.end(), settings.tolerances.begin(), settings.tolerances.end());
  for (const auto& tolerance : tolerances) {
    const GroundTruth gt = sweep_ground_truth(given, num_refs, settings.centre, tolerance);
    results::GtSweepLevel level;
    level.tolerance = tolerance;
    level.gt_pairs = gt_sweep_pairs(gt);
    level.true_negatives = gt.num_true_negatives();
    out.levels.push_back(std::move(level));
  }
  return out;
}

void gt_sweep_add_technique(results::GtSweepOrientation& orientation, const GtSweepTechniqueInput& input,
                            const GroundTruth& given, const GtSweepSettings& settings) {
  if (!input.scores || input.scores->rows != orientation.num_queries || input.scores->cols != orientation.num_refs)
    throw Error("gt-sweep: technique '" + input.name + "' has " +
                (input.scores ? std::to_string(input.scores->rows) + " x " + std::to_string(input.scores->cols)
                              : std::string("no")) +
                " scores for a ground truth of " + std::to_string(orientation.num_queries) + " queries x " +
                std::to_string(orientation.num_refs) + " refs (" + orientation.name + " orientation)");
  for (auto& level : orientation.levels) {
    const GroundTruth gt = sweep_ground_truth(given, orientation.num_refs, settings.centre, level.tolerance);
    level.scores.push_back(
        sweep_scores(*input.scores, gt, input.timing, settings.metrics, settings.depth, settings.recorded));
  }
}

results::GtSweepOrientation sweep_orientation(const std::string& name, const std::vector<GtSweepTechniqueInput>& inputs,
                                              const GroundTruth& given, std::size_t num_refs,
                                              const GtSweepSettings& settings) {
  results::GtSweepOrientation out = gt_sweep_skeleton(name, given, num_refs, settings);
  std::vector<std::string> names;
  for (const auto& in : inputs) {
    gt_sweep_add_technique(out, in, given, settings);
    names.push_back(in.name);
  }
  fill_rank_stability(out, names, settings.rank_by, settings.recorded.at(settings.rank_by));
  return out;
}

void fill_rank_stability(results::GtSweepOrientation& orientation, const std::vector<std::string>& names,
                         std::size_t rank, const results::MetricRef& metric) {
  auto& levels = orientation.levels;
  if (levels.empty()) return;
  const results::MetricColumn column = results::column_of(metric);
  const bool higher = column.direction == results::Direction::kHigherIsBetter;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    auto& s = levels[i].stability;
    s.tau_b = gt_sweep_tau(levels.front(), levels[i], names, rank, column.label);
    s.top = gt_sweep_top(levels[i], names, rank, higher);
    s.top_changed_vs_given = i > 0 && s.top != levels.front().stability.top;
    s.top_changed_vs_previous =
        i > 1 ? std::optional<bool>(s.top != levels[i - 1].stability.top) : std::optional<bool>();
  }
}

}  // namespace vprbench::analysis
