// `vprbench invariance` through the real binary, on sets this test builds from drawn images: a layout.json
// set (a textured scene seen through a window that slides sideways, and dimmed) and one in the qut-multilane
// naming; then bad input, each refused with one clear line.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <signal.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vprbench/results/invariance_csv.h"
#include "vprbench/results/invariance_json.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::run_cli;
using testing::write_text;

constexpr int kWidth = 160, kHeight = 120;

// A scene of random rectangles, discs and lines on a gradient: HOG and CoHOG see its edges. `seed` picks the
// place; the scene is wider and taller than one frame so that a frame can move over it.
cv::Mat scene(unsigned seed) {
  cv::RNG rng(seed);
  cv::Mat image(kHeight * 2, kWidth * 2, CV_8UC3);
  for (int y = 0; y < image.rows; ++y) image.row(y).setTo(cv::Scalar(40 + y / 4, 60 + (y * 3) % 50, 90 - y / 6));
  for (int i = 0; i < 60; ++i) {
    const cv::Scalar colour(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256));
    const cv::Point a(rng.uniform(0, image.cols), rng.uniform(0, image.rows));
    const cv::Point b(rng.uniform(0, image.cols), rng.uniform(0, image.rows));
    switch (i % 3) {
      case 0:
        cv::rectangle(image, a, a + cv::Point(rng.uniform(8, 40), rng.uniform(8, 40)), colour, cv::FILLED);
        break;
      case 1:
        cv::circle(image, a, rng.uniform(5, 25), colour, cv::FILLED);
        break;
      default:
        cv::line(image, a, b, colour, rng.uniform(1, 4));
    }
  }
  return image;
}

// The frame at (x, y) of a scene, zoomed in by `zoom` about the frame's centre (forward motion), times `gain`.
cv::Mat frame(const cv::Mat& scene, int x, int y, double zoom = 1, double gain = 1) {
  const double w = kWidth / zoom, h = kHeight / zoom;
  const cv::Rect2d box(x + (kWidth - w) / 2, y + (kHeight - h) / 2, w, h);
  cv::Mat out;
  cv::resize(scene(cv::Rect(box)), out, cv::Size(kWidth, kHeight), 0, 0, cv::INTER_AREA);
  out.convertTo(out, -1, gain);
  return out;
}

void write_image(const fs::path& file, const cv::Mat& image) {
  fs::create_directories(file.parent_path());
  ASSERT_TRUE(cv::imwrite(file.string(), image)) << file;
}

const std::vector<int> kShifts{0, 4, 8, 16, 32, 64};      // px, the "lateral" axis
const std::vector<double> kStops{0, -0.5, -1, -1.5, -2};  // EV, the "exposure" axis

// A layout.json set: place A is scene 1, place B scene 2; the keyframe is A's frame at (40, 40).
fs::path make_layout_set(const fs::path& root) {
  const cv::Mat a = scene(1), b = scene(2);
  write_image(root / "A" / "keyframe.png", frame(a, 40, 40));
  nlohmann::json lateral = {{"name", "lateral"}, {"unit", "px"}, {"steps", nlohmann::json::array()}};
  for (std::size_t i = 0; i < kShifts.size(); ++i) {
    const std::string name = "shift_" + std::to_string(i) + ".png";
    write_image(root / "A" / name, frame(a, 40 + kShifts[i], 40));
    write_image(root / "B" / name, frame(b, 40 + kShifts[i], 40));
    lateral["steps"].push_back({{"value", kShifts[i]},
                                {"label", "shift+" + std::to_string(kShifts[i])},
                                {"same", "A/" + name},
                                {"different", "B/" + name}});
  }
  nlohmann::json exposure = {{"name", "exposure"}, {"unit", "EV"}, {"steps", nlohmann::json::array()}};
  for (std::size_t i = 0; i < kStops.size(); ++i) {
    const std::string name = "ev_" + std::to_string(i) + ".png";
    const double gain = std::pow(2.0, kStops[i]);
    write_image(root / "A" / name, frame(a, 40, 40, 1, gain));
    write_image(root / "B" / name, frame(b, 40, 40, 1, gain));
    exposure["steps"].push_back({{"value", kStops[i]}, {"same", "A/" + name}, {"different", "B/" + name}});
  }
  const nlohmann::json layout = {
      {"format", "vprbench-variations"}, {"version", 1},
      {"name", "drawn-variations"},      {"keyframe", "A/keyframe.png"},
      {"axes", {lateral, exposure}},     {"source", {{"made by", "invariance_command_test"}}}};
  write_text(root / "layout.json", layout.dump(1));
  return root;
}

// The qut-multilane naming: Place1/{0..14}.jpg and Place2/{0..14}.jpg, position i = forward step i / 5 (a
// zoom) and lateral step i % 5 (a shift); Place1/0.jpg is the keyframe.
fs::path make_multilane_set(const fs::path& root) {
  const cv::Mat a = scene(3), b = scene(4);
  for (int i = 0; i < 15; ++i) {
    const int lateral = i % 5, forward = i / 5;
    write_image(root / "Place1" / (std::to_string(i) + ".jpg"), frame(a, 30 + 8 * lateral, 40, 1 + 0.15 * forward));
    write_image(root / "Place2" / (std::to_string(i) + ".jpg"), frame(b, 30 + 8 * lateral, 40, 1 + 0.15 * forward));
  }
  return root;
}

void expect_one_line_error(const CliResult& result, const std::string& must_contain) {
  EXPECT_EQ(result.status, 1) << result.err;
  EXPECT_NE(result.err.find("vprbench: error: "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(must_contain), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
}

// The rows of one technique and axis, in step order.
std::vector<results::InvarianceCsvRow> rows_of(const std::vector<results::InvarianceCsvRow>& rows,
                                               const std::string& technique, const std::string& axis) {
  std::vector<results::InvarianceCsvRow> out;
  for (const auto& row : rows)
    if (row.technique == technique && row.axis == axis) out.push_back(row);
  return out;
}

class InvarianceCommand : public ::testing::Test {
 protected:
  testing::TempDir dir;
  fs::path out = dir.path() / "out";
};

TEST_F(InvarianceCommand, LayoutJsonSetEndToEnd) {
  const fs::path set = make_layout_set(dir.path() / "drawn");
  const auto start = std::chrono::steady_clock::now();
  const CliResult result = run_cli(
      "invariance --dataset " + set.string() + " --technique hog --technique cohog --threads 2 --out " + out.string(),
      dir.path());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("invariance on a layout.json set (11 steps, 23 images) with hog and cohog: %.2f s wall\n", seconds);
  ASSERT_EQ(result.status, 0) << result.err;

  const auto document = results::read_invariance_json(out / "invariance.json");
  EXPECT_TRUE(document.complete);
  EXPECT_EQ(document.protocol, "standard");
  EXPECT_NE(document.command.find("vprbench invariance"), std::string::npos);
  ASSERT_EQ(document.sets.size(), 1u);
  EXPECT_EQ(document.sets[0].layout, "layout.json");
  EXPECT_EQ(document.sets[0].keyframe, "A/keyframe.png");
  EXPECT_EQ(document.sets[0].missing_images, 0u);
  // The keyframe and 2 x (6 + 5) step images, all distinct files.
  EXPECT_EQ(document.sets[0].images, 23u);
  ASSERT_EQ(document.runs.size(), 2u);
  EXPECT_EQ(document.techniques(), (std::vector<std::string>{"hog", "cohog"}));
  for (const auto& run : document.runs) {
    ASSERT_EQ(run.axes.size(), 2u);
    EXPECT_EQ(run.axes[0].axis, "lateral");
    EXPECT_EQ(run.axes[0].unit, "px");
    ASSERT_EQ(run.axes[0].points.size(), kShifts.size());
    EXPECT_EQ(run.axes[0].points[3].value, 16);
    EXPECT_EQ(run.axes[0].points[3].label, "shift+16");
    EXPECT_EQ(run.axes[1].axis, "exposure");
    ASSERT_EQ(run.axes[1].points.size(), kStops.size());
    EXPECT_EQ(run.axes[1].points[2].value, -1);
    EXPECT_FALSE(run.axes[0].shoelace.has_value());  // --protocol standard
    EXPECT_GT(run.self_score, 0);
    EXPECT_TRUE(run.timing.encode_s_per_image.has_value());
  }

  const auto rows = results::read_invariance_csv(out / "invariance.csv");
  EXPECT_EQ(rows.size(), 2u * (kShifts.size() + kStops.size()));
  for (const std::string technique : {"hog", "cohog"}) {
    const auto lateral = rows_of(rows, technique, "lateral");
    ASSERT_EQ(lateral.size(), kShifts.size()) << technique;
    // Shift 0 and 0 EV are the keyframe's own pixels in another file: the keyframe's score against itself.
    EXPECT_NEAR(lateral[0].point.same, 1.0, 1e-9) << technique;
    ASSERT_NE(document.find(document.sets[0].name, technique), nullptr) << technique;
    EXPECT_DOUBLE_EQ(lateral[0].point.same_raw, document.find(document.sets[0].name, technique)->self_score)
        << technique;
    const auto exposure = rows_of(rows, technique, "exposure");
    ASSERT_EQ(exposure.size(), kStops.size()) << technique;
    EXPECT_NEAR(exposure[0].point.same, 1.0, 1e-9) << technique;
    // A frame moved by 64 of its 160 px is not the keyframe.
    EXPECT_LT(lateral.back().point.same, 1.0) << technique;
    for (const auto& row : lateral) {
      EXPECT_FALSE(row.point.same_missing || row.point.different_missing);
      // The margin against the axis's best different-place score, as the CSV says it.
      double top = -INFINITY;
      for (const auto& r : lateral) top = std::max(top, r.point.different);
      EXPECT_NEAR(row.point.margin, row.point.same - top, 1e-12);
    }
  }
}

TEST_F(InvarianceCommand, QutMultilaneNamingEndToEnd) {
  const fs::path set = make_multilane_set(dir.path() / "multilane");
  const auto start = std::chrono::steady_clock::now();
  const CliResult result =
      run_cli("invariance --dataset " + set.string() +
                  " --technique hog --technique cohog --protocol vprbench --no-report --out " + out.string(),
              dir.path());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("invariance on a qut-multilane set (15 positions) with hog and cohog: %.2f s wall\n", seconds);
  ASSERT_EQ(result.status, 0) << result.err;

  const auto document = results::read_invariance_json(out / "invariance.json");
  EXPECT_TRUE(document.complete);
  EXPECT_EQ(document.protocol, "vprbench");
  ASSERT_EQ(document.sets.size(), 1u);
  EXPECT_EQ(document.sets[0].layout, "qut-multilane");
  EXPECT_EQ(document.sets[0].keyframe, "Place1/0.jpg");
  ASSERT_EQ(document.runs.size(), 2u);
  for (const auto& run : document.runs) {
    ASSERT_EQ(run.axes.size(), 1u);
    EXPECT_EQ(run.axes[0].axis, "viewpoint");
    EXPECT_EQ(run.axes[0].unit, "position");
    ASSERT_EQ(run.axes[0].points.size(), 15u);
    for (int i = 0; i < 15; ++i) {
      EXPECT_EQ(run.axes[0].points[i].value, i);
      EXPECT_EQ(run.axes[0].points[i].same_image, "Place1/" + std::to_string(i) + ".jpg");
      EXPECT_EQ(run.axes[0].points[i].different_image, "Place2/" + std::to_string(i) + ".jpg");
    }
    EXPECT_TRUE(run.axes[0].shoelace.has_value());  // --protocol vprbench
  }
  const auto rows = results::read_invariance_csv(out / "invariance.csv");
  ASSERT_EQ(rows.size(), 30u);
  // Position 0 of place 1 is the keyframe's own file.
  for (const std::string technique : {"hog", "cohog"}) {
    const auto viewpoint = rows_of(rows, technique, "viewpoint");
    ASSERT_EQ(viewpoint.size(), 15u) << technique;
    EXPECT_NEAR(viewpoint[0].point.same, 1.0, 1e-12) << technique;
    EXPECT_LT(viewpoint[14].point.same, 1.0) << technique;  // 4 lateral steps and 2 forward away
  }
}

TEST_F(InvarianceCommand, MissingImageScoresZeroAndIsCounted) {
  const fs::path set = make_layout_set(dir.path() / "drawn");
  fs::remove(set / "B" / "shift_3.png");
  const CliResult result = run_cli(
      "invariance --dataset " + set.string() + " --technique hog --no-report --out " + out.string(), dir.path());
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.err.find("missing"), std::string::npos) << result.err;
  const auto document = results::read_invariance_json(out / "invariance.json");
  EXPECT_EQ(document.sets[0].missing_images, 1u);
  EXPECT_EQ(document.runs[0].axes[0].missing_images, 1u);
  EXPECT_EQ(document.runs[0].axes[1].missing_images, 0u);
  const auto lateral = rows_of(results::read_invariance_csv(out / "invariance.csv"), "hog", "lateral");
  ASSERT_EQ(lateral.size(), kShifts.size());
  EXPECT_TRUE(lateral[3].point.different_missing);
  EXPECT_EQ(lateral[3].point.different, 0);
}

TEST_F(InvarianceCommand, ASecondRunWithACacheEncodesNothingAndKeepsTheMeasuredTe) {
  const fs::path set = make_layout_set(dir.path() / "drawn");
  const fs::path cache = dir.path() / "cache";
  const std::string command =
      "invariance --dataset " + set.string() + " --technique hog --no-report --cache " + cache.string() + " --out ";
  ASSERT_EQ(run_cli(command + out.string(), dir.path()).status, 0);
  const CliResult second = run_cli(command + (dir.path() / "out2").string() + " --protocol vprbench", dir.path());
  ASSERT_EQ(second.status, 0) << second.err;
  const auto first_run = results::read_invariance_json(out / "invariance.json").runs[0];
  const auto second_run = results::read_invariance_json(dir.path() / "out2" / "invariance.json").runs[0];
  EXPECT_EQ(first_run.timing.source, "measured");
  EXPECT_EQ(second_run.timing.source, "measured (descriptor cache)");
  EXPECT_EQ(first_run.timing.encode_s_per_image, second_run.timing.encode_s_per_image);
  EXPECT_EQ(first_run.self_score, second_run.self_score);
  std::string notes;
  for (const auto& note : second_run.notes) notes += note;
  EXPECT_NE(notes.find("23 of 23 images read from it"), std::string::npos) << notes;
}

TEST_F(InvarianceCommand, NoTechniqueIsAUsageError) {
  const fs::path set = make_layout_set(dir.path() / "drawn");
  const CliResult result = run_cli("invariance --dataset " + set.string() + " --out " + out.string(), dir.path());
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_NE(result.err.find("--technique is required"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out / "invariance.json"));
}

TEST_F(InvarianceCommand, MissingSetFolder) {
  const fs::path absent = dir.path() / "no-such-set";
  expect_one_line_error(
      run_cli("invariance --dataset " + absent.string() + " --technique hog --out " + out.string(), dir.path()),
      absent.string() + ": no such variation-set folder");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(InvarianceCommand, PrecomputedTechniqueIsRefused) {
  const fs::path set = make_layout_set(dir.path() / "drawn");
  const fs::path scores = testing::write_scores(dir.path() / "scores.npy", 3, 3);
  const CliResult result = run_cli(
      "invariance --dataset " + set.string() + " --technique precomputed:" + scores.string() + " --out " + out.string(),
      dir.path());
  expect_one_line_error(result, "does not work from images");
  EXPECT_NE(result.err.find("precomputed:" + scores.string()), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(InvarianceCommand, UnknownProtocol) {
  const fs::path set = make_layout_set(dir.path() / "drawn");
  expect_one_line_error(
      run_cli("invariance --dataset " + set.string() + " --technique hog --protocol paper --out " + out.string(),
              dir.path()),
      "unknown protocol 'paper'");
}

// Beside other files (an eval's results) is fine; over an earlier analysis only with --force.
TEST_F(InvarianceCommand, EarlierAnalysisNeedsForce) {
  const fs::path set = make_layout_set(dir.path() / "drawn");
  write_text(out / "results.json", "{}");
  const std::string command =
      "invariance --dataset " + set.string() + " --technique hog --no-report --out " + out.string();
  ASSERT_EQ(run_cli(command, dir.path()).status, 0);
  const auto first = fs::last_write_time(out / "invariance.json");

  expect_one_line_error(run_cli(command, dir.path()),
                        (out / "invariance.json").string() + ": an invariance analysis is already there; use --force");
  EXPECT_EQ(fs::last_write_time(out / "invariance.json"), first);

  const CliResult forced = run_cli(command + " --force", dir.path());
  ASSERT_EQ(forced.status, 0) << forced.err;
  EXPECT_TRUE(results::read_invariance_json(out / "invariance.json").complete);
  EXPECT_TRUE(fs::exists(out / "results.json"));  // untouched
}

// SIGTERM while the second set is analysed records the first run (complete: false) and exits 143; --resume then
// analyses only the second and writes what an uninterrupted analysis writes (times and provenance left out).
TEST_F(InvarianceCommand, InterruptedAnalysisRecordsWhatCompletedAndResumes) {
  const fs::path one = make_layout_set(dir.path() / "one"), two = make_layout_set(dir.path() / "two");
  // The second set's images are 20 times larger a side (decoding them takes about a second), so the signal, sent
  // once the first run is recorded, lands while the second is analysed.
  for (const auto& entry : fs::recursive_directory_iterator(two)) {
    if (entry.path().extension() != ".png") continue;
    cv::Mat large;
    cv::resize(cv::imread(entry.path().string()), large, cv::Size(kWidth * 20, kHeight * 20), 0, 0, cv::INTER_CUBIC);
    ASSERT_TRUE(cv::imwrite(entry.path().string(), large));
  }
  const auto command = [&](const fs::path& to) {
    return "invariance --dataset " + one.string() + " --dataset " + two.string() +
           " --technique hog --no-report --out " + to.string();
  };
  const pid_t pid = testing::spawn_cli(command(out), dir.path() / "interrupted.err");
  const int status = testing::interrupt_when(
      pid,
      [&] {
        return fs::exists(out / "invariance.json") &&
               results::read_invariance_json(out / "invariance.json").runs.size() == 1;
      },
      SIGTERM);
  const std::string err = testing::read_text(dir.path() / "interrupted.err");
  ASSERT_EQ(status, 128 + SIGTERM) << err;
  EXPECT_NE(err.find("invariance --resume"), std::string::npos) << err;
  EXPECT_FALSE(results::read_invariance_json(out / "invariance.json").complete);

  const CliResult resumed = run_cli(command(out) + " --resume", dir.path());
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(resumed.err.find("[1/2]"), std::string::npos) << "the first set must not run again:\n" << resumed.err;
  const fs::path whole = dir.path() / "whole";
  ASSERT_EQ(run_cli(command(whole), dir.path()).status, 0);
  const auto comparable = [](const fs::path& file) {
    nlohmann::json j = nlohmann::json::parse(testing::read_text(file));
    for (const char* key : {"created_utc", "command", "machine"}) j.erase(key);
    for (auto& run : j["runs"]) run.erase("timing");
    return j.dump(1);
  };
  EXPECT_EQ(comparable(out / "invariance.json"), comparable(whole / "invariance.json"));
  EXPECT_EQ(testing::read_text(out / "invariance.csv"), testing::read_text(whole / "invariance.csv"));
}

}  // namespace
}  // namespace vprbench
