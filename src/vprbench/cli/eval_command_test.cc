// Bad input through the real CLI: each case must end with one clear error line naming the file and the
// problem (exit status 1), never a crash, and must not leave a complete-looking result behind.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vprbench/io/npy.h"
#include "vprbench/testing/blank_png.h"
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

// Images: a damaged or oversized image is one error naming it (or, when allowed, a counted warning),
// the folder listing names the real fault, and progress shows in a log.

// A query image cut short, as an interrupted copy leaves it: `index`.jpg replacing `index`.png.
fs::path truncate_query_image(const fs::path& dataset, int index, std::uintmax_t bytes) {
  const fs::path file = dataset / "query" / (std::to_string(index) + ".jpg");
  fs::remove(dataset / "query" / (std::to_string(index) + ".png"));
  cv::Mat image(120, 160, CV_8UC3);
  cv::randu(image, 0, 256);
  cv::imwrite(file.string(), image);
  fs::resize_file(file, bytes);
  return file;
}

TEST_F(EvalBadInput, TruncatedJpegIsOneErrorNamingTheFile) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  const fs::path file = truncate_query_image(dataset, 1, 700);
  // Before: libjpeg's "Premature end of JPEG file" (no file name) and exit 0.
  const auto result = run_cli(eval(dataset, "hog"), dir.path());
  expect_one_line_error(result, file.string() + ": truncated JPEG: ");
  EXPECT_EQ(result.err.find("Premature end"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "results.json"));
}

TEST_F(EvalBadInput, AllowDamagedImagesDecodesThemAndCountsThem) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  const fs::path file = truncate_query_image(dataset, 1, 700);
  const auto result = run_cli(eval(dataset, "hog") + " --allow-damaged-images", dir.path());
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.err.find("vprbench: warning: hog on ds: 1 damaged image decoded anyway (--allow-damaged-images): " +
                            file.string() + " (truncated JPEG: "),
            std::string::npos)
      << result.err;
  EXPECT_EQ(result.err.find("Premature end"), std::string::npos) << result.err;
  std::ifstream in(dir.path() / "out" / "results.json");
  const auto notes = nlohmann::json::parse(in)["runs"][0]["notes"];
  EXPECT_EQ(std::count_if(notes.begin(), notes.end(),
                          [&](const auto& note) {
                            return note.template get<std::string>().rfind(
                                       "1 damaged image decoded anyway (--allow-damaged-images): " + file.string(),
                                       0) == 0;
                          }),
            1)
      << notes;
}

// run_cli that also measures the peak resident memory of the vprbench process (wait4 gives that one
// child's rusage; the test process's own would include every earlier test).
long run_cli_peak_rss_kb(const std::string& args, const fs::path& scratch, CliResult& result) {
  const std::string command =
      "exec " + testing::vprbench_binary() + " " + args + " 2> " + (scratch / "stderr.txt").string() + " > /dev/null";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int raw = 0;
  rusage usage{};
  wait4(pid, &raw, 0, &usage);
  std::ifstream in(scratch / "stderr.txt");
  std::stringstream text;
  text << in.rdbuf();
  result = {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text.str(), {}};
  return usage.ru_maxrss;
}

TEST_F(EvalBadInput, OversizedImageIsRefusedBeforeDecoding) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  const fs::path file = dataset / "query" / "1.png";
  testing::write_blank_png(file, 25000, 25000);  // ~500 KB on disk, 1.9 GB decoded
  CliResult result;
  const long peak_kb = run_cli_peak_rss_kb(eval(dataset, "hog"), dir.path(), result);
  expect_one_line_error(result, file.string() +
                                    ": image is 25000 x 25000 (625000000 pixels), over the limit of "
                                    "100000000 pixels");
  EXPECT_LT(peak_kb, 400 * 1024) << "the image was decoded before it was refused";
  // The limit is the user's to raise or lower.
  const auto lowered = run_cli(eval(dataset, "hog") + " --max-image-pixels 63", dir.path());
  expect_one_line_error(lowered, (dataset / "query" / "0.png").string() + ": image is 8 x 8 (64 pixels)");
  expect_one_line_error(run_cli(eval(dataset, "hog") + " --max-image-pixels 0", dir.path()), "--max-image-pixels");
}

TEST_F(EvalBadInput, SymbolicLinkLoopInTheQueryFolderIsAnError) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  fs::remove(dataset / "query" / "2.png");
  fs::create_symlink("2.png", dataset / "query" / "2.png");
  // Before: "vprbench: internal error: filesystem error: ..." and exit 2.
  expect_one_line_error(run_cli(eval(dataset, "hog"), dir.path()),
                        (dataset / "query" / "2.png").string() + ": cannot read: symbolic link loop");
}

TEST_F(EvalBadInput, ProgressLinesInALogForEncodingAndMatching) {
  const auto dataset = make_dataset(dir.path() / "ds", 3);
  // Every step instead of every 5 s; stderr is a file here, so plain lines, no \r.
  ::setenv("VPRBENCH_PROGRESS_INTERVAL_S", "0", 1);
  const auto result = run_cli(eval(dataset, "hog"), dir.path());
  ::unsetenv("VPRBENCH_PROGRESS_INTERVAL_S");
  EXPECT_EQ(result.status, 0) << result.err;
  // Some step line, whichever: a worker that finds another printing skips its own line (core/progress.cc).
  EXPECT_NE(result.err.find("/6 images ("), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("hog: encoding done: 6 images in "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("/3 queries ("), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("hog: matching 3 x 3 done: 3 queries in "), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find('\r'), std::string::npos) << result.err;
}

}  // namespace
}  // namespace vprbench
