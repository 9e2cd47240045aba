#pragma once
// The record of a ground-truth sweep (`vprbench gt-sweep`): every technique's scores on one dataset, evaluated
// once, then scored again against ground truths of growing tolerance (around the diagonal, or the dataset's own
// ground truth widened), in the given orientation and optionally with queries and references swapped; and, per
// tolerance, how stable the ranking of the techniques is. analysis/gt_sweep.h fills it, results/gt_sweep_json and
// results/gt_sweep_csv write and read it, report/gt_sweep_section renders it. Same provenance header as
// results.json.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vprbench/metrics/metrics.h"
#include "vprbench/results/run_record.h"

#include "vprbench/results/metric_table.h"
#include "vprbench/results/provenance.h"

namespace vprbench::results {

// What the sweep reports for one technique against one ground truth: one value per metric of
// GtSweepDocument::metrics, in that order.
struct GtSweepScores {
  std::vector<MetricValue> values;
};

// Kendall's tau-b and the top technique at one ground truth, against the orientation's given ground truth, both by
// the metric GtSweepDocument::rank_by.
struct GtSweepStability {
  MetricValue tau_b;             // undefined (with the reason) for < 2 techniques, an undefined AUC-PR, all tied
  std::vector<std::string> top;  // the technique(s) best by rank_by (several on a tie); empty: none defined
  // vs the tolerance listed before; undefined (null in gt_sweep.json) for the given GT and the first k, which have none
  std::optional<bool> top_changed_vs_previous;
  bool top_changed_vs_given = false;  // vs the given ground truth (false for the given GT itself)
};

// One ground truth of the sweep: the dataset's own (tolerance empty) or the one built at tolerance k.
struct GtSweepLevel {
  std::optional<int> tolerance;       // empty = the given ground truth
  std::size_t gt_pairs = 0;           // (query, ref) pairs in the ground truth
  std::size_t true_negatives = 0;     // queries with an empty set
  std::vector<GtSweepScores> scores;  // aligned with GtSweepDocument::techniques
  GtSweepStability stability;

  std::string tolerance_text() const;  // "given" or "k"
};

// "original": the dataset's queries against its references; "swapped": the references as queries against the
// queries as the map (scores transposed, ground truth inverted).
struct GtSweepOrientation {
  std::string name;
  std::size_t num_queries = 0, num_refs = 0;
  std::vector<GtSweepLevel> levels;  // the given ground truth first, then each tolerance in sweep order
};

struct GtSweepDocument : Provenance {
  // false while techniques are still being added (or when the sweep was interrupted: --resume finishes it); the
  // levels' stability is filled only once it is true.
  bool complete = false;
  std::string dataset_name, dataset_path, ground_truth_file;
  std::size_t num_queries = 0, num_refs = 0;  // of the dataset as given
  std::string centre;                         // "diagonal" | "given"
  std::vector<int> tolerances;                // in sweep order
  bool swap = false;
  // The metrics each level holds per technique, and the one the techniques are ranked by (one of them).
  std::vector<MetricRef> metrics{MetricRef::of(MetricId::kAucPr), MetricRef::recall_at(1), MetricRef::recall_at(5),
                                 MetricRef::of(MetricId::kExtendedPrecision)};
  MetricRef rank_by = MetricRef::of(MetricId::kAucPr);
  std::vector<TechniqueFacts> techniques;        // display names unique in the document
  std::vector<GtSweepOrientation> orientations;  // "original", then "swapped" with --swap

  const GtSweepOrientation* find(const std::string& orientation) const;  // nullptr when absent
  std::size_t rank_by_index() const { return index_of(metrics, rank_by); }
};

}  // namespace vprbench::results
