// Acceptance: every row of the VPR-Bench reference table (expected_metrics.csv, computed by the original
// code's definitions with scikit-learn 1.2.1 from the authors' matrices) is reproduced to 1e-9 under
// --protocol vprbench. The table's rows name their dataset, so other datasets placed there are checked too.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vprbench/io/npy.h"
#include "vprbench/metrics/metrics.h"
#include "vprbench/search/query_ranking.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using Row = std::map<std::string, std::string>;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, sep);) cells.push_back(cell);
  if (!line.empty() && line.back() == sep) cells.emplace_back();
  return cells;
}

std::vector<Row> read_table(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const auto header = split(line, ',');
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = split(line, ',');
    Row row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

// The dataset's ground_truth.csv (query,refs with refs space-separated; empty = true negative), parsed
// here rather than through the dataset loader so that this test depends on nothing but the metrics.
GroundTruth read_ground_truth_csv(const fs::path& file, std::size_t num_refs) {
  GroundTruth gt;
  for (const auto& row : read_table(file)) {
    std::vector<int> refs;
    std::stringstream ss(row.at("refs"));
    for (int r; ss >> r;)
      if (r >= 0 && static_cast<std::size_t>(r) < num_refs) refs.push_back(r);
    std::sort(refs.begin(), refs.end());
    refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
    const auto q = static_cast<std::size_t>(std::stoul(row.at("query")));
    if (gt.refs.size() <= q) gt.refs.resize(q + 1);
    gt.refs[q] = refs;
  }
  return gt;
}

ScoreMatrix read_scores(const fs::path& file) {
  const NpyArray array = read_npy(file, false);
  EXPECT_EQ(array.shape.size(), 2u) << file;
  ScoreMatrix scores(array.shape.at(0), array.shape.at(1));
  scores.values = array.to_doubles();
  return scores;
}

void expect_value(const MetricValue& got, const Row& row, const std::string& column, const std::string& what) {
  const double expected = std::stod(row.at(column));
  ASSERT_TRUE(got.value.has_value()) << what << " " << column << " undefined: " << got.undefined_reason;
  EXPECT_NEAR(*got.value, expected, 1e-9) << what << " " << column;
}

TEST(MetricsReference, VprBenchProtocolReproducesExpectedMetricsCsv) {
  VPRBENCH_REQUIRE_SHARED(table, "reference_outputs/vprbench_precomputed/expected_metrics.csv");
  const fs::path shared = *table_root;
  const auto rows = read_table(table);
  ASSERT_FALSE(rows.empty());
  std::size_t checked = 0;
  for (const Row& row : rows) {
    const std::string what = row.at("dataset") + "/" + row.at("method");
    const fs::path npy =
        shared / "reference_outputs/vprbench_precomputed" / row.at("dataset") / row.at("method") / "similarity.npy";
    const fs::path gt_file = shared / "datasets" / row.at("dataset") / "ground_truth.csv";
    if (!fs::exists(npy) || !fs::exists(gt_file)) {
      ADD_FAILURE() << what << ": " << npy << " or " << gt_file << " missing";
      continue;
    }
    const ScoreMatrix scores = read_scores(npy);
    EXPECT_EQ(scores.rows, std::stoul(row.at("Q"))) << what;
    EXPECT_EQ(scores.cols, std::stoul(row.at("R"))) << what;
    const GroundTruth gt = read_ground_truth_csv(gt_file, scores.cols);
    ASSERT_EQ(gt.num_queries(), scores.rows) << what;

    MetricsOptions options;
    options.protocol = Protocol::kVprBench;
    TechniqueTiming timing;
    timing.encode_s_per_image = std::stod(row.at("enc_time_s"));
    timing.match_s_per_pair = std::stod(row.at("match_time_s"));
    const Metrics m = compute_metrics(rank_queries(scores, gt, 20), gt, scores.cols, timing, options);

    expect_value(m.auc_pr, row, "auc_pr", what);
    expect_value(m.auc_roc, row, "auc_roc", what);
    expect_value(m.accuracy, row, "accuracy_top1", what);
    for (const int n : {1, 5, 10, 19}) expect_value(m.recall_at_n.at(n), row, "recall_at_" + std::to_string(n), what);
    expect_value(m.extended_precision, row, "extended_precision", what);
    ++checked;
  }
  EXPECT_EQ(checked, rows.size());
}

}  // namespace
}  // namespace vprbench
