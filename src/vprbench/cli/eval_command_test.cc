// Bad input through the real CLI: each case must end with one clear error line naming the file and the
// problem (exit status 1), never a crash, and must not leave a complete-looking result behind.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vprbench/io/npy.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/npz_writer.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;

using testing::CliResult;
using testing::make_dataset;
using testing::run_cli;
using testing::write_scores;
using testing::write_text;

void expect_one_line_error(const CliResult& result, const std::string& must_contain) {
  EXPECT_EQ(result.status, 1) << result.err;
  EXPECT_NE(result.err.find("vprbench: error: "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(must_contain), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

class EvalBadInput : public ::testing::Test {
 protected:
  testing::TempDir dir;
  std::string eval(const fs::path& dataset, const std::string& technique) {
    return "eval --no-report --dataset " + dataset.string() + " --technique " + technique + " --out " +
           (dir.path() / "out").string();
  }
};

TEST_F(EvalBadInput, MissingGroundTruth) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  fs::remove(dataset / "ground_truth.csv");
  const auto scores = write_scores(dir.path() / "s.npy", 3, 3);
  expect_one_line_error(run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path()), (dataset).string());
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "results.json"));
}

TEST_F(EvalBadInput, MalformedNpyHeader) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  const fs::path scores = dir.path() / "bad.npy";
  write_text(scores, std::string("\x93NUMPY\x01\x00\x10\x00{'descr': <f8 }\n", 26) + std::string(72, '\0'));
  expect_one_line_error(run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path()), scores.string());
}

TEST_F(EvalBadInput, TruncatedFile) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  const auto scores = write_scores(dir.path() / "s.npy", 3, 3);
  fs::resize_file(scores, fs::file_size(scores) - 20);
  const auto result = run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path());
  expect_one_line_error(result, scores.string());
  EXPECT_NE(result.err.find("truncated"), std::string::npos) << result.err;
}

TEST_F(EvalBadInput, SizeMismatchNamesBothSizes) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  const auto scores = write_scores(dir.path() / "s.npy", 3, 4);
  const auto result = run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path());
  expect_one_line_error(result, "3 x 4");
  EXPECT_NE(result.err.find("3 refs"), std::string::npos) << result.err;
}

TEST_F(EvalBadInput, NonIntegerImageName) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  cv::imwrite((dataset / "query" / "frame_a.png").string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(1, 2, 3)));
  const auto scores = write_scores(dir.path() / "s.npy", 3, 3);
  expect_one_line_error(run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path()), "frame_a.png");
}

TEST_F(EvalBadInput, EmptyQueryFolder) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  for (const auto& entry : fs::directory_iterator(dataset / "query")) fs::remove(entry.path());
  const auto scores = write_scores(dir.path() / "s.npy", 3, 3);
  expect_one_line_error(run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path()), "query");
}

TEST_F(EvalBadInput, MissingImageInTheSequence) {
  const auto dataset = make_dataset(dir.path() / "ds", 4);
  fs::remove(dataset / "query" / "2.png");
  const auto scores = write_scores(dir.path() / "s.npy", 4, 4);
  expect_one_line_error(run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path()), "2.png");
}

TEST_F(EvalBadInput, UnknownTechnique) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  expect_one_line_error(run_cli(eval(dataset, "nosuch:x=1"), dir.path()), "unknown technique 'nosuch'");
}

TEST_F(EvalBadInput, NanScoresAreReportedNotRanked) {
  const auto dataset = make_dataset(dir.path() / "ds", 4, /*with_images=*/false);
  const auto scores = write_scores(dir.path() / "s.npy", 4, 4, /*nan_at=*/5);  // query 1, ref 1
  const auto result = run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path());
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.err.find("NaN"), std::string::npos) << result.err;
  std::ifstream in(dir.path() / "out" / "results.json");
  const auto results = nlohmann::json::parse(in);
  const auto& run = results["runs"][0];
  EXPECT_FALSE(run["notes"].empty());
  // Query 1's only true match is the NaN: it must not count as correct.
  std::ifstream csv(dir.path() / "out" / "per_query" / "ds" / "s.csv");
  std::string line;
  std::getline(csv, line);
  std::getline(csv, line);
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("1,", 0), 0u) << line;
  EXPECT_EQ(line.find(",1,1"), std::string::npos) << line;
}

// Before: +inf was a query's top-1 without a word. Now it ranks like NaN (below every finite score) and is
// warned about and noted, counted as infinite.
TEST_F(EvalBadInput, InfiniteScoresAreReportedLikeNaN) {
  const auto dataset = make_dataset(dir.path() / "ds", 4, /*with_images=*/false);
  const auto scores = write_scores(dir.path() / "s.npy", 4, 4, /*nan_at=*/6, HUGE_VAL);  // query 1, ref 2
  const auto result = run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path());
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.err.find("1 queries have non-finite scores (0 NaN, 1 infinite"), std::string::npos) << result.err;
  std::ifstream in(dir.path() / "out" / "results.json");
  const auto run = nlohmann::json::parse(in)["runs"][0];
  ASSERT_FALSE(run["notes"].empty());
  EXPECT_NE(run["notes"][0].get<std::string>().find("1 infinite pairs"), std::string::npos) << run["notes"];
  EXPECT_DOUBLE_EQ(run["metrics"]["accuracy"].get<double>(), 1.0);  // query 1's top-1 is its finite best, ref 1
}

// Before: a query whose refs were all out of range silently became a new place. Now the warning names it
// and results.json lists it, whether the map size is known up front (images) or only from the scores.
TEST_F(EvalBadInput, QueryWhoseRefsAreAllOutOfRangeIsNamed) {
  for (const bool with_images : {true, false}) {
    SCOPED_TRACE(with_images ? "with images" : "ground truth alone");
    fs::remove_all(dir.path() / "out");
    const auto dataset = make_dataset(dir.path() / (with_images ? "ds" : "gt_only"), 4, with_images);
    write_text(dataset / "ground_truth.csv", "query,refs\n0,0\n1,7 9\n2,2 8\n3,3\n");
    const auto scores = write_scores(dir.path() / "s.npy", 4, 4);
    const auto result = run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path());
    EXPECT_EQ(result.status, 0) << result.err;
    EXPECT_NE(result.err.find("vprbench: warning: " + (dataset / "ground_truth.csv").string() +
                              ": dropped 3 ground-truth ref indices outside 0..3; 1 query lost every ref and now "
                              "counts as a true negative (new place): 1\n"),
              std::string::npos)
        << result.err;
    std::ifstream in(dir.path() / "out" / "results.json");
    const auto facts = nlohmann::json::parse(in)["runs"][0]["dataset"];
    EXPECT_EQ(facts["ground_truth_emptied_queries"], nlohmann::json::array({1})) << facts;
    EXPECT_EQ(facts["ground_truth_dropped_refs"].get<int>(), 3);
    EXPECT_EQ(facts["true_negatives"].get<int>(), 1);
  }
}

TEST_F(EvalBadInput, RepeatedGroundTruthRowIsNamedWithBothLines) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  write_text(dataset / "ground_truth.csv", "query,refs\n0,0\n1,1\n1,2\n");
  const auto scores = write_scores(dir.path() / "s.npy", 3, 3);
  expect_one_line_error(run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path()),
                        (dataset / "ground_truth.csv").string() + ": query 1 appears twice (lines 3 and 4)");
  write_text(dataset / "ground_truth.csv", "query,refs\n0,0\n2,2\n");
  expect_one_line_error(run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path()),
                        ": query 1 missing (line 3 has query 2");
}

TEST_F(EvalBadInput, UnknownPrecomputedKeyIsNamedNotTakenAsPath) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  const auto scores = write_scores(dir.path() / "s.npy", 3, 3);
  const auto result = run_cli(eval(dataset, "precomputed:" + scores.string() + ",foo=1"), dir.path());
  expect_one_line_error(result, "precomputed: unknown parameter 'foo' (known: path, distance, name)");
  EXPECT_EQ(result.err.find("not found"), std::string::npos) << result.err;
}

// A PyTorch user's np.savez of `.half()` descriptors, written here byte for byte (no Python needed).
TEST_F(EvalBadInput, NpzOfFloat16DescriptorsRuns) {
  const auto dataset = make_dataset(dir.path() / "ds", 3, /*with_images=*/false);
  const std::uint16_t eye[9] = {0x3c00, 0, 0, 0, 0x3c00, 0, 0, 0, 0x3c00};  // float16 identity, 3 x 3
  const fs::path bundle = dir.path() / "mine.npz";
  testing::write_npz(bundle,
                     {{"query.npy", testing::npy_file_bytes("<f2", {3, 3}, eye, sizeof(eye))},
                      {"ref.npy", testing::npy_file_bytes("<f2", {3, 3}, eye, sizeof(eye))}},
                     /*compressed=*/true);
  const auto result = run_cli(eval(dataset, "precomputed:" + bundle.string()), dir.path());
  EXPECT_EQ(result.status, 0) << result.err;
  std::ifstream in(dir.path() / "out" / "results.json");
  const auto run = nlohmann::json::parse(in)["runs"][0];
  EXPECT_EQ(run["technique"]["name"], "mine");
  EXPECT_EQ(run["descriptor"]["dtype"], "float16");
  EXPECT_DOUBLE_EQ(run["metrics"]["accuracy"].get<double>(), 1.0);
}

TEST_F(EvalBadInput, GroundTruthOnlyDatasetRunsPrecomputed) {
  const auto dataset = make_dataset(dir.path() / "ds", 3, /*with_images=*/false);
  const auto scores = write_scores(dir.path() / "s.npy", 3, 3);
  const auto result = run_cli(eval(dataset, "precomputed:" + scores.string()), dir.path());
  EXPECT_EQ(result.status, 0) << result.err;
  std::ifstream in(dir.path() / "out" / "results.json");
  const auto results = nlohmann::json::parse(in);
  EXPECT_EQ(results["runs"][0]["dataset"]["refs"].get<int>(), 3);
  EXPECT_DOUBLE_EQ(results["runs"][0]["metrics"]["accuracy"].get<double>(), 1.0);
}

}  // namespace
}  // namespace vprbench
