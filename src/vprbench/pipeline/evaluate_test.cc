// End-to-end: the ten VPR-Bench precomputed corridor files through evaluate(), checked against
// the metrics the reference folder gives (computed there with scikit-learn from the same matrices).
#include "vprbench/pipeline/evaluate.h"

#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

using Row = std::map<std::string, std::string>;

std::vector<Row> read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ls(line);
    Row row;
    std::size_t i = 0;
    for (std::string cell; std::getline(ls, cell, ',') && i < header.size(); ++i) row[header[i]] = cell;
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// RecallRate@N from a results.json "metrics" object, where it is a list of {"n", "value"}.
double recall_at(const nlohmann::json& metrics, int n) {
  for (const auto& entry : metrics["recall_at_n"])
    if (entry["n"] == n) return entry["value"].get<double>();
  ADD_FAILURE() << "no RecallRate@" << n;
  return -1;
}

TEST(PlaceMatching, ReproducesVprBenchCorridorMetricsExactly) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  VPRBENCH_REQUIRE_SHARED(precomputed, "reference_outputs/vprbench_precomputed");
  const auto expected = read_csv(precomputed / "expected_metrics.csv");
  ASSERT_EQ(expected.size(), 10u);

  testing::TempDir out;
  EvaluateOptions options;
  options.datasets = {corridor};
  for (const auto& row : expected)
    options.techniques.push_back("precomputed:" + (precomputed / "corridor" / row.at("method")).string());
  options.protocol = Protocol::kVprBench;
  options.out = out.path();
  options.write_report = false;
  evaluate(options);

  const auto results = read_json(out.path() / "results.json");
  ASSERT_EQ(results["runs"].size(), 10u);
  EXPECT_TRUE(results["complete"].get<bool>());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& row = expected[i];
    const auto& run = results["runs"][i];
    SCOPED_TRACE(row.at("method"));
    EXPECT_EQ(run["technique"]["name"], row.at("method"));
    EXPECT_EQ(run["dataset"]["queries"].get<int>(), std::stoi(row.at("Q")));
    EXPECT_EQ(run["dataset"]["refs"].get<int>(), std::stoi(row.at("R")));
    const auto& m = run["metrics"];
    const double tol = 1e-9;
    EXPECT_NEAR(m["auc_pr"].get<double>(), std::stod(row.at("auc_pr")), tol);
    EXPECT_NEAR(m["auc_roc"].get<double>(), std::stod(row.at("auc_roc")), tol);
    EXPECT_NEAR(m["accuracy"].get<double>(), std::stod(row.at("accuracy_top1")), tol);
    for (const char* n : {"1", "5", "10", "19"})
      EXPECT_NEAR(recall_at(m, std::stoi(n)), std::stod(row.at(std::string("recall_at_") + n)), tol) << "N=" << n;
    EXPECT_NEAR(m["extended_precision"].get<double>(), std::stod(row.at("extended_precision")), tol);
    EXPECT_NEAR(run["timing"]["encode_s_per_image"].get<double>(), std::stod(row.at("enc_time_s")), tol);
    EXPECT_NEAR(run["timing"]["match_s_per_pair"].get<double>(), std::stod(row.at("match_time_s")), tol);
  }
  // The paper's table layout: one row per dataset, one column per technique.
  std::ifstream summary(out.path() / "summary_auc_pr.csv");
  std::string header, line;
  std::getline(summary, header);
  std::getline(summary, line);
  EXPECT_EQ(header.rfind("dataset,", 0), 0u);
  EXPECT_EQ(line.rfind("corridor,", 0), 0u);
  EXPECT_TRUE(std::filesystem::exists(out.path() / "per_query" / "corridor" / "HOG.csv"));
}

TEST(PlaceMatching, SimilarityMatrixAndVprBenchFileAgree) {
  // Form (b), the plain matrix beside each file, must give the same AUC-PR as form (a).
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  VPRBENCH_REQUIRE_SHARED(hog, "reference_outputs/vprbench_precomputed/corridor/HOG");
  testing::TempDir out;
  EvaluateOptions options;
  options.datasets = {corridor};
  options.techniques = {"precomputed:" + hog.string(),
                        "precomputed:" + (hog / "similarity.npy").string() + ",name=HOGmatrix"};
  options.out = out.path();
  options.save_scores = true;
  options.write_report = false;
  evaluate(options);
  const auto results = read_json(out.path() / "results.json");
  ASSERT_EQ(results["runs"].size(), 2u);
  EXPECT_EQ(results["runs"][1]["technique"]["name"], "HOGmatrix");
  EXPECT_EQ(results["runs"][0]["metrics"]["auc_pr"], results["runs"][1]["metrics"]["auc_pr"]);
  EXPECT_TRUE(results["runs"][1]["timing"]["encode_s_per_image"].is_null());
  EXPECT_TRUE(std::filesystem::exists(out.path() / "scores" / "corridor" / "HOG.npy"));
}

}  // namespace
}  // namespace vprbench
