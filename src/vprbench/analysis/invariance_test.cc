// analyse_invariance on small sets written by the test, with the real hog technique and with two tiny
// techniques whose scores are known by hand. What is asserted follows from the construction: the keyframe
// against itself (or a byte copy of it) scores the self-score, so 1 on the common scale; HOG's cosine is
// symmetric, so both directions give the same raw scores; a missing image scores 0 and is counted.
#include "vprbench/analysis/invariance.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/dataset/variations/variation_layouts.h"
#include "vprbench/testing/create_as.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::analysis {
namespace {

namespace fs = std::filesystem;
using vprbench::testing::TempDir;

// A smooth random texture (a 12 x 9 grid of random grey levels, upsampled), shifted right by `shift` px.
cv::Mat texture(int seed, int shift) {
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  cv::Mat small(9, 12, CV_8UC3);
  rng.fill(small, cv::RNG::UNIFORM, 0, 256);
  cv::Mat big;
  cv::resize(small, big, cv::Size(96, 72), 0, 0, cv::INTER_CUBIC);
  const cv::Mat move = (cv::Mat_<double>(2, 3) << 1, 0, shift, 0, 1, 0);
  cv::Mat shifted;
  cv::warpAffine(big, shifted, move, big.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return shifted;
}

void write_png(const fs::path& file, const cv::Mat& image) {
  fs::create_directories(file.parent_path());
  ASSERT_TRUE(cv::imwrite(file.string(), image)) << file;
}

// A layout.json set: place A (seed 1) shifted 0, 4, 8 px, place B (seed 2) likewise. Axis "shift" starts
// with a byte copy of the keyframe; axis "again" with the keyframe's own path. 7 distinct images.
fs::path write_shift_set(const fs::path& root) {
  write_png(root / "A/keyframe.png", texture(1, 0));
  fs::copy_file(root / "A/keyframe.png", root / "A/copy.png");
  write_png(root / "A/shift4.png", texture(1, 4));
  write_png(root / "A/shift8.png", texture(1, 8));
  for (int s : {0, 4, 8})
    write_png(root / "B" / std::string("shift").append(std::to_string(s)).append(".png"), texture(2, s));
  std::ofstream(root / "layout.json") << R"({
    "format": "vprbench-variations", "version": 1, "name": "shift-set", "keyframe": "A/keyframe.png",
    "axes": [
      {"name": "shift", "unit": "px", "steps": [
        {"value": 0, "label": "0 px", "same": "A/copy.png", "different": "B/shift0.png"},
        {"value": 4, "same": "A/shift4.png", "different": "B/shift4.png"},
        {"value": 8, "same": "A/shift8.png", "different": "B/shift8.png"}]},
      {"name": "again", "unit": "px", "steps": [
        {"value": 0, "same": "A/keyframe.png", "different": "B/shift0.png"},
        {"value": 8, "same": "A/shift8.png", "different": "B/shift8.png"}]}
    ]})";
  return root;
}

std::unique_ptr<ImageTechnique> hog() { return vprbench::testing::create_as<ImageTechnique>("hog"); }

results::InvarianceRun analyse(const VariationSet& set, const ImageTechnique& technique, Protocol protocol) {
  InvarianceOptions options;
  options.protocol = protocol;
  return analyse_invariance(set, technique, technique.name(), technique.spec(), options);
}

using testing::error_of;

TEST(InvarianceAnalysis, ZeroVariationScoresTheKeyframesOwnScoreWithHog) {
  TempDir dir;
  const VariationSet set = load_variation_set(write_shift_set(dir.path() / "shift"));
  const auto technique = hog();

  const auto start = std::chrono::steady_clock::now();
  const results::InvarianceRun run = analyse(set, *technique, Protocol::kStandard);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("analyse_invariance, hog, 7 images of 96 x 72, 5 steps on 2 axes: %.3f s\n", wall_s);

  EXPECT_EQ(run.set, "shift");
  EXPECT_EQ(run.technique.name, "hog");
  EXPECT_EQ(run.technique.spec, technique->spec());
  EXPECT_NEAR(run.self_score, 1.0, 1e-9);  // a cosine of a vector with itself
  ASSERT_EQ(run.axes.size(), 2u);
  const auto& shift = run.axes[0];
  EXPECT_EQ(shift.axis, "shift");
  EXPECT_EQ(shift.unit, "px");
  ASSERT_EQ(shift.points.size(), 3u);
  // A byte copy of the keyframe: the same pixels, the same descriptor, the same score.
  EXPECT_EQ(shift.points[0].same_raw, run.self_score);
  EXPECT_EQ(shift.points[0].same, 1.0);
  EXPECT_EQ(shift.points[0].label, "0 px");
  EXPECT_EQ(shift.points[0].same_image, "A/copy.png");
  EXPECT_EQ(shift.points[2].value, 8.0);
  // The keyframe's own path.
  EXPECT_EQ(run.axes[1].points[0].same_raw, run.self_score);
  EXPECT_EQ(run.axes[1].points[0].same, 1.0);

  double area = 0, highest_different = -1;
  for (const auto& point : shift.points) {
    area += point.same - point.different;
    highest_different = std::max(highest_different, point.different);
    // HOG blocks are non-negative histograms: a cosine in (0, 1].
    EXPECT_GT(point.different_raw, 0.0);
    EXPECT_LE(point.different_raw, 1.0 + 1e-12);
    EXPECT_FALSE(point.same_missing || point.different_missing);
    EXPECT_EQ(point.same, point.same_raw / run.self_score);
  }
  EXPECT_NEAR(shift.area_between, area, 1e-12);
  for (const auto& point : shift.points) EXPECT_NEAR(point.margin, point.same - highest_different, 1e-12);
  EXPECT_EQ(shift.missing_images, 0u);
  EXPECT_FALSE(shift.shoelace.has_value());  // standard protocol
  EXPECT_TRUE(run.notes.empty());

  ASSERT_TRUE(run.timing.encode_s_per_image && run.timing.match_s_per_pair && run.timing.decode_s_per_image);
  EXPECT_GT(*run.timing.encode_s_per_image, 0.0);
  EXPECT_GT(*run.timing.match_s_per_pair, 0.0);
  EXPECT_EQ(run.timing.source, "measured");
  std::printf("hog t_e %.2f ms, t_m %.4f ms per pair, decode %.2f ms per image\n", 1e3 * *run.timing.encode_s_per_image,
              1e3 * *run.timing.match_s_per_pair, 1e3 * *run.timing.decode_s_per_image);

  // HOG's cosine is symmetric: the vprbench direction gives the same raw scores, and adds the shoelace.
  const results::InvarianceRun original = analyse(set, *technique, Protocol::kVprBench);
  ASSERT_EQ(original.axes.size(), 2u);
  for (std::size_t i = 0; i < shift.points.size(); ++i) {
    EXPECT_NEAR(original.axes[0].points[i].same_raw, shift.points[i].same_raw, 1e-12);
    EXPECT_NEAR(original.axes[0].points[i].different_raw, shift.points[i].different_raw, 1e-12);
  }
  EXPECT_TRUE(original.axes[0].shoelace.has_value());

  const results::VariationSetFacts facts = describe_variation_set(set);
  EXPECT_EQ(facts.name, "shift");
  EXPECT_EQ(facts.layout, "layout.json");
  EXPECT_EQ(facts.keyframe, "A/keyframe.png");
  EXPECT_EQ(facts.path, set.root.string());
  EXPECT_EQ(facts.images, 7u);
  EXPECT_EQ(facts.missing_images, 0u);
}

TEST(InvarianceAnalysis, MissingImageScoresZeroAndIsCounted) {
  TempDir dir;
  const fs::path root = write_shift_set(dir.path() / "shift");
  fs::remove(root / "A/shift4.png");  // same-place image of step 1 of "shift"
  const VariationSet set = load_variation_set(root);
  EXPECT_EQ(describe_variation_set(set).missing_images, 1u);
  const auto technique = hog();

  // Standard: only the missing image scores 0.
  const results::InvarianceRun run = analyse(set, *technique, Protocol::kStandard);
  const auto& step = run.axes[0].points[1];
  EXPECT_TRUE(step.same_missing);
  EXPECT_FALSE(step.different_missing);
  EXPECT_EQ(step.same_raw, 0.0);
  EXPECT_EQ(step.same, 0.0);
  EXPECT_GT(step.different_raw, 0.0);
  EXPECT_EQ(run.axes[0].missing_images, 1u);
  EXPECT_EQ(run.axes[1].missing_images, 0u);
  ASSERT_EQ(run.notes.size(), 1u);
  EXPECT_EQ(run.notes[0].rfind("1 of 7 images was not found and scored 0", 0), 0u) << run.notes[0];
  EXPECT_NE(run.notes[0].find("A/shift4.png"), std::string::npos) << run.notes[0];

  // vprbench, as the original: both scores of the step are 0.
  const results::InvarianceRun original = analyse(set, *technique, Protocol::kVprBench);
  const auto& original_step = original.axes[0].points[1];
  EXPECT_TRUE(original_step.same_missing);
  EXPECT_FALSE(original_step.different_missing);
  EXPECT_EQ(original_step.same_raw, 0.0);
  EXPECT_EQ(original_step.different_raw, 0.0);
  EXPECT_EQ(original_step.different, 0.0);
  EXPECT_GT(original.axes[0].points[2].different_raw, 0.0);  // the other steps keep their scores
  EXPECT_EQ(original.axes[0].missing_images, 1u);
  ASSERT_EQ(original.notes.size(), 1u);

  // A missing different-place image under vprbench zeroes its step's same-place score too.
  fs::remove(root / "B/shift8.png");
  const results::InvarianceRun both = analyse(set, *technique, Protocol::kVprBench);
  for (const auto& axis : both.axes) {
    const auto& last = axis.points.back();  // step 8 px of both axes
    EXPECT_TRUE(last.different_missing);
    EXPECT_EQ(last.same_raw, 0.0);
    EXPECT_EQ(last.same, 0.0);
  }
  EXPECT_EQ(both.axes[0].missing_images, 2u);
  EXPECT_EQ(both.axes[1].missing_images, 1u);
  EXPECT_EQ(describe_variation_set(set).missing_images, 2u);
}

TEST(InvarianceAnalysis, MissingKeyframeThrowsNamingTheFile) {
  TempDir dir;
  const fs::path root = write_shift_set(dir.path() / "shift");
  const VariationSet set = load_variation_set(root);
  fs::remove(root / "A/keyframe.png");
  const auto technique = hog();
  EXPECT_EQ(error_of([&] { analyse(set, *technique, Protocol::kStandard); }),
            (root / "A/keyframe.png").string() + ": keyframe not found");
  EXPECT_EQ(error_of([&] { load_variation_set(root); }), (root / "A/keyframe.png").string() + ": keyframe not found");
}

// Descriptor = the image's mean grey level m; score(query, ref) = 1000 m_query + m_ref + offset: not
// symmetric, so the direction shows in the score.
class AsymmetricTechnique : public ImageTechnique {
 public:
  explicit AsymmetricTechnique(double offset = 0) : offset_(offset) {}
  std::string name() const override { return "asymmetric"; }
  std::string spec() const override { return "asymmetric"; }
  Descriptor encode(const cv::Mat& bgr) const override {
    Descriptor d;
    d.values = cv::Mat(1, 1, CV_64F, cv::Scalar(cv::mean(bgr)[0]));
    return d;
  }
  void match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                 Protocol) const override {
    for (std::size_t r = 0; r < refs.size(); ++r)
      out_row[r] = 1000 * query.values.at<double>(0) + refs[r].values.at<double>(0) + offset_;
  }

 private:
  double offset_;
};

// Keyframe grey 10, place A's varied image grey 20, place B's grey 30.
VariationSet write_grey_set(const fs::path& root) {
  write_png(root / "A/key.png", cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(10)));
  write_png(root / "A/varied.png", cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(20)));
  write_png(root / "B/other.png", cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(30)));
  std::ofstream(root / "layout.json") << R"({"format": "vprbench-variations", "version": 1,
    "keyframe": "A/key.png", "axes": [{"name": "grey", "unit": "level", "steps": [
      {"value": 0, "same": "A/key.png", "different": "B/other.png"},
      {"value": 10, "same": "A/varied.png", "different": "B/other.png"}]}]})";
  return load_variation_set(root);
}

TEST(InvarianceAnalysis, DirectionFollowsTheProtocol) {
  TempDir dir;
  const VariationSet set = write_grey_set(dir.path() / "grey");
  const AsymmetricTechnique technique;

  // Standard: query = the varied image, map = [keyframe]. Self 1000*10 + 10 = 10010; same at step 1
  // 1000*20 + 10 = 20010; different 1000*30 + 10 = 30010.
  const results::InvarianceRun standard = analyse(set, technique, Protocol::kStandard);
  EXPECT_EQ(standard.self_score, 10010.0);
  const auto& s = standard.axes[0].points;
  EXPECT_EQ(s[0].same_raw, 10010.0);
  EXPECT_EQ(s[0].same, 1.0);
  EXPECT_EQ(s[1].same_raw, 20010.0);
  EXPECT_EQ(s[1].different_raw, 30010.0);
  EXPECT_DOUBLE_EQ(s[1].same, 20010.0 / 10010.0);
  EXPECT_DOUBLE_EQ(s[1].different, 30010.0 / 10010.0);
  // Margins against the highest different score 30010/10010: (10010 - 30010)/10010 and (20010 - 30010)/10010;
  // both <= 0, so the limit is step 0.
  EXPECT_NEAR(s[0].margin, -20000.0 / 10010.0, 1e-12);
  EXPECT_NEAR(s[1].margin, -10000.0 / 10010.0, 1e-12);
  EXPECT_EQ(standard.axes[0].limit, 0u);
  EXPECT_NEAR(standard.axes[0].area_between, (10010.0 - 30010.0 + 20010.0 - 30010.0) / 10010.0, 1e-12);

  // vprbench: query = keyframe, map = [varied image]. Same at step 1 1000*10 + 20 = 10020; different
  // 1000*10 + 30 = 10030.
  const results::InvarianceRun original = analyse(set, technique, Protocol::kVprBench);
  EXPECT_EQ(original.self_score, 10010.0);
  const auto& o = original.axes[0].points;
  EXPECT_EQ(o[1].same_raw, 10020.0);
  EXPECT_EQ(o[1].different_raw, 10030.0);
  EXPECT_DOUBLE_EQ(o[1].same, 10020.0 / 10010.0);
  ASSERT_TRUE(original.axes[0].shoelace.has_value());
}

TEST(InvarianceAnalysis, SelfScoreMustBePositiveAndFinite) {
  TempDir dir;
  const VariationSet set = write_grey_set(dir.path() / "grey");
  // Self-score 1000*10 + 10 - 10010 = 0.
  const AsymmetricTechnique zero(-10010);
  EXPECT_EQ(error_of([&] { analyse(set, zero, Protocol::kStandard); }),
            std::string("asymmetric: the keyframe ")
                .append(set.resolve(set.keyframe).string())
                .append(" scores 0 against itself; the common scale divides by that score, which must be positive "
                        "and finite"));
  const AsymmetricTechnique nan(std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(error_of([&] { analyse(set, nan, Protocol::kStandard); }).find("against itself"), std::string::npos);
}

TEST(InvarianceAnalysis, QutMultilaneNamingWithHog) {
  TempDir dir;
  const fs::path root = dir.path() / "qut";
  for (int i = 0; i < 15; ++i) {
    // Position i: forward i / 5 (a zoom-free stand-in: a larger shift), lateral i % 5.
    const int shift = 2 * (i % 5) + 6 * (i / 5);
    const std::string image = std::to_string(i) + ".jpg";
    write_png(root / "Place1" / image, texture(5, shift));
    if (i != 14) write_png(root / "Place2" / image, texture(6, shift));
  }
  const VariationSet set = load_variation_set(root);
  ASSERT_EQ(set.layout, "qut-multilane");
  const auto technique = hog();
  const results::InvarianceRun run = analyse(set, *technique, Protocol::kStandard);
  ASSERT_EQ(run.axes.size(), 1u);
  ASSERT_EQ(run.axes[0].points.size(), 15u);
  EXPECT_EQ(run.axes[0].points[0].same, 1.0);  // Place1/0.jpg is the keyframe
  EXPECT_TRUE(run.axes[0].points[14].different_missing);
  EXPECT_EQ(run.axes[0].points[14].different, 0.0);
  EXPECT_EQ(run.axes[0].missing_images, 1u);
  EXPECT_EQ(describe_variation_set(set).images, 30u);
  ASSERT_EQ(run.notes.size(), 1u);
  EXPECT_EQ(run.notes[0].rfind("1 of 30 images was not found", 0), 0u) << run.notes[0];
}

}  // namespace
}  // namespace vprbench::analysis
