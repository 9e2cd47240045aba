#include "vprbench/report/report_data.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "vprbench/core/error.h"

namespace vprbench::report {

namespace {

using nlohmann::json;

// Carries the file name and the JSON path so every error names both.
struct Reader {
  const std::string& source;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw Error(source + ": " + where + ": " + what);
  }

  const json& object_at(const json& parent, const std::string& key, const std::string& where) const {
    if (!parent.contains(key)) fail(where, "missing \"" + key + "\"");
    const json& v = parent.at(key);
    if (!v.is_object()) fail(where + "." + key, "expected an object");
    return v;
  }

  std::string string_or(const json& parent, const std::string& key, const std::string& where,
                        const std::string& fallback = {}) const {
    if (!parent.contains(key) || parent.at(key).is_null()) return fallback;
    const json& v = parent.at(key);
    if (!v.is_string()) fail(where + "." + key, "expected a string");
    return v.get<std::string>();
  }

  std::string required_string(const json& parent, const std::string& key, const std::string& where) const {
    if (!parent.contains(key)) fail(where, "missing \"" + key + "\"");
    const std::string s = string_or(parent, key, where);
    if (s.empty()) fail(where + "." + key, "empty name");
    return s;
  }

  std::optional<double> number_or_null(const json& v, const std::string& where) const {
    if (v.is_null()) return std::nullopt;
    if (!v.is_number()) fail(where, "expected a number or null");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(where, "not a finite number");
    return d;
  }

  std::optional<double> optional_number(const json& parent, const std::string& key, const std::string& where) const {
    if (!parent.contains(key)) return std::nullopt;
    return number_or_null(parent.at(key), where + "." + key);
  }

  std::size_t count_or_zero(const json& parent, const std::string& key, const std::string& where) const {
    const auto v = optional_number(parent, key, where);
    if (!v) return 0;
    if (*v < 0 || *v != std::floor(*v)) fail(where + "." + key, "expected a non-negative integer");
    return static_cast<std::size_t>(*v);
  }

  std::vector<double> number_array(const json& parent, const std::string& key, const std::string& where) const {
    std::vector<double> out;
    if (!parent.contains(key) || parent.at(key).is_null()) return out;
    const json& arr = parent.at(key);
    if (!arr.is_array()) fail(where + "." + key, "expected an array of numbers");
    out.reserve(arr.size());
    for (std::size_t i = 0; i < arr.size(); ++i) {
      const auto v = number_or_null(arr[i], where + "." + key + "[" + std::to_string(i) + "]");
      if (!v) fail(where + "." + key + "[" + std::to_string(i) + "]", "null inside a curve");
      out.push_back(*v);
    }
    return out;
  }

  XYCurve curve(const json& obj, const std::string& xkey, const std::string& ykey, const std::string& where) const {
    XYCurve c{number_array(obj, xkey, where), number_array(obj, ykey, where)};
    if (c.x.size() != c.y.size())
      fail(where, "\"" + xkey + "\" and \"" + ykey + "\" differ in length (" + std::to_string(c.x.size()) + " vs " +
                      std::to_string(c.y.size()) + ")");
    return c;
  }
};

// The reason an undefined metric gives, looked up the ways results.json may spell it.
std::string undefined_reason(const json& undefined, const std::string& key, const std::string& n = {}) {
  auto text = [](const json& v) -> std::string {
    if (v.is_string()) return v.get<std::string>();
    return {};
  };
  if (!undefined.is_object()) return {};
  if (n.empty()) return undefined.contains(key) ? text(undefined.at(key)) : std::string{};
  if (undefined.contains(key)) {
    const json& group = undefined.at(key);
    if (group.is_object() && group.contains(n)) return text(group.at(n));
    if (group.is_string()) return group.get<std::string>();
  }
  for (const std::string& alt : {"recall_at_" + n, key + "." + n, "recall@" + n})
    if (undefined.contains(alt)) return text(undefined.at(alt));
  return {};
}

MaybeValue maybe(std::optional<double> v, std::string reason_if_missing) {
  if (v) return {v, {}};
  return {std::nullopt, reason_if_missing.empty() ? "not reported" : std::move(reason_if_missing)};
}

RunData parse_run(const Reader& r, const json& run, const std::string& where, const std::string& top_protocol) {
  if (!run.is_object()) r.fail(where, "expected an object");
  RunData out;
  const json& ds = r.object_at(run, "dataset", where);
  out.dataset = r.required_string(ds, "name", where + ".dataset");
  out.dataset_path = r.string_or(ds, "path", where + ".dataset");
  out.ground_truth_file = r.string_or(ds, "ground_truth_file", where + ".dataset");
  out.queries = r.count_or_zero(ds, "queries", where + ".dataset");
  out.refs = r.count_or_zero(ds, "refs", where + ".dataset");
  out.true_negatives = r.count_or_zero(ds, "true_negatives", where + ".dataset");
  out.ground_truth_dropped_refs = r.count_or_zero(ds, "ground_truth_dropped_refs", where + ".dataset");

  const json& tech = r.object_at(run, "technique", where);
  out.technique = r.required_string(tech, "name", where + ".technique");
  out.spec = r.string_or(tech, "spec", where + ".technique");
  out.protocol = r.string_or(run, "protocol", where, top_protocol);

  const json& m = r.object_at(run, "metrics", where);
  const json undefined = m.contains("undefined") ? m.at("undefined") : json::object();
  for (const auto& [key, value] : m.items()) {
    if (key == "undefined" || key == "recall_at_n") continue;
    // Extras that are not numbers are not the report's business, but a known metric must be a number or null.
    static const std::set<std::string> known{"auc_pr", "auc_roc", "accuracy", "recall_at_100_precision",
                                             "recall_at_95_precision", "extended_precision", "f1_max", "map",
                                             "pcu", "rmf", "tmf"};
    if (!value.is_null() && !value.is_number() && !known.count(key)) continue;
    const auto v = r.number_or_null(value, where + ".metrics." + key);
    out.metrics[key] = maybe(v, undefined_reason(undefined, key));
  }
  if (m.contains("recall_at_n") && !m.at("recall_at_n").is_null()) {
    const json& rn = m.at("recall_at_n");
    if (!rn.is_object()) r.fail(where + ".metrics.recall_at_n", "expected an object {\"N\": value}");
    for (const auto& [key, value] : rn.items()) {
      int n = 0;
      std::istringstream in(key);
      if (!(in >> n) || !in.eof() || n < 1) r.fail(where + ".metrics.recall_at_n", "key \"" + key + "\" is not N >= 1");
      const auto v = r.number_or_null(value, where + ".metrics.recall_at_n." + key);
      out.recall_at_n[n] = maybe(v, undefined_reason(undefined, "recall_at_n", key));
    }
  }

  if (run.contains("timing") && run.at("timing").is_object()) {
    const json& t = run.at("timing");
    out.timing_source = r.string_or(t, "source", where + ".timing");
    const std::string why = out.timing_source.empty() ? "not measured" : "not measured (" + out.timing_source + ")";
    out.encode_s = maybe(r.optional_number(t, "encode_s_per_image", where + ".timing"), why);
    out.match_s = maybe(r.optional_number(t, "match_s_per_pair", where + ".timing"), why);
  } else {
    out.encode_s = out.match_s = maybe(std::nullopt, "no timing in results.json");
  }

  if (run.contains("descriptor") && run.at("descriptor").is_object()) {
    const json& d = run.at("descriptor");
    out.descriptor_dtype = r.string_or(d, "dtype", where + ".descriptor");
    out.descriptor_dims = r.optional_number(d, "dims", where + ".descriptor");
    const std::string note = r.string_or(d, "note", where + ".descriptor");
    out.descriptor_bytes = maybe(r.optional_number(d, "bytes", where + ".descriptor"),
                                 note.empty() ? "descriptor size not reported" : note);
  } else {
    out.descriptor_bytes = maybe(std::nullopt, "descriptor size unknown (precomputed data)");
  }

  if (run.contains("curves") && run.at("curves").is_object()) {
    const json& c = run.at("curves");
    if (c.contains("pr") && c.at("pr").is_object()) out.pr = r.curve(c.at("pr"), "recall", "precision", where + ".curves.pr");
    if (c.contains("roc") && c.at("roc").is_object()) {
      out.roc = r.curve(c.at("roc"), "fpr", "tpr", where + ".curves.roc");
      if (out.roc->x.empty()) out.roc.reset();
    }
    if (c.contains("tp_gaps") && c.at("tp_gaps").is_object()) {
      const json& g = c.at("tp_gaps");
      const std::string gw = where + ".curves.tp_gaps";
      if (g.contains("histogram") && g.at("histogram").is_object()) {
        for (const auto& [key, value] : g.at("histogram").items()) {
          int gap = 0;
          std::istringstream in(key);
          if (!(in >> gap) || !in.eof() || gap < 0) r.fail(gw + ".histogram", "key \"" + key + "\" is not a gap >= 0");
          const auto count = r.number_or_null(value, gw + ".histogram." + key);
          if (!count || *count < 0) r.fail(gw + ".histogram." + key, "expected a count >= 0");
          out.tp_gap_histogram[gap] = static_cast<int>(*count);
        }
      } else {
        // No histogram: count the raw gaps.
        for (const double gap : r.number_array(g, "gaps", gw)) ++out.tp_gap_histogram[static_cast<int>(gap)];
      }
    }
  }
  out.per_query_csv = r.string_or(run, "per_query_csv", where);
  if (run.contains("notes") && run.at("notes").is_array())
    for (const auto& note : run.at("notes"))
      if (note.is_string()) out.notes.push_back(note.get<std::string>());
  return out;
}

}  // namespace

MaybeValue RunData::metric(const std::string& key) const {
  const auto it = metrics.find(key);
  if (it != metrics.end()) return it->second;
  return {std::nullopt, "not in results.json"};
}

std::vector<std::string> ReportData::datasets() const {
  std::vector<std::string> out;
  for (const auto& run : runs)
    if (std::find(out.begin(), out.end(), run.dataset) == out.end()) out.push_back(run.dataset);
  return out;
}

std::vector<std::string> ReportData::techniques() const {
  std::vector<std::string> out;
  for (const auto& run : runs)
    if (std::find(out.begin(), out.end(), run.technique) == out.end()) out.push_back(run.technique);
  return out;
}

const RunData* ReportData::find(const std::string& dataset, const std::string& technique) const {
  for (const auto& run : runs)
    if (run.dataset == dataset && run.technique == technique) return &run;
  return nullptr;
}

std::vector<const RunData*> ReportData::runs_of(const std::string& dataset) const {
  std::vector<const RunData*> out;
  for (const auto& run : runs)
    if (run.dataset == dataset) out.push_back(&run);
  return out;
}

ReportData parse_report_data(const nlohmann::json& root, const std::string& source) {
  const Reader r{source};
  if (!root.is_object()) r.fail("top level", "expected a JSON object");
  ReportData out;
  out.version = r.string_or(root, "vprbench_version", "top level");
  out.created_utc = r.string_or(root, "created_utc", "top level");
  out.command = r.string_or(root, "command", "top level");
  out.protocol = r.string_or(root, "protocol", "top level");
  out.machine = root.contains("machine") && root.at("machine").is_object() ? root.at("machine") : json::object();
  if (!root.contains("runs")) r.fail("top level", "missing \"runs\"");
  const json& runs = root.at("runs");
  if (!runs.is_array()) r.fail("runs", "expected an array");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    RunData run = parse_run(r, runs[i], "runs[" + std::to_string(i) + "]", out.protocol);
    if (out.find(run.dataset, run.technique))
      r.fail("runs[" + std::to_string(i) + "]", "technique \"" + run.technique + "\" appears twice on dataset \"" +
                                                     run.dataset + "\"");
    out.runs.push_back(std::move(run));
  }
  return out;
}

ReportData load_report_data(const std::filesystem::path& results_json) {
  std::ifstream in(results_json, std::ios::binary);
  if (!in) throw Error(results_json.string() + ": cannot open (run `vprbench eval --out DIR` first)");
  json root;
  try {
    root = json::parse(in);
  } catch (const json::parse_error& e) {
    throw Error(results_json.string() + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  return parse_report_data(root, results_json.string());
}

}  // namespace vprbench::report
