#include "vprbench/results/results_json.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/results/json_values.h"
#include "vprbench/results/metric_table.h"
#include "vprbench/results/statistics_json.h"

namespace vprbench::results {

namespace {

using nlohmann::json;

// ---- writing ----

json numbers(const std::vector<double>& values) {
  auto out = json::array();
  for (const double v : values) out.push_back(json_number(v));
  return out;
}

// A metric's value, or null with its reason under `undefined`.
void put_metric(json& out, json& undefined, const std::string& key, const std::string& undefined_key,
                const MetricValue& value) {
  if (value.value && std::isfinite(*value.value)) {
    out[key] = *value.value;
    return;
  }
  out[key] = nullptr;
  undefined[undefined_key] =
      value.value ? "not a finite number" : (value.undefined_reason.empty() ? "not computed" : value.undefined_reason);
}

json metrics_to_json(const Metrics& m) {
  json out = json::object();
  json undefined = json::object();
  for (const auto& column : stored_metrics()) put_metric(out, undefined, column.key, column.key, m.*column.field);
  // RecallRate@N as a list of {"n": N, "value": x} in increasing N (pandas and JSON tools keep list order,
  // not key order); an undefined one is null, named <key>.<N> under "undefined".
  json recall = json::array();
  for (const auto& [n, value] : m.recall_at_n) {
    json entry = {{"n", n}};
    put_metric(entry, undefined, "value", recall_at_n_key() + "." + std::to_string(n), value);
    recall.push_back(std::move(entry));
  }
  out[recall_at_n_key()] = recall;
  if (!undefined.empty()) out["undefined"] = undefined;
  return out;
}

json curves_to_json(const Metrics& m) {
  json out = json::object();
  out["pr"] = {{"recall", numbers(m.pr.x)}, {"precision", numbers(m.pr.y)}, {"thresholds", numbers(m.pr.thresholds)}};
  if (!m.roc.x.empty())
    out["roc"] = {{"fpr", numbers(m.roc.x)}, {"tpr", numbers(m.roc.y)}, {"thresholds", numbers(m.roc.thresholds)}};
  json histogram = json::object();
  for (const auto& [gap, count] : m.tp_gap_histogram) histogram[std::to_string(gap)] = count;
  out["tp_gaps"] = {{"gaps", m.tp_gaps}, {"histogram", histogram}};
  return out;
}

json dataset_to_json(const DatasetFacts& d) {
  return {{"name", d.name},
          {"path", d.path},
          {"queries", d.queries},
          {"refs", d.refs},
          {"true_negatives", d.true_negatives},
          {"has_images", d.has_images},
          {"ground_truth_file", d.ground_truth_file},
          {"ground_truth_dropped_refs", d.ground_truth_dropped_refs},
          {"ground_truth_emptied_queries", d.ground_truth_emptied_queries}};
}

// ---- reading ----

// Carries the file name so every error names it and the JSON path of the problem.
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

  // The object at `key`, or nullptr when absent or null.
  const json* optional_object(const json& parent, const std::string& key, const std::string& where) const {
    if (!parent.contains(key) || parent.at(key).is_null()) return nullptr;
    if (!parent.at(key).is_object()) fail(where + "." + key, "expected an object");
    return &parent.at(key);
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

  bool bool_or(const json& parent, const std::string& key, const std::string& where, bool fallback) const {
    if (!parent.contains(key) || parent.at(key).is_null()) return fallback;
    if (!parent.at(key).is_boolean()) fail(where + "." + key, "expected true or false");
    return parent.at(key).get<bool>();
  }

  std::optional<double> number_or_null(const json& v, const std::string& where) const {
    if (v.is_null()) return std::nullopt;
    if (!v.is_number()) fail(where, "expected a number or null");
    return v.get<double>();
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

  // Numbers of an array; null is refused (`null_as_nan` false) or read as NaN (thresholds: -inf was null).
  std::vector<double> number_array(const json& parent, const std::string& key, const std::string& where,
                                   bool null_as_nan = false) const {
    std::vector<double> out;
    if (!parent.contains(key) || parent.at(key).is_null()) return out;
    const json& arr = parent.at(key);
    if (!arr.is_array()) fail(where + "." + key, "expected an array of numbers");
    out.reserve(arr.size());
    for (std::size_t i = 0; i < arr.size(); ++i) {
      const std::string at = where + "." + key + "[" + std::to_string(i) + "]";
      const auto v = number_or_null(arr[i], at);
      if (!v && !null_as_nan) fail(at, "null inside a curve");
      out.push_back(v.value_or(std::nan("")));
    }
    return out;
  }

  Curve curve(const json& obj, const std::string& xkey, const std::string& ykey, const std::string& where) const {
    Curve c{number_array(obj, xkey, where), number_array(obj, ykey, where),
            number_array(obj, "thresholds", where, true)};
    if (c.x.size() != c.y.size())
      fail(where, "\"" + xkey + "\" and \"" + ykey + "\" differ in length (" + std::to_string(c.x.size()) + " vs " +
                      std::to_string(c.y.size()) + ")");
    return c;
  }

  int index_key(const std::string& key, const std::string& where, int minimum, const std::string& what) const {
    int n = 0;
    std::istringstream in(key);
    if (!(in >> n) || !in.eof() || n < minimum) fail(where, "key \"" + key + "\" is not " + what);
    return n;
  }
};

// The reason of an undefined metric: "undefined": {"key": why} or, for RecallRate@N, <key>.<N> (also
// accepted nested as {"<recall_at_n key>": {"N": why}}).
std::string undefined_reason(const json& undefined, const std::string& key, const std::string& n = {}) {
  const auto text = [](const json& v) { return v.is_string() ? v.get<std::string>() : std::string{}; };
  if (!undefined.is_object()) return {};
  if (n.empty()) return undefined.contains(key) ? text(undefined.at(key)) : std::string{};
  if (undefined.contains(key + "." + n)) return text(undefined.at(key + "." + n));
  if (undefined.contains(key) && undefined.at(key).is_object() && undefined.at(key).contains(n))
    return text(undefined.at(key).at(n));
  return {};
}

MetricValue metric_from(std::optional<double> v, std::string reason) {
  if (v) return MetricValue::of(*v);
  return MetricValue::undefined(reason.empty() ? "not reported" : std::move(reason));
}

void read_metrics(const Reader& r, const json& m, const std::string& where, Metrics& out) {
  const json undefined = m.contains("undefined") ? m.at("undefined") : json::object();
  for (const auto& column : stored_metrics()) {
    MetricValue& slot = out.*column.field;
    if (!m.contains(column.key)) {
      slot = MetricValue::undefined("not in results.json");
      continue;
    }
    slot = metric_from(r.number_or_null(m.at(column.key), where + "." + column.key),
                       undefined_reason(undefined, column.key));
  }
  const std::string& rkey = recall_at_n_key();
  if (m.contains(rkey) && !m.at(rkey).is_null()) {
    const json& rn = m.at(rkey);
    const std::string rw = where + "." + rkey;
    if (rn.is_array()) {
      for (std::size_t i = 0; i < rn.size(); ++i) {
        const std::string ew = rw + "[" + std::to_string(i) + "]";
        if (!rn[i].is_object() || !rn[i].contains("n")) r.fail(ew, "expected {\"n\": N, \"value\": x}");
        const auto n = r.number_or_null(rn[i].at("n"), ew + ".n");
        if (!n || *n < 1 || *n != std::floor(*n) || *n > 1e9) r.fail(ew + ".n", "expected an integer N >= 1");
        const int count = static_cast<int>(*n);
        const std::string text = std::to_string(count);
        if (out.recall_at_n.count(count)) r.fail(ew, "N = " + text + " appears twice");
        out.recall_at_n[count] =
            metric_from(r.optional_number(rn[i], "value", ew), undefined_reason(undefined, rkey, text));
      }
    } else if (rn.is_object()) {  // results.json of vprbench 0.1: {"N": value}
      for (const auto& [key, value] : rn.items()) {
        const int n = r.index_key(key, rw, 1, "N >= 1");
        out.recall_at_n[n] =
            metric_from(r.number_or_null(value, rw + "." + key), undefined_reason(undefined, rkey, key));
      }
    } else {
      r.fail(rw, "expected a list of {\"n\": N, \"value\": x}");
    }
  }
}

void read_curves(const Reader& r, const json& c, const std::string& where, Metrics& out) {
  if (const json* pr = r.optional_object(c, "pr", where)) out.pr = r.curve(*pr, "recall", "precision", where + ".pr");
  if (const json* roc = r.optional_object(c, "roc", where)) out.roc = r.curve(*roc, "fpr", "tpr", where + ".roc");
  if (const json* g = r.optional_object(c, "tp_gaps", where)) {
    const std::string gw = where + ".tp_gaps";
    for (const double gap : r.number_array(*g, "gaps", gw)) out.tp_gaps.push_back(static_cast<int>(gap));
    if (const json* histogram = r.optional_object(*g, "histogram", gw)) {
      for (const auto& [key, value] : histogram->items()) {
        const int gap = r.index_key(key, gw + ".histogram", 0, "a gap >= 0");
        const auto count = r.number_or_null(value, gw + ".histogram." + key);
        if (!count || *count < 0) r.fail(gw + ".histogram." + key, "expected a count >= 0");
        out.tp_gap_histogram[gap] = static_cast<int>(*count);
      }
    } else {
      for (const int gap : out.tp_gaps) ++out.tp_gap_histogram[gap];  // no histogram: count the raw gaps
    }
  }
}

// "search" of a run (written for a Faiss search only): strict about the backend's name and every field's type.
SearchRecord search_from_json(const json& s, const Reader& r, const std::string& where) {
  SearchRecord out;
  out.backend = r.string_or(s, "backend", where);
  if (out.backend != "exact" && out.backend != "faiss")
    r.fail(where + ".backend", "expected \"exact\" or \"faiss\", got \"" + out.backend + "\"");
  out.factory = r.string_or(s, "factory", where);
  if (out.backend == "faiss" && out.factory.empty()) r.fail(where + ".factory", "empty Faiss factory string");
  if (const json* p = r.optional_object(s, "parameters", where))
    for (const auto& [key, value] : p->items()) {
      if (!value.is_string()) r.fail(where + ".parameters." + key, "expected a string");
      out.parameters.emplace_back(key, value.get<std::string>());
    }
  out.metric = r.string_or(s, "metric", where);
  out.top_k = r.count_or_zero(s, "top_k", where);
  out.train_s = r.optional_number(s, "train_s", where);
  out.add_s = r.optional_number(s, "add_s", where);
  out.search_s = r.optional_number(s, "search_s", where);
  return out;
}

RunRecord read_run(const Reader& r, const json& run, const std::string& where, const std::string& top_protocol) {
  if (!run.is_object()) r.fail(where, "expected an object");
  RunRecord out;
  const json& ds = r.object_at(run, "dataset", where);
  const std::string dw = where + ".dataset";
  out.dataset.name = r.required_string(ds, "name", dw);
  out.dataset.path = r.string_or(ds, "path", dw);
  out.dataset.queries = r.count_or_zero(ds, "queries", dw);
  out.dataset.refs = r.count_or_zero(ds, "refs", dw);
  out.dataset.true_negatives = r.count_or_zero(ds, "true_negatives", dw);
  out.dataset.has_images = r.bool_or(ds, "has_images", dw, false);
  out.dataset.ground_truth_file = r.string_or(ds, "ground_truth_file", dw);
  out.dataset.ground_truth_dropped_refs = r.count_or_zero(ds, "ground_truth_dropped_refs", dw);
  for (const double q : r.number_array(ds, "ground_truth_emptied_queries", dw)) {
    if (q < 0 || q != std::floor(q)) r.fail(dw + ".ground_truth_emptied_queries", "expected query indices >= 0");
    out.dataset.ground_truth_emptied_queries.push_back(static_cast<std::size_t>(q));
  }

  const json& tech = r.object_at(run, "technique", where);
  out.technique.name = r.required_string(tech, "name", where + ".technique");
  out.technique.spec = r.string_or(tech, "spec", where + ".technique");
  out.protocol = r.string_or(run, "protocol", where, top_protocol);

  read_metrics(r, r.object_at(run, "metrics", where), where + ".metrics", out.metrics);
  if (const json* c = r.optional_object(run, "curves", where)) read_curves(r, *c, where + ".curves", out.metrics);

  if (const json* t = r.optional_object(run, "timing", where)) {
    const std::string tw = where + ".timing";
    out.timing.encode_s_per_image = r.optional_number(*t, "encode_s_per_image", tw);
    out.timing.match_s_per_pair = r.optional_number(*t, "match_s_per_pair", tw);
    out.timing.match_s_per_pair_float64 = r.optional_number(*t, "match_s_per_pair_float64", tw);
    out.timing.decode_s_per_image = r.optional_number(*t, "decode_s_per_image", tw);
    out.timing.model_load_s = r.optional_number(*t, "model_load_s", tw);
    out.timing.encode_wall_s = r.optional_number(*t, "encode_wall_s", tw);
    out.timing.match_wall_s = r.optional_number(*t, "match_wall_s", tw);
    out.timing.source = r.string_or(*t, "source", tw);
  } else {
    out.timing.source = "no timing in results.json";
  }
  if (const json* d = r.optional_object(run, "descriptor", where)) {
    const std::string dw2 = where + ".descriptor";
    DescriptorInfo info;
    info.dims = r.count_or_zero(*d, "dims", dw2);
    info.bytes = r.count_or_zero(*d, "bytes", dw2);
    info.dtype = r.string_or(*d, "dtype", dw2);
    info.note = r.string_or(*d, "note", dw2);
    out.descriptor = info;
  }
  out.per_query_csv = r.string_or(run, "per_query_csv", where);
  if (const json* intervals = r.optional_object(run, "intervals", where))
    out.intervals = intervals_from_json(*intervals, r.source, where + ".intervals");
  out.scores_npy = r.string_or(run, "scores_npy", where);
  if (const json* s = r.optional_object(run, "search", where)) out.search = search_from_json(*s, r, where + ".search");
  if (run.contains("notes") && !run.at("notes").is_null()) {
    if (!run.at("notes").is_array()) r.fail(where + ".notes", "expected an array of strings");
    for (const auto& note : run.at("notes")) {
      if (!note.is_string()) r.fail(where + ".notes", "expected an array of strings");
      out.notes.push_back(note.get<std::string>());
    }
  }
  return out;
}

}  // namespace

namespace {
json search_to_json(const SearchRecord& s) {
  json parameters = json::object();
  for (const auto& [key, value] : s.parameters) parameters[key] = value;
  return {{"backend", s.backend},
          {"factory", s.factory},
          {"parameters", parameters},
          {"metric", s.metric},
          {"top_k", s.top_k},
          {"train_s", json_number(s.train_s)},
          {"add_s", json_number(s.add_s)},
          {"search_s", json_number(s.search_s)}};
}
}  // namespace

json run_to_json(const RunRecord& run) {
  json out = {{"dataset", dataset_to_json(run.dataset)},
              {"technique", {{"name", run.technique.name}, {"spec", run.technique.spec}}},
              {"protocol", run.protocol},
              {"timing", timing_to_json(run.timing)},
              {"per_query_csv", run.per_query_csv},
              {"notes", run.notes},
              {"metrics", metrics_to_json(run.metrics)},
              {"curves", curves_to_json(run.metrics)}};
  if (run.descriptor)
    out["descriptor"] = {{"dims", run.descriptor->dims},
                         {"bytes", run.descriptor->bytes},
                         {"dtype", run.descriptor->dtype},
                         {"note", run.descriptor->note}};
  if (!run.scores_npy.empty()) out["scores_npy"] = run.scores_npy;
  if (!run.search.exact()) out["search"] = search_to_json(run.search);
  if (!run.intervals.empty()) out["intervals"] = intervals_to_json(run.intervals);
  return out;
}

json to_json(const ResultsDocument& document) {
  json runs = json::array();
  for (const auto& run : document.runs) runs.push_back(run_to_json(run));
  json out = {{"complete", document.complete}, {"runs", std::move(runs)}};
  provenance_to_json(document, out);
  if (document.interrupted)
    out["interrupted"] = {{"dataset", document.interrupted->dataset},
                          {"technique", document.interrupted->technique},
                          {"signal", document.interrupted->signal}};
  if (document.statistics) out["statistics"] = statistics_to_json(*document.statistics);
  return out;
}

ResultsDocument results_from_json(const json& root, const std::string& source) {
  const Reader r{source};
  if (!root.is_object()) r.fail("top level", "expected a JSON object");
  ResultsDocument out;
  out.vprbench_version = r.string_or(root, "vprbench_version", "top level");
  out.created_utc = r.string_or(root, "created_utc", "top level");
  out.command = r.string_or(root, "command", "top level");
  out.protocol = r.string_or(root, "protocol", "top level");
  out.complete = r.bool_or(root, "complete", "top level", false);
  if (const json* machine = r.optional_object(root, "machine", "top level")) out.machine = *machine;
  if (const json* stop = r.optional_object(root, "interrupted", "top level"))
    out.interrupted =
        Interruption{r.string_or(*stop, "dataset", "interrupted"), r.string_or(*stop, "technique", "interrupted"),
                     r.string_or(*stop, "signal", "interrupted")};
  if (const json* statistics = r.optional_object(root, "statistics", "top level"))
    out.statistics = statistics_from_json(*statistics, source, "statistics");
  if (!root.contains("runs")) r.fail("top level", "missing \"runs\"");
  const json& runs = root.at("runs");
  if (!runs.is_array()) r.fail("runs", "expected an array");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string where = "runs[" + std::to_string(i) + "]";
    RunRecord run = read_run(r, runs[i], where, out.protocol);
    if (out.find(run.dataset.name, run.technique.name))
      r.fail(where, "technique \"" + run.technique.name + "\" appears twice on dataset \"" + run.dataset.name + "\"");
    out.runs.push_back(std::move(run));
  }
  return out;
}

void write_results_json(const std::filesystem::path& file, const ResultsDocument& document) {
  write_file_atomically(file, to_json(document).dump(1));
}

ResultsDocument read_results_json(const std::filesystem::path& file) {
  return results_from_json(parse_json_file(file, "eval"), file.string());
}

}  // namespace vprbench::results
