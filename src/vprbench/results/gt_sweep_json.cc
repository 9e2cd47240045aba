#include "vprbench/results/gt_sweep_json.h"

#include <cmath>
#include <fstream>
#include <set>
#include <utility>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/results/json_reader.h"
#include "vprbench/results/json_values.h"
#include "vprbench/results/metric_table.h"

namespace vprbench::results {

namespace {

using nlohmann::json;

const char* const kGtSweepFormat = "vprbench-gt-sweep";
constexpr int kGtSweepVersion = 1;
const char* const kGtSweepTauKey = "kendall_tau_b";

// ---- writing ----

// value -> number; undefined (or not finite) -> null, and its reason into `undefined`.
void gt_sweep_put_metric(json& out, json& undefined, const std::string& key, const MetricValue& v) {
  if (v.value && std::isfinite(*v.value)) {
    out[key] = *v.value;
    return;
  }
  out[key] = nullptr;
  undefined[key] = v.value ? std::string("not a finite number") : v.undefined_reason;
}

// An entry's metrics are keyed as in the metric table (results.json spells them the same).
json gt_sweep_level_to_json(const GtSweepLevel& level, const GtSweepDocument& d) {
  json entries = json::array();
  for (std::size_t t = 0; t < level.scores.size(); ++t) {
    json e = {{"name", t < d.techniques.size() ? d.techniques[t].name : std::string()}};
    json undefined = json::object();
    for (std::size_t m = 0; m < d.metrics.size(); ++m)
      gt_sweep_put_metric(e, undefined, column_of(d.metrics[m]).key,
                          m < level.scores[t].values.size() ? level.scores[t].values[m] : MetricValue{});
    e["undefined"] = std::move(undefined);
    entries.push_back(std::move(e));
  }
  json stability = json::object();
  json tau_undefined = json::object();
  gt_sweep_put_metric(stability, tau_undefined, kGtSweepTauKey, level.stability.tau_b);
  stability["undefined"] = std::move(tau_undefined);
  stability["top"] = level.stability.top;
  stability["top_changed_vs_previous"] =
      level.stability.top_changed_vs_previous ? json(*level.stability.top_changed_vs_previous) : json(nullptr);
  stability["top_changed_vs_given"] = level.stability.top_changed_vs_given;
  return {{"tolerance", level.tolerance ? json(*level.tolerance) : json(nullptr)},
          {"gt_pairs", level.gt_pairs},
          {"true_negatives", level.true_negatives},
          {"techniques", std::move(entries)},
          {"stability", std::move(stability)}};
}

json gt_sweep_to_json(const GtSweepDocument& d) {
  json metric_keys = json::array();
  for (const auto& m : d.metrics) metric_keys.push_back(column_of(m).key);
  json techniques = json::array();
  for (const auto& t : d.techniques) techniques.push_back({{"name", t.name}, {"spec", t.spec}});
  json orientations = json::array();
  for (const auto& o : d.orientations) {
    json levels = json::array();
    for (const auto& l : o.levels) levels.push_back(gt_sweep_level_to_json(l, d));
    orientations.push_back(
        {{"name", o.name}, {"queries", o.num_queries}, {"refs", o.num_refs}, {"levels", std::move(levels)}});
  }
  json out = {{"format", kGtSweepFormat},
              {"version", kGtSweepVersion},
              {"dataset",
               {{"name", d.dataset_name},
                {"path", d.dataset_path},
                {"ground_truth_file", d.ground_truth_file},
                {"queries", d.num_queries},
                {"refs", d.num_refs}}},
              {"centre", d.centre},
              {"tolerances", d.tolerances},
              {"swap", d.swap},
              {"complete", d.complete},
              {"metrics", metric_keys},
              {"rank_by", column_of(d.rank_by).key},
              {"techniques", std::move(techniques)},
              {"orientations", std::move(orientations)}};
  provenance_to_json(d, out);
  return out;
}

// ---- reading ----

// Every key the writer writes is required. Errors name the file and the JSON path of the problem:
// "file: orientations[0].levels[2].techniques[1].<metric key>: expected a number or null".
struct GtSweepReader : StrictJsonReader {
  using StrictJsonReader::StrictJsonReader;
  // A number, or null with its reason in `undefined` (an object beside it).
  MetricValue metric(const json& parent, const json& undefined, const std::string& key,
                     const std::string& where) const {
    const json& v = at(parent, key, where);
    if (v.is_number()) {
      if (undefined.contains(key)) fail(key_path(where, "undefined." + key), "a reason for a value that is defined");
      return MetricValue::of(v.get<double>());
    }
    if (!v.is_null()) fail(key_path(where, key), "expected a number or null");
    if (!undefined.contains(key) || !undefined.at(key).is_string())
      fail(key_path(where, "undefined." + key), "null needs its reason as a string here");
    return MetricValue::undefined(undefined.at(key).get<std::string>());
  }
};

GtSweepLevel gt_sweep_read_level(const GtSweepReader& r, const json& l, const std::string& where,
                                 const GtSweepDocument& d) {
  const std::vector<TechniqueFacts>& techniques = d.techniques;
  GtSweepLevel out;
  const json& tolerance = r.at(l, "tolerance", where);
  if (!tolerance.is_null()) {
    if (!tolerance.is_number_integer() || tolerance.get<long long>() < 0 || tolerance.get<long long>() > 1000000)
      r.fail(where + ".tolerance", "expected null (the given ground truth) or an integer 0..1000000");
    out.tolerance = static_cast<int>(tolerance.get<long long>());
  }
  out.gt_pairs = r.count(l, "gt_pairs", where);
  out.true_negatives = r.count(l, "true_negatives", where);
  const json& entries = r.array(l, "techniques", where);
  if (entries.size() != techniques.size())
    r.fail(where + ".techniques", "holds " + std::to_string(entries.size()) + " entries for the document's " +
                                      std::to_string(techniques.size()) + " techniques");
  for (std::size_t t = 0; t < entries.size(); ++t) {
    const std::string at = GtSweepReader::indexed(where + ".techniques", t);
    const std::string name = r.string(entries[t], "name", at);
    if (name != techniques[t].name)
      r.fail(at + ".name",
             "\"" + name + "\" is not technique " + std::to_string(t) + " (\"" + techniques[t].name + "\")");
    const json& undefined = r.object(entries[t], "undefined", at);
    GtSweepScores s;
    for (const auto& m : d.metrics) s.values.push_back(r.metric(entries[t], undefined, column_of(m).key, at));
    out.scores.push_back(std::move(s));
  }
  const std::string sw = where + ".stability";
  const json& stability = r.object(l, "stability", where);
  out.stability.tau_b = r.metric(stability, r.object(stability, "undefined", sw), kGtSweepTauKey, sw);
  const json& top = r.array(stability, "top", sw);
  for (std::size_t i = 0; i < top.size(); ++i) {
    if (!top[i].is_string()) r.fail(GtSweepReader::indexed(sw + ".top", i), "expected a string");
    const std::string name = top[i].get<std::string>();
    bool known = false;
    for (const auto& t : techniques) known = known || t.name == name;
    if (!known) r.fail(GtSweepReader::indexed(sw + ".top", i), "\"" + name + "\" is not one of \"techniques\"");
    out.stability.top.push_back(name);
  }
  // null: no tolerance before this one (sweeps written before it was null say false there)
  if (!r.at(stability, "top_changed_vs_previous", sw).is_null())
    out.stability.top_changed_vs_previous = r.boolean(stability, "top_changed_vs_previous", sw);
  out.stability.top_changed_vs_given = r.boolean(stability, "top_changed_vs_given", sw);
  return out;
}

GtSweepDocument gt_sweep_from_json(const json& root, const std::string& source) {
  const GtSweepReader r{source};
  r.expect_format(root, kGtSweepFormat, kGtSweepVersion);
  GtSweepDocument out;
  static_cast<Provenance&>(out) = provenance_from_json(r, root);
  const json& dataset = r.object(root, "dataset", "");
  out.dataset_name = r.string(dataset, "name", "dataset");
  out.dataset_path = r.string(dataset, "path", "dataset");
  out.ground_truth_file = r.string(dataset, "ground_truth_file", "dataset");
  out.num_queries = r.count(dataset, "queries", "dataset");
  out.num_refs = r.count(dataset, "refs", "dataset");
  out.centre = r.string(root, "centre", "");
  if (out.centre != "diagonal" && out.centre != "given")
    r.fail("centre", "\"" + out.centre + "\" is not \"diagonal\" or \"given\"");
  const json& tolerances = r.array(root, "tolerances", "");
  std::set<int> seen;
  for (std::size_t i = 0; i < tolerances.size(); ++i) {
    const json& k = tolerances[i];
    if (!k.is_number_integer() || k.get<long long>() < 0 || k.get<long long>() > 1000000)
      r.fail(GtSweepReader::indexed("tolerances", i), "expected an integer 0..1000000");
    out.tolerances.push_back(static_cast<int>(k.get<long long>()));
    if (!seen.insert(out.tolerances.back()).second)
      r.fail(GtSweepReader::indexed("tolerances", i), std::to_string(out.tolerances.back()) + " appears twice");
  }
  out.swap = r.boolean(root, "swap", "");
  // Sweeps written before interrupted sweeps were recorded have no "complete": they were written whole.
  out.complete = root.contains("complete") ? r.boolean(root, "complete", "") : true;
  // The metrics kept and the one ranked by; a sweep written before they were listed holds the default four, ranked
  // by AUC-PR.
  const auto key_of = [&](const std::string& key, const std::string& where) {
    try {
      return metric_ref_of_key(key, where);
    } catch (const Error& e) {
      r.fail(where, std::string(e.what()).substr(where.size() + 2));
    }
  };
  if (root.contains("metrics")) {
    out.metrics.clear();
    for (const auto& key : r.strings(root, "metrics", "")) out.metrics.push_back(key_of(key, "metrics"));
  }
  if (root.contains("rank_by")) out.rank_by = key_of(r.string(root, "rank_by", ""), "rank_by");
  if (out.rank_by_index() == out.metrics.size()) r.fail("rank_by", "is not one of \"metrics\"");
  const json& techniques = r.array(root, "techniques", "");
  std::set<std::string> names;
  for (std::size_t i = 0; i < techniques.size(); ++i) {
    const std::string at = GtSweepReader::indexed("techniques", i);
    TechniqueFacts t{r.string(techniques[i], "name", at), r.string(techniques[i], "spec", at)};
    if (t.name.empty()) r.fail(at + ".name", "empty name");
    if (!names.insert(t.name).second) r.fail(at + ".name", "\"" + t.name + "\" appears twice");
    out.techniques.push_back(std::move(t));
  }
  const json& orientations = r.array(root, "orientations", "");
  const std::vector<std::string> expected =
      out.swap ? std::vector<std::string>{"original", "swapped"} : std::vector<std::string>{"original"};
  // An interrupted sweep that finished no technique has no orientations yet.
  const bool none_yet = !out.complete && out.techniques.empty() && orientations.empty();
  if (orientations.size() != expected.size() && !none_yet)
    r.fail("orientations", "holds " + std::to_string(orientations.size()) + " entries; \"swap\": " +
                               (out.swap ? "true" : "false") + " means " + std::to_string(expected.size()));
  for (std::size_t i = 0; i < orientations.size(); ++i) {
    const std::string at = GtSweepReader::indexed("orientations", i);
    GtSweepOrientation o;
    o.name = r.string(orientations[i], "name", at);
    if (o.name != expected[i]) r.fail(at + ".name", "\"" + o.name + "\" where \"" + expected[i] + "\" belongs");
    o.num_queries = r.count(orientations[i], "queries", at);
    o.num_refs = r.count(orientations[i], "refs", at);
    const json& levels = r.array(orientations[i], "levels", at);
    if (levels.size() != out.tolerances.size() + 1)
      r.fail(at + ".levels", "holds " + std::to_string(levels.size()) + " levels for the given ground truth and " +
                                 std::to_string(out.tolerances.size()) + " tolerances");
    for (std::size_t j = 0; j < levels.size(); ++j) {
      const std::string lat = GtSweepReader::indexed(at + ".levels", j);
      o.levels.push_back(gt_sweep_read_level(r, levels[j], lat, out));
      const std::optional<int> want = j == 0 ? std::nullopt : std::optional<int>(out.tolerances[j - 1]);
      if (o.levels.back().tolerance != want)
        r.fail(lat + ".tolerance",
               "expected " + (want ? std::to_string(*want) : std::string("null (the given ground truth)")));
    }
    out.orientations.push_back(std::move(o));
  }
  return out;
}

}  // namespace

void write_gt_sweep_json(const GtSweepDocument& document, const std::filesystem::path& file) {
  // A name that is not UTF-8 (a folder name from disk) is written with U+FFFD rather than failing the run.
  write_file_atomically(file, gt_sweep_to_json(document).dump(1, ' ', false, json::error_handler_t::replace));
}

GtSweepDocument read_gt_sweep_json(const std::filesystem::path& file) {
  return gt_sweep_from_json(parse_json_file(file, "gt-sweep"), file.string());
}

}  // namespace vprbench::results
