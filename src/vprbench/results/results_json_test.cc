// results.json: key names of docs/results-format.md, null + reason for undefined, the reader's errors, and a
// write -> read round trip of every field.
#include "vprbench/results/results_json.h"

#include <cmath>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/results/metric_table.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::results {
namespace {

using nlohmann::json;

Metrics sample() {
  Metrics m;
  m.auc_pr = MetricValue::of(0.69);
  m.auc_roc = MetricValue::undefined("no true negatives in the ground truth");
  m.accuracy = MetricValue::of(0.47);
  m.recall_at_n[1] = MetricValue::of(0.47);
  m.recall_at_n[25] = MetricValue::undefined("N = 25 is more than the 20 references in the map");
  m.recall_at_100_precision = MetricValue::of(0.1);
  m.recall_at_95_precision = MetricValue::of(0.2);
  m.extended_precision = MetricValue::of(0.55);
  m.f1_max = MetricValue::of(0.6);
  m.map = MetricValue::of(std::numeric_limits<double>::quiet_NaN());  // a value that JSON cannot hold
  m.rmf = MetricValue::of(20);
  m.tmf = MetricValue::of(53);
  // pcu left default: never computed
  m.pr = {{1, 0.5, 0}, {0.5, 1, 1}, {0.1, -std::numeric_limits<double>::infinity()}};
  m.tp_gaps = {1, 1, 3};
  m.tp_gap_histogram = {{1, 2}, {3, 1}};
  return m;
}

// ---- round trip: every field of the record, values, NaN and null included ----

RunRecord full_run(const std::string& dataset, const std::string& technique) {
  RunRecord r;
  r.dataset = {dataset, "/data/" + dataset, 111, 112, 3, true, "/data/" + dataset + "/ground_truth_new.npy", 2,
               {7, 40}};
  r.technique = {technique, technique + ":block=32,stride=16"};
  r.protocol = "vprbench";
  Metrics& m = r.metrics;
  double v = 0.11;
  for (const auto& column : stored_metrics()) m.*column.field = MetricValue::of(v += 0.01);
  m.auc_roc = MetricValue::undefined("no true negatives in the ground truth");
  m.pcu = MetricValue::of(std::numeric_limits<double>::quiet_NaN());
  m.recall_at_n = {{1, MetricValue::of(0.5)},
                   {2, MetricValue::of(0.75)},
                   {10, MetricValue::of(1.0)},
                   {200, MetricValue::undefined("N = 200 is more than the 112 references")}};
  m.pr = {{0, 0.5, 1}, {1, 0.75, 0.5}, {0.9, 0.25, -std::numeric_limits<double>::infinity()}};
  m.roc = {{0, 0.5, 1}, {0, 0.8, 1}, {2, 0.3, 0.1}};
  m.tp_gaps = {1, 1, 4};
  m.tp_gap_histogram = {{1, 2}, {4, 1}};
  r.timing.encode_s_per_image = 0.0042;
  r.timing.match_s_per_pair = 7.9e-6;
  r.timing.match_s_per_pair_float64 = 1.1e-5;
  r.timing.decode_s_per_image = std::nullopt;
  r.timing.model_load_s = 0.25;
  r.timing.encode_wall_s = 1.5;
  r.timing.match_wall_s = std::nullopt;
  r.timing.source = "measured";
  r.descriptor = DescriptorInfo{34596, 138384, "float32", "HOG cells x 9 bins"};
  r.per_query_csv = "per_query/" + dataset + "/" + technique + ".csv";
  r.scores_npy = "scores/" + dataset + "/" + technique + ".npy";
  r.notes = {"first note", "second, with \"quotes\" and ünïcode"};
  return r;
}

json metrics_json(const Metrics& m) {
  RunRecord run = full_run("d", "t");
  run.metrics = m;
  return run_to_json(run);
}

TEST(MetricsJson, ValuesNullsAndReasons) {
  const auto j = metrics_json(sample()).at("metrics");
  EXPECT_DOUBLE_EQ(j.at("auc_pr").get<double>(), 0.69);
  EXPECT_TRUE(j.at("auc_roc").is_null());
  EXPECT_EQ(j.at("undefined").at("auc_roc"), "no true negatives in the ground truth");
  // RecallRate@N is a list in increasing N.
  ASSERT_EQ(j.at("recall_at_n").size(), 2u);
  EXPECT_EQ(j.at("recall_at_n").at(0).at("n"), 1);
  EXPECT_DOUBLE_EQ(j.at("recall_at_n").at(0).at("value").get<double>(), 0.47);
  EXPECT_EQ(j.at("recall_at_n").at(1).at("n"), 25);
  EXPECT_TRUE(j.at("recall_at_n").at(1).at("value").is_null());
  EXPECT_NE(j.at("undefined").at("recall_at_n.25").get<std::string>().find("more than"), std::string::npos);
  for (const char* key :
       {"accuracy", "recall_at_100_precision", "recall_at_95_precision", "extended_precision", "f1_max", "rmf", "tmf"})
    EXPECT_TRUE(j.at(key).is_number()) << key;
  EXPECT_TRUE(j.at("map").is_null());
  EXPECT_TRUE(j.at("undefined").contains("map"));
  EXPECT_TRUE(j.at("pcu").is_null());
  EXPECT_TRUE(j.at("undefined").contains("pcu"));
}

TEST(MetricsJson, NoUndefinedObjectWhenEverythingIsDefined) {
  Metrics m;
  for (MetricValue* v : {&m.auc_pr, &m.auc_roc, &m.accuracy, &m.recall_at_100_precision, &m.recall_at_95_precision,
                         &m.extended_precision, &m.f1_max, &m.map, &m.pcu, &m.rmf, &m.tmf})
    *v = MetricValue::of(0.5);
  EXPECT_FALSE(metrics_json(m).at("metrics").contains("undefined"));
}

TEST(CurvesJson, KeysAndAbsentRoc) {
  const auto j = metrics_json(sample()).at("curves");
  EXPECT_EQ(j.at("pr").at("recall").size(), 3u);
  EXPECT_EQ(j.at("pr").at("precision").size(), 3u);
  EXPECT_EQ(j.at("pr").at("thresholds").size(), 2u);
  EXPECT_TRUE(j.at("pr").at("thresholds").at(1).is_null());  // -inf
  EXPECT_FALSE(j.contains("roc"));
  EXPECT_EQ(j.at("tp_gaps").at("gaps"), nlohmann::json({1, 1, 3}));
  EXPECT_EQ(j.at("tp_gaps").at("histogram").at("1"), 2);
  EXPECT_EQ(j.at("tp_gaps").at("histogram").at("3"), 1);

  Metrics with_roc = sample();
  with_roc.roc = {{0, 1}, {0, 1}, {2, 1}};
  const auto r = metrics_json(with_roc).at("curves");
  EXPECT_EQ(r.at("roc").at("fpr"), nlohmann::json({0.0, 1.0}));
  EXPECT_EQ(r.at("roc").at("tpr"), nlohmann::json({0.0, 1.0}));
  EXPECT_EQ(r.at("roc").at("thresholds"), nlohmann::json({2.0, 1.0}));
}

// Equal, treating two NaNs as equal.
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

void expect_same_values(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same(a[i], b[i])) << what << "[" << i << "]";
}

void expect_same_metric(const MetricValue& written, const MetricValue& read, const std::string& key) {
  if (written.value && std::isfinite(*written.value)) {
    ASSERT_TRUE(read.value) << key;
    EXPECT_EQ(*read.value, *written.value) << key;  // exact: nlohmann writes doubles round-trippably
    return;
  }
  EXPECT_FALSE(read.value) << key;
  // A non-finite value cannot be held by JSON: it comes back undefined, saying so.
  EXPECT_EQ(read.undefined_reason, written.value ? "not a finite number" : written.undefined_reason) << key;
}

TEST(ResultsJson, RoundTripKeepsEveryField) {
  ResultsDocument doc;
  doc.vprbench_version = "9.8.7";
  doc.created_utc = "2026-12-16T03:00:00Z";
  doc.command = "vprbench eval --dataset a --technique hog";
  doc.protocol = "vprbench";
  doc.machine = {{"hostname", "h"}, {"cores", 2}};
  doc.complete = true;  // a real interrupted document says false; the round trip checks fields, not meaning
  doc.interrupted = Interruption{"gardens", "cohog", "SIGTERM"};
  doc.runs = {full_run("corridor", "hog"), full_run("corridor", "cohog"), full_run("gardens", "hog")};
  doc.runs[2].descriptor.reset();
  doc.runs[2].scores_npy.clear();
  doc.runs[2].metrics.roc = {};
  doc.runs[2].notes.clear();

  testing::TempDir dir;
  write_results_json(dir.path() / "results.json", doc);
  const ResultsDocument back = read_results_json(dir.path() / "results.json");

  EXPECT_EQ(back.vprbench_version, doc.vprbench_version);
  EXPECT_EQ(back.created_utc, doc.created_utc);
  EXPECT_EQ(back.command, doc.command);
  EXPECT_EQ(back.protocol, doc.protocol);
  EXPECT_EQ(back.machine, doc.machine);
  EXPECT_EQ(back.complete, doc.complete);
  ASSERT_TRUE(back.interrupted);
  EXPECT_EQ(back.interrupted->dataset, "gardens");
  EXPECT_EQ(back.interrupted->technique, "cohog");
  EXPECT_EQ(back.interrupted->signal, "SIGTERM");
  ASSERT_EQ(back.runs.size(), doc.runs.size());
  for (std::size_t i = 0; i < doc.runs.size(); ++i) {
    SCOPED_TRACE("run " + std::to_string(i));
    const RunRecord& w = doc.runs[i];
    const RunRecord& r = back.runs[i];
    EXPECT_EQ(r.dataset.name, w.dataset.name);
    EXPECT_EQ(r.dataset.path, w.dataset.path);
    EXPECT_EQ(r.dataset.queries, w.dataset.queries);
    EXPECT_EQ(r.dataset.refs, w.dataset.refs);
    EXPECT_EQ(r.dataset.true_negatives, w.dataset.true_negatives);
    EXPECT_EQ(r.dataset.has_images, w.dataset.has_images);
    EXPECT_EQ(r.dataset.ground_truth_file, w.dataset.ground_truth_file);
    EXPECT_EQ(r.dataset.ground_truth_dropped_refs, w.dataset.ground_truth_dropped_refs);
    EXPECT_EQ(r.dataset.ground_truth_emptied_queries, w.dataset.ground_truth_emptied_queries);
    EXPECT_EQ(r.technique.name, w.technique.name);
    EXPECT_EQ(r.technique.spec, w.technique.spec);
    EXPECT_EQ(r.protocol, w.protocol);
    for (const auto& column : stored_metrics())
      expect_same_metric(w.metrics.*column.field, r.metrics.*column.field, column.key);
    ASSERT_EQ(r.metrics.recall_at_n.size(), w.metrics.recall_at_n.size());
    for (const auto& [n, value] : w.metrics.recall_at_n)
      expect_same_metric(value, r.metrics.recall_at_n.at(n), "recall_at_n." + std::to_string(n));
    expect_same_values(r.metrics.pr.x, w.metrics.pr.x, "pr.x");
    expect_same_values(r.metrics.pr.y, w.metrics.pr.y, "pr.y");
    // -inf has no JSON spelling: it is written null and comes back NaN.
    std::vector<double> thresholds = w.metrics.pr.thresholds;
    for (double& t : thresholds)
      if (!std::isfinite(t)) t = std::nan("");
    expect_same_values(r.metrics.pr.thresholds, thresholds, "pr.thresholds");
    expect_same_values(r.metrics.roc.x, w.metrics.roc.x, "roc.x");
    expect_same_values(r.metrics.roc.y, w.metrics.roc.y, "roc.y");
    expect_same_values(r.metrics.roc.thresholds, w.metrics.roc.thresholds, "roc.thresholds");
    EXPECT_EQ(r.metrics.tp_gaps, w.metrics.tp_gaps);
    EXPECT_EQ(r.metrics.tp_gap_histogram, w.metrics.tp_gap_histogram);
    EXPECT_EQ(r.timing.encode_s_per_image, w.timing.encode_s_per_image);
    EXPECT_EQ(r.timing.match_s_per_pair, w.timing.match_s_per_pair);
    EXPECT_EQ(r.timing.match_s_per_pair_float64, w.timing.match_s_per_pair_float64);
    EXPECT_EQ(r.timing.decode_s_per_image, w.timing.decode_s_per_image);
    EXPECT_EQ(r.timing.model_load_s, w.timing.model_load_s);
    EXPECT_EQ(r.timing.encode_wall_s, w.timing.encode_wall_s);
    EXPECT_EQ(r.timing.match_wall_s, w.timing.match_wall_s);
    EXPECT_EQ(r.timing.source, w.timing.source);
    ASSERT_EQ(r.descriptor.has_value(), w.descriptor.has_value());
    if (w.descriptor) {
      EXPECT_EQ(r.descriptor->dims, w.descriptor->dims);
      EXPECT_EQ(r.descriptor->bytes, w.descriptor->bytes);
      EXPECT_EQ(r.descriptor->dtype, w.descriptor->dtype);
      EXPECT_EQ(r.descriptor->note, w.descriptor->note);
    }
    EXPECT_EQ(r.per_query_csv, w.per_query_csv);
    EXPECT_EQ(r.scores_npy, w.scores_npy);
    EXPECT_EQ(r.notes, w.notes);
  }
  // Writing what was read gives the same document again.
  EXPECT_EQ(to_json(back), to_json(read_results_json(dir.path() / "results.json")));
}

// ---- the reader on documents written by hand ----

json minimal_run(const std::string& dataset, const std::string& technique) {
  return {
      {"dataset", {{"name", dataset}, {"path", "/d/" + dataset}, {"queries", 3}, {"refs", 4}, {"true_negatives", 1}}},
      {"technique", {{"name", technique}, {"spec", "precomputed:/x/" + technique}}},
      {"protocol", "standard"},
      {"metrics",
       {{"auc_pr", 0.5},
        {"auc_roc", nullptr},
        {"recall_at_n", {{"1", 0.25}, {"5", nullptr}}},
        {"undefined", {{"auc_roc", "no true negatives in the ground truth"}, {"recall_at_n", {{"5", "R < N"}}}}}}},
      {"timing", {{"encode_s_per_image", 0.01}, {"match_s_per_pair", nullptr}, {"source", "precomputed file"}}},
      {"curves",
       {{"pr", {{"recall", {0.0, 1.0}}, {"precision", {1.0, 0.5}}, {"thresholds", {0.9}}}},
        {"tp_gaps", {{"gaps", {1, 1, 3}}, {"histogram", {{"1", 2}, {"3", 1}}}}}}},
      {"per_query_csv", "per_query/" + dataset + "/" + technique + ".csv"}};
}

json document(std::vector<json> runs) {
  return {{"vprbench_version", "0.1.0"}, {"protocol", "standard"}, {"machine", {{"cores", 2}}}, {"runs", runs}};
}

TEST(ResultsJson, ReadsValuesAndReasons) {
  const ResultsDocument d = results_from_json(
      document({minimal_run("a", "HOG"), minimal_run("b", "HOG"), minimal_run("a", "CoHOG")}), "results.json");
  EXPECT_EQ(d.datasets(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(d.techniques(), (std::vector<std::string>{"HOG", "CoHOG"}));
  ASSERT_EQ(d.runs_of("a").size(), 2u);
  ASSERT_TRUE(d.find("a", "HOG"));
  EXPECT_FALSE(d.find("b", "CoHOG"));
  const RunRecord& r = *d.find("a", "HOG");
  EXPECT_EQ(r.dataset.queries, 3u);
  EXPECT_EQ(r.dataset.refs, 4u);
  EXPECT_EQ(r.dataset.true_negatives, 1u);
  const auto metric = [&](MetricId id) { return metric_column(id).get(r); };
  EXPECT_DOUBLE_EQ(*metric(MetricId::kAucPr).value, 0.5);
  EXPECT_FALSE(metric(MetricId::kAucRoc).value);
  EXPECT_EQ(metric(MetricId::kAucRoc).undefined_reason, "no true negatives in the ground truth");
  EXPECT_FALSE(metric(MetricId::kExtendedPrecision).value);
  EXPECT_FALSE(metric(MetricId::kExtendedPrecision).undefined_reason.empty());
  EXPECT_DOUBLE_EQ(*r.metrics.recall_at_n.at(1).value, 0.25);
  EXPECT_EQ(r.metrics.recall_at_n.at(5).undefined_reason, "R < N");
  EXPECT_DOUBLE_EQ(*metric(MetricId::kEncodeTime).value, 0.01);
  EXPECT_FALSE(metric(MetricId::kMatchTime).value);
  EXPECT_NE(metric(MetricId::kMatchTime).undefined_reason.find("precomputed file"), std::string::npos);
  EXPECT_FALSE(metric(MetricId::kDescriptorBytes).value);  // no "descriptor" object
  EXPECT_EQ(r.metrics.pr.x, (std::vector<double>{0.0, 1.0}));
  EXPECT_TRUE(r.metrics.roc.x.empty());
  EXPECT_EQ(r.metrics.tp_gap_histogram, (std::map<int, int>{{1, 2}, {3, 1}}));
}

void expect_error(const json& doc, const std::string& fragment) {
  try {
    results_from_json(doc, "/out/results.json");
    FAIL() << "no error for " << fragment;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/out/results.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

// "interrupted" is optional: absent when no signal stopped the run, and each of its fields may be missing
// (a signal before any run started names no dataset or technique).
TEST(ResultsJson, InterruptedIsOptional) {
  ResultsDocument doc;
  EXPECT_FALSE(to_json(doc).contains("interrupted"));
  EXPECT_FALSE(results_from_json(document({minimal_run("a", "HOG")}), "results.json").interrupted);
  json partial = document({});
  partial["interrupted"] = {{"signal", "SIGINT"}};
  const ResultsDocument read = results_from_json(partial, "results.json");
  ASSERT_TRUE(read.interrupted);
  EXPECT_EQ(read.interrupted->signal, "SIGINT");
  EXPECT_EQ(read.interrupted->dataset, "");
  EXPECT_EQ(read.interrupted->technique, "");
}

TEST(ResultsJson, BadDocumentsNameTheFileAndThePlace) {
  expect_error(json::array(), "expected a JSON object");
  expect_error(json{{"protocol", "standard"}}, "missing \"runs\"");
  auto run = minimal_run("a", "HOG");
  run["metrics"]["auc_pr"] = "high";
  expect_error(document({run}), "runs[0].metrics.auc_pr");
  run = minimal_run("a", "HOG");
  run["curves"]["pr"]["precision"] = {1.0};
  expect_error(document({run}), "differ in length");
  run = minimal_run("a", "HOG");
  run.erase("technique");
  expect_error(document({run}), "missing \"technique\"");
  expect_error(document({minimal_run("a", "HOG"), minimal_run("a", "HOG")}), "appears twice");
  run = minimal_run("a", "HOG");
  run["metrics"]["recall_at_n"] = {{"zero", 1.0}};
  expect_error(document({run}), "recall_at_n");
  run["metrics"]["recall_at_n"] = json::array({{{"n", 0}, {"value", 1.0}}});
  expect_error(document({run}), "runs[0].metrics.recall_at_n[0].n");
  run["metrics"]["recall_at_n"] = json::array({{{"n", 2}, {"value", 1.0}}, {{"n", 2}, {"value", 1.0}}});
  expect_error(document({run}), "appears twice");
  run = minimal_run("a", "HOG");
  run["notes"] = {1, 2};
  expect_error(document({run}), "runs[0].notes");
  json stopped = document({minimal_run("a", "HOG")});
  stopped["interrupted"] = "SIGINT";
  expect_error(stopped, "top level.interrupted: expected an object");
  stopped["interrupted"] = {{"signal", 2}};
  expect_error(stopped, "interrupted.signal: expected a string");
}

TEST(ResultsJson, FileErrorsNameTheFile) {
  testing::TempDir dir;
  try {
    read_results_json(dir.path() / "results.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find((dir.path() / "results.json").string()), std::string::npos);
  }
  std::ofstream(dir.path() / "broken.json") << "{\"runs\": [";
  try {
    read_results_json(dir.path() / "broken.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
}

}  // namespace
}  // namespace vprbench::results
