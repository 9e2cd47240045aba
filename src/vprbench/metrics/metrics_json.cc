#include "vprbench/metrics/metrics_json.h"

#include <cmath>
#include <string>

namespace vprbench {

namespace {

// JSON has no NaN or infinity: such a number is written as null (a threshold of -inf, say).
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json numbers(const std::vector<double>& values) {
  auto out = nlohmann::json::array();
  for (const double v : values) out.push_back(number(v));
  return out;
}

void put(nlohmann::json& out, nlohmann::json& undefined, const std::string& key, const MetricValue& value) {
  nlohmann::json* slot = &out[key];
  if (value.value && std::isfinite(*value.value)) {
    *slot = *value.value;
    return;
  }
  *slot = nullptr;
  undefined[key] = value.value ? "not a finite number" : (value.undefined_reason.empty() ? "not computed"
                                                                                          : value.undefined_reason);
}

}  // namespace

nlohmann::json metrics_to_json(const Metrics& m) {
  nlohmann::json out = nlohmann::json::object();
  nlohmann::json undefined = nlohmann::json::object();
  put(out, undefined, "auc_pr", m.auc_pr);
  put(out, undefined, "auc_roc", m.auc_roc);
  put(out, undefined, "accuracy", m.accuracy);
  nlohmann::json recall = nlohmann::json::object();
  nlohmann::json recall_undefined = nlohmann::json::object();
  for (const auto& [n, value] : m.recall_at_n) put(recall, recall_undefined, std::to_string(n), value);
  out["recall_at_n"] = recall;
  // An undefined RecallRate@N is named "recall_at_n.<N>" under "undefined".
  for (const auto& [n, why] : recall_undefined.items()) undefined["recall_at_n." + n] = why;
  put(out, undefined, "recall_at_100_precision", m.recall_at_100_precision);
  put(out, undefined, "recall_at_95_precision", m.recall_at_95_precision);
  put(out, undefined, "extended_precision", m.extended_precision);
  put(out, undefined, "f1_max", m.f1_max);
  put(out, undefined, "map", m.map);
  put(out, undefined, "pcu", m.pcu);
  put(out, undefined, "rmf", m.rmf);
  put(out, undefined, "tmf", m.tmf);
  if (!undefined.empty()) out["undefined"] = undefined;
  return out;
}

nlohmann::json curves_to_json(const Metrics& m) {
  nlohmann::json out = nlohmann::json::object();
  out["pr"] = {{"recall", numbers(m.pr.x)}, {"precision", numbers(m.pr.y)}, {"thresholds", numbers(m.pr.thresholds)}};
  if (!m.roc.x.empty())
    out["roc"] = {{"fpr", numbers(m.roc.x)}, {"tpr", numbers(m.roc.y)}, {"thresholds", numbers(m.roc.thresholds)}};
  nlohmann::json histogram = nlohmann::json::object();
  for (const auto& [gap, count] : m.tp_gap_histogram) histogram[std::to_string(gap)] = count;
  out["tp_gaps"] = {{"gaps", m.tp_gaps}, {"histogram", histogram}};
  return out;
}

}  // namespace vprbench
