#pragma once
// The ground-truth sweep (`vprbench gt-sweep`, docs/gt-sweep.md): the same scores measured against ground truths
// of growing tolerance, and how stable the ranking of the techniques stays. No I/O: the pipeline evaluates every
// technique once (pipeline/gt_sweep.cc) and hands the score matrices here.
//
// Ground truth at tolerance k (frames), for query q of Q and reference r of R:
//   centre diagonal:  GT_k(q) = { r : |r - q| <= k }                       (needs Q == R: aligned traversals)
//   centre given:     GT_k(q) = { r : |r - g| <= k for some g in GT(q) }   clipped to 0..R-1; empty stays empty
// Swapped orientation (references as queries): scores S'(r, q) = S(q, r), GT'(r) = { q : r in GT(q) }, then the
// same construction on GT' with Q and R exchanged.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/core/timing.h"
#include "vprbench/dataset/ground_truth.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/results/gt_sweep_record.h"
#include "vprbench/search/score_matrix.h"

namespace vprbench::analysis {

enum class GtCentre { kDiagonal, kGiven };

// "diagonal" or "given"; anything else throws vprbench::Error naming --centre and the choices.
GtCentre parse_gt_centre(const std::string& text);
const char* gt_centre_name(GtCentre centre);

// "--tolerance" text: comma-separated non-negative integers and inclusive ranges A..B ("0..5", "0,2,4", "0..2,5"),
// in the order given. Throws vprbench::Error naming --tolerance on an empty list, a bad number, a range whose
// start is after its end, a repeated value, or more than kMaxGtTolerances values.
std::vector<int> parse_tolerances(const std::string& text);
constexpr std::size_t kMaxGtTolerances = 1000;

GroundTruth diagonal_ground_truth(std::size_t num_queries, std::size_t num_refs, int k);
GroundTruth widened_ground_truth(const GroundTruth& given, std::size_t num_refs, int k);
// Per reference (0..num_refs-1), the queries whose set holds it.
GroundTruth inverted_ground_truth(const GroundTruth& given, std::size_t num_refs);
ScoreMatrix transposed_scores(const ScoreMatrix& scores);

// The ground truth of one level: the given one for an empty tolerance, else built around `centre`. Throws
// vprbench::Error for the diagonal when Q != R (saying why and suggesting --centre given).
GroundTruth sweep_ground_truth(const GroundTruth& given, std::size_t num_refs, GtCentre centre,
                               std::optional<int> tolerance);

// The `recorded` metrics of `scores` against `gt`, through search/ (rank_queries) and metrics/ (compute_metrics)
// exactly as an eval computes them, read through the metric table.
results::GtSweepScores sweep_scores(const ScoreMatrix& scores, const GroundTruth& gt, const TechniqueTiming& timing,
                                    const MetricsOptions& metrics, std::size_t depth,
                                    const std::vector<results::MetricRef>& recorded);

struct GtSweepTechniqueInput {
  std::string name;                     // unique
  const ScoreMatrix* scores = nullptr;  // Q x R in this orientation
  TechniqueTiming timing;
};

struct GtSweepSettings {
  GtCentre centre = GtCentre::kDiagonal;
  std::vector<int> tolerances;
  MetricsOptions metrics;
  std::size_t depth = 20;  // top refs kept per query: at least the largest RecallRate@N
  // The metrics recorded per technique and level, and the position among them of the one ranked by.
  std::vector<results::MetricRef> recorded = results::GtSweepDocument{}.metrics;
  std::size_t rank_by = 0;
};

// The levels of one orientation (the given ground truth, then each tolerance) with their ground-truth facts and
// no scores yet; throws vprbench::Error when the diagonal needs Q == R.
results::GtSweepOrientation gt_sweep_skeleton(const std::string& name, const GroundTruth& given, std::size_t num_refs,
                                              const GtSweepSettings& settings);
// Appends one technique's scores at every level (so that a caller may drop each score matrix once it is swept).
// Throws vprbench::Error when the matrix is not Q x R of the orientation.
void gt_sweep_add_technique(results::GtSweepOrientation& orientation, const GtSweepTechniqueInput& input,
                            const GroundTruth& given, const GtSweepSettings& settings);

// One orientation: the given ground truth, then every tolerance, every technique, and the rank stability.
// Throws vprbench::Error when a matrix does not match the ground truth or the diagonal needs Q == R.
results::GtSweepOrientation sweep_orientation(const std::string& name, const std::vector<GtSweepTechniqueInput>& inputs,
                                              const GroundTruth& given, std::size_t num_refs,
                                              const GtSweepSettings& settings);

// Fills every level's stability from the values of `metric`, each technique's values[rank] (levels[0] must be the
// given ground truth): tau-b between the given ground truth's ranking and each level's, and the best technique(s)
// by the metric's direction.
void fill_rank_stability(results::GtSweepOrientation& orientation, const std::vector<std::string>& names,
                         std::size_t rank, const results::MetricRef& metric);

}  // namespace vprbench::analysis
