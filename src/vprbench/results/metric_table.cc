#include "vprbench/results/metric_table.h"

#include <algorithm>
#include <stdexcept>

#include "vprbench/core/error.h"

namespace vprbench::results {

namespace {

MetricColumn stored(MetricId, std::string key, std::string label, std::string description,
                    MetricValue Metrics::*field) {
  MetricColumn c;
  c.key = std::move(key);
  c.label = std::move(label);
  c.description = std::move(description);
  c.field = field;
  c.get = [field](const RunRecord& r) { return r.metrics.*field; };
  return c;
}

// A timing figure; when absent, the reason names where the run's timing came from.
MetricColumn timing(std::string key, std::string label, std::string description,
                    std::optional<double> TechniqueTiming::*field) {
  MetricColumn c;
  c.key = std::move(key);
  c.label = std::move(label);
  c.description = std::move(description);
  c.direction = Direction::kLowerIsBetter;
  c.unit = Unit::kSeconds;
  c.get = [field](const RunRecord& r) {
    if (const auto& v = r.timing.*field) return MetricValue::of(*v);
    return MetricValue::undefined(r.timing.source.empty() ? "not measured" : "not measured (" + r.timing.source + ")");
  };
  return c;
}

MetricColumn descriptor_bytes() {
  MetricColumn c;
  c.key = "descriptor_bytes";
  c.label = "Descriptor size (per image)";
  c.description = "Memory of one image's descriptor (lower is better).";
  c.direction = Direction::kLowerIsBetter;
  c.unit = Unit::kBytes;
  c.get = [](const RunRecord& r) {
    if (!r.descriptor) return MetricValue::undefined("descriptor size unknown (precomputed data)");
    if (r.descriptor->bytes == 0)
      return MetricValue::undefined(r.descriptor->note.empty() ? "descriptor size not reported" : r.descriptor->note);
    return MetricValue::of(static_cast<double>(r.descriptor->bytes));
  };
  return c;
}

// Indexed by MetricId.
const std::vector<MetricColumn>& table() {
  static const std::vector<MetricColumn> rows = [] {
    std::vector<MetricColumn> t;
    t.push_back(stored(MetricId::kAucPr, "auc_pr", "AUC-PR",
                       "Area under the precision-recall curve (higher is better).", &Metrics::auc_pr));
    t.push_back(stored(MetricId::kAucRoc, "auc_roc", "AUC-ROC", "Area under the ROC curve (higher is better).",
                       &Metrics::auc_roc));
    t.push_back(stored(MetricId::kAccuracy, "accuracy", "Accuracy (P@100%R)",
                       "Fraction of queries whose best match is correct; true negatives count as the protocol says.",
                       &Metrics::accuracy));
    t.push_back(stored(MetricId::kRecallAt100Precision, "recall_at_100_precision", "R@100%P",
                       "Largest recall reached at 100% precision (higher is better).",
                       &Metrics::recall_at_100_precision));
    t.push_back(stored(MetricId::kRecallAt95Precision, "recall_at_95_precision", "R@95%P",
                       "Largest recall reached at 95% precision (higher is better).",
                       &Metrics::recall_at_95_precision));
    t.push_back(stored(MetricId::kExtendedPrecision, "extended_precision", "Extended precision (EP)",
                       "(P@R0 + R@100P) / 2, Ferrarini et al. 2020 (higher is better).", &Metrics::extended_precision));
    t.push_back(stored(MetricId::kF1Max, "f1_max", "max F1", "Largest F1 score over all thresholds (higher is better).",
                       &Metrics::f1_max));
    t.push_back(stored(MetricId::kMap, "map", "mAP", "Mean average precision over the ranked map (higher is better).",
                       &Metrics::map));
    t.push_back(stored(MetricId::kPcu, "pcu", "PCU",
                       "Performance-per-compute unit: P@100%R x log10(max t_e / t_e + 9) (higher is better).",
                       &Metrics::pcu));
    t.push_back(stored(MetricId::kRmf, "rmf", "RMF",
                       "Correct matches a real-time system still makes at the camera's frame rate (higher is better).",
                       &Metrics::rmf));
    t.push_back(
        stored(MetricId::kTmf, "tmf", "TMF", "Correct matches over all frames (higher is better).", &Metrics::tmf));
    t.push_back(timing("encode_s", "t_e: encoding time (ms per query image)",
                       "Mean time to compute one query descriptor (lower is better).",
                       &TechniqueTiming::encode_s_per_image));
    t.push_back(timing("match_s", "t_m: matching time (ms per query-reference pair)",
                       "Mean time to match one query against one reference (lower is better).",
                       &TechniqueTiming::match_s_per_pair));
    t.push_back(descriptor_bytes());
    return t;
  }();
  return rows;
}

}  // namespace

const std::vector<MetricColumn>& stored_metrics() {
  static const std::vector<MetricColumn> rows = [] {
    std::vector<MetricColumn> out;
    for (const auto& c : table())
      if (c.stored()) out.push_back(c);
    return out;
  }();
  return rows;
}

const MetricColumn& metric_column(MetricId id) { return table().at(static_cast<std::size_t>(id)); }

// RecallRate@N's key is this and N (recall_at_5 for N = 5).
const char* const kRecallAtPrefix = "recall_at_";

const std::string& recall_at_n_key() {
  static const std::string key = "recall_at_n";
  return key;
}

MetricColumn recall_at_column(int n) {
  const std::string text = std::to_string(n);
  MetricColumn c;
  c.key = kRecallAtPrefix + text;
  c.label = "RecallRate@" + text;
  c.description = "Fraction of queries with a correct reference among the " + text + " best-scoring references.";
  c.get = [n, text](const RunRecord& r) {
    const auto it = r.metrics.recall_at_n.find(n);
    if (it == r.metrics.recall_at_n.end()) return MetricValue::undefined("N = " + text + " not computed");
    return it->second;
  };
  return c;
}

const std::vector<MetricColumn>& leaderboard_columns() {
  static const std::vector<MetricColumn> columns = {metric_column(MetricId::kAucPr),
                                                    recall_at_column(1),
                                                    recall_at_column(5),
                                                    recall_at_column(10),
                                                    metric_column(MetricId::kExtendedPrecision),
                                                    metric_column(MetricId::kAucRoc),
                                                    metric_column(MetricId::kEncodeTime),
                                                    metric_column(MetricId::kMatchTime),
                                                    metric_column(MetricId::kDescriptorBytes)};
  return columns;
}

MetricColumn column_of(const MetricRef& ref) {
  return ref.recall_n > 0 ? recall_at_column(ref.recall_n) : metric_column(ref.id);
}

std::string short_label(const MetricRef& ref) {
  return ref.recall_n > 0 ? "R@" + std::to_string(ref.recall_n) : metric_column(ref.id).label;
}

MetricRef metric_ref_of_key(const std::string& key, const std::string& what) {
  std::string known;
  for (std::size_t i = 0; i < table().size(); ++i) {
    if (table()[i].key == key) return MetricRef::of(static_cast<MetricId>(i));
    known.append(known.empty() ? "" : ", ").append(table()[i].key);
  }
  const std::string prefix = kRecallAtPrefix;
  if (key.rfind(prefix, 0) == 0 && key.size() > prefix.size() && key.size() - prefix.size() <= 6 &&
      key.find_first_not_of("0123456789", prefix.size()) == std::string::npos && key[prefix.size()] != '0')
    return MetricRef::recall_at(std::stoi(key.substr(prefix.size())));
  throw Error(what + ": no metric '" + key + "' (known: " + known + ", " + prefix + "N)");
}

std::size_t index_of(const std::vector<MetricRef>& refs, const MetricRef& ref) {
  return static_cast<std::size_t>(std::find(refs.begin(), refs.end(), ref) - refs.begin());
}

}  // namespace vprbench::results
