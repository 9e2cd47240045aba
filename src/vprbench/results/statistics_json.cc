#include "vprbench/results/statistics_json.h"

#include <cmath>
#include <limits>

#include "vprbench/core/error.h"
#include "vprbench/results/json_reader.h"
#include "vprbench/results/json_values.h"

namespace vprbench::results {

namespace {

using nlohmann::json;

// The shared strict vocabulary, plus a p-value.
struct StatisticsReader : StrictJsonReader {
  using StrictJsonReader::StrictJsonReader;
  double probability(const json& parent, const std::string& key, const std::string& where) const {
    const double p = number(parent, key, where);
    if (!std::isnan(p) && (p < 0.0 || p > 1.0)) fail(key_path(where, key), "expected a p-value in [0, 1]");
    return p;
  }
  // All 64 bits of a seed (above the signed range that count() takes).
  std::uint64_t seed(const json& parent, const std::string& key, const std::string& where) const {
    const json& v = at(parent, key, where);
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
      fail(key_path(where, key), "expected a non-negative integer");
    return v.get<std::uint64_t>();
  }
};

}  // namespace

json intervals_to_json(const MetricIntervals& intervals) {
  json out = json::object();
  for (const auto& [key, interval] : intervals)
    out[key] = {{"lower", json_number(interval.lower)},
                {"upper", json_number(interval.upper)},
                {"replicates", interval.replicates}};
  return out;
}

MetricIntervals intervals_from_json(const json& value, const std::string& source, const std::string& where) {
  const StatisticsReader r{source};
  if (!value.is_object()) r.fail(where, "expected an object of {\"lower\", \"upper\", \"replicates\"}");
  MetricIntervals out;
  for (const auto& [key, interval] : value.items()) {
    const std::string at = where + "." + key;
    MetricInterval m{r.number(interval, "lower", at), r.number(interval, "upper", at),
                     static_cast<std::size_t>(r.count(interval, "replicates", at))};
    if (m.lower > m.upper) r.fail(at, "lower is above upper");
    out[key] = m;
  }
  return out;
}

json statistics_to_json(const StatisticsRecord& statistics) {
  json datasets = json::array();
  for (const auto& d : statistics.datasets) {
    json paired = json::array();
    for (const auto& t : d.paired)
      paired.push_back({{"a", t.a},
                        {"b", t.b},
                        {"metric", t.metric},
                        {"difference", json_number(t.difference)},
                        {"lower", json_number(t.lower)},
                        {"upper", json_number(t.upper)},
                        {"p_value", json_number(t.p_value)},
                        {"p_holm", json_number(t.p_holm)},
                        {"replicates", t.replicates}});
    json mcnemar = json::array();
    for (const auto& t : d.mcnemar)
      mcnemar.push_back({{"a", t.a},
                         {"b", t.b},
                         {"a_only", t.a_only},
                         {"b_only", t.b_only},
                         {"p_value", json_number(t.p_value)},
                         {"p_holm", json_number(t.p_holm)}});
    datasets.push_back({{"dataset", d.dataset},
                        {"queries", d.queries},
                        {"block_length", d.block_length},
                        {"paired", std::move(paired)},
                        {"mcnemar", std::move(mcnemar)}});
  }
  return {{"method", statistics.method},
          {"replicates", statistics.replicates},
          {"seed", statistics.seed},
          {"confidence", statistics.confidence},
          {"block_length_rule", statistics.block_length_rule},
          {"datasets", std::move(datasets)}};
}

StatisticsRecord statistics_from_json(const json& value, const std::string& source, const std::string& where) {
  const StatisticsReader r{source};
  if (!value.is_object()) r.fail(where, "expected an object");
  StatisticsRecord out;
  out.method = r.name(value, "method", where);
  out.replicates = static_cast<std::size_t>(r.count(value, "replicates", where));
  out.seed = r.seed(value, "seed", where);
  out.confidence = r.number(value, "confidence", where);
  if (!(out.confidence > 0.0 && out.confidence < 1.0)) r.fail(where + ".confidence", "expected a number in (0, 1)");
  out.block_length_rule = r.name(value, "block_length_rule", where);
  const json& datasets = r.array(value, "datasets", where);
  for (std::size_t i = 0; i < datasets.size(); ++i) {
    const std::string dw = where + ".datasets[" + std::to_string(i) + "]";
    DatasetStatistics d;
    d.dataset = r.name(datasets[i], "dataset", dw);
    d.queries = static_cast<std::size_t>(r.count(datasets[i], "queries", dw));
    d.block_length = static_cast<std::size_t>(r.count(datasets[i], "block_length", dw));
    const json& paired = r.array(datasets[i], "paired", dw);
    for (std::size_t k = 0; k < paired.size(); ++k) {
      const std::string pw = dw + ".paired[" + std::to_string(k) + "]";
      d.paired.push_back({r.name(paired[k], "a", pw), r.name(paired[k], "b", pw), r.name(paired[k], "metric", pw),
                          r.number(paired[k], "difference", pw), r.number(paired[k], "lower", pw),
                          r.number(paired[k], "upper", pw), r.probability(paired[k], "p_value", pw),
                          r.probability(paired[k], "p_holm", pw),
                          static_cast<std::size_t>(r.count(paired[k], "replicates", pw))});
    }
    const json& mcnemar = r.array(datasets[i], "mcnemar", dw);
    for (std::size_t k = 0; k < mcnemar.size(); ++k) {
      const std::string mw = dw + ".mcnemar[" + std::to_string(k) + "]";
      d.mcnemar.push_back({r.name(mcnemar[k], "a", mw), r.name(mcnemar[k], "b", mw),
                           static_cast<std::int64_t>(r.count(mcnemar[k], "a_only", mw)),
                           static_cast<std::int64_t>(r.count(mcnemar[k], "b_only", mw)),
                           r.probability(mcnemar[k], "p_value", mw), r.probability(mcnemar[k], "p_holm", mw)});
    }
    out.datasets.push_back(std::move(d));
  }
  return out;
}

}  // namespace vprbench::results
