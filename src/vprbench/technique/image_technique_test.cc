#include "vprbench/technique/image_technique.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "vprbench/core/error.h"
#include "vprbench/technique/image_scorer.h"
#include "vprbench/testing/technique_scores.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

// A toy technique: the descriptor is the image's mean blue value; score = -|difference|.
class MeanBlue : public ImageTechnique {
 public:
  std::string name() const override { return "meanblue"; }
  std::string spec() const override { return "meanblue"; }
  Descriptor encode(const cv::Mat& bgr) const override {
    ++encodes;
    Descriptor d;
    d.values = (cv::Mat_<float>(1, 1) << static_cast<float>(cv::mean(bgr)[0]));
    return d;
  }
  void match_one(const Descriptor& q, const std::vector<Descriptor>& refs, double* out,
                 Protocol protocol) const override {
    ++match_ones;
    vprbench_matches += protocol == Protocol::kVprBench;
    for (std::size_t r = 0; r < refs.size(); ++r)
      out[r] = -std::fabs(static_cast<double>(q.values.at<float>(0, 0)) - refs[r].values.at<float>(0, 0));
  }
  Descriptor to_float64(const Descriptor& d) const override {
    Descriptor out;
    d.values.convertTo(out.values, CV_64F);
    return out;
  }
  mutable std::atomic<int> encodes{0}, match_ones{0}, vprbench_matches{0};
};

// Handles float64 descriptors too (the float64 t_m run).
class MeanBlue64 : public MeanBlue {
  void match_one(const Descriptor& q, const std::vector<Descriptor>& refs, double* out,
                 Protocol protocol) const override {
    ++match_ones;
    vprbench_matches += protocol == Protocol::kVprBench;
    auto value = [](const Descriptor& d) {
      return d.values.depth() == CV_64F ? d.values.at<double>(0, 0) : static_cast<double>(d.values.at<float>(0, 0));
    };
    for (std::size_t r = 0; r < refs.size(); ++r) out[r] = -std::fabs(value(q) - value(refs[r]));
  }
};

Dataset write_dataset(const testing::TempDir& dir, const std::vector<int>& query_blue,
                      const std::vector<int>& ref_blue) {
  Dataset d;
  d.root = dir.path();
  std::filesystem::create_directories(dir.path() / "query");
  std::filesystem::create_directories(dir.path() / "ref");
  for (std::size_t i = 0; i < query_blue.size(); ++i) {
    const auto p = dir.path() / "query" / (std::to_string(i) + ".png");
    cv::imwrite(p.string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(query_blue[i], 0, 0)));
    d.query_images.push_back(p);
  }
  for (std::size_t i = 0; i < ref_blue.size(); ++i) {
    const auto p = dir.path() / "ref" / (std::to_string(i) + ".png");
    cv::imwrite(p.string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(ref_blue[i], 0, 0)));
    d.ref_images.push_back(p);
  }
  d.num_queries = query_blue.size();
  d.num_refs = ref_blue.size();
  return d;
}

TEST(ImageTechnique, EvaluateScoresEveryPairAndTimesThePaperWay) {
  testing::TempDir dir;
  const Dataset dataset = write_dataset(dir, {10, 50, 90}, {0, 50, 100, 90});
  MeanBlue64 technique;
  RunContext context;
  context.threads = 2;
  const auto out = testing::evaluate_whole(technique, dataset, context);
  ASSERT_EQ(out.scores.rows, 3u);
  ASSERT_EQ(out.scores.cols, 4u);
  EXPECT_EQ(out.scores.at(0, 0), -10.0);
  EXPECT_EQ(out.scores.at(1, 1), 0.0);
  EXPECT_EQ(out.scores.at(2, 2), -10.0);
  EXPECT_EQ(out.scores.at(2, 3), 0.0);
  EXPECT_EQ(technique.encodes.load(), 7);  // every query and ref, once
  // 3 match_one for the matrix (default match_all), 3 for t_m, and at least 1 for the float64 t_m.
  EXPECT_GE(technique.match_ones.load(), 7);
  ASSERT_TRUE(out.timing.encode_s_per_image && out.timing.match_s_per_pair && out.timing.decode_s_per_image &&
              out.timing.encode_wall_s && out.timing.match_wall_s && out.timing.match_s_per_pair_float64);
  EXPECT_GT(*out.timing.encode_s_per_image, 0.0);
  EXPECT_EQ(out.timing.source, "measured");
  ASSERT_TRUE(out.descriptor);
  EXPECT_EQ(out.descriptor->dims, 1u);
  EXPECT_EQ(out.descriptor->bytes, 4u);
  EXPECT_EQ(out.descriptor->dtype, "float32");
}

// The run's protocol reaches every match_one (the matrix and both t_m timings) as an argument.
TEST(ImageTechnique, EvaluatePassesTheProtocolToEveryMatch) {
  testing::TempDir dir;
  const Dataset dataset = write_dataset(dir, {10, 50}, {0, 50});
  MeanBlue64 technique;
  RunContext context;
  context.protocol = Protocol::kVprBench;
  (void)testing::evaluate_whole(technique, dataset, context);
  EXPECT_GE(technique.match_ones.load(), 5);  // 2 for the matrix, 2 for t_m, at least 1 for the float64 t_m
  EXPECT_EQ(technique.vprbench_matches.load(), technique.match_ones.load());
  MeanBlue64 standard;
  (void)testing::evaluate_whole(standard, dataset);
  EXPECT_EQ(standard.vprbench_matches.load(), 0);
}

// A technique whose match_all times its own rows (as CoHOG's shared-cell kernel does): every row "takes" 0.25 s,
// or is left untimed when `time_rows` is false, as a row matched some other way.
class MeanBlueTimingRows : public MeanBlue {
 public:
  explicit MeanBlueTimingRows(bool time_rows) : time_rows_(time_rows) {}
  Descriptor to_float64(const Descriptor&) const override { return {}; }
  bool times_rows_in_match_all() const override { return true; }
  void match_all_timing_rows(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs,
                             ScoreMatrix& out, int threads, Protocol protocol, Progress* progress,
                             std::vector<double>& row_seconds) const override {
    match_all(queries, refs, out, threads, protocol, progress);
    if (time_rows_) std::fill(row_seconds.begin(), row_seconds.end(), 0.25);
  }

 private:
  bool time_rows_;
};

// t_m from the matching's own rows: nothing timed apart before the search, and t_m = the rows' mean / R.
TEST(ImageTechnique, RowsTheMatchingTimesAreTheFloat32TmAndNothingElseIsTimed) {
  testing::TempDir dir;
  const Dataset dataset = write_dataset(dir, {10, 50, 90}, {0, 50, 100, 90});
  MeanBlueTimingRows technique(true);
  const auto out = testing::evaluate_whole(technique, dataset);
  EXPECT_EQ(technique.match_ones.load(), 3);  // the matrix's rows only
  ASSERT_TRUE(out.timing.match_s_per_pair);
  EXPECT_DOUBLE_EQ(*out.timing.match_s_per_pair, 0.25 / 4);
  EXPECT_EQ(out.timing.source, "measured, t_m from the matching's own 3 rows");
}

// Rows the matching did not time (another kernel, or a map cut into blocks of refs): the queries are timed apart
// after the search, the paper's way, and the source says nothing of the matching's rows.
TEST(ImageTechnique, UntimedRowsAreTimedApartAfterTheSearch) {
  testing::TempDir dir;
  const Dataset dataset = write_dataset(dir, {10, 50, 90}, {0, 50, 100, 90});
  MeanBlueTimingRows technique(false);
  const auto out = testing::evaluate_whole(technique, dataset);
  EXPECT_GE(technique.match_ones.load(), 3 + 3);  // the matrix, then at least 3 queries timed
  ASSERT_TRUE(out.timing.match_s_per_pair);
  EXPECT_GT(*out.timing.match_s_per_pair, 0.0);
  EXPECT_LT(*out.timing.match_s_per_pair, 0.25 / 4);
  EXPECT_EQ(out.timing.source, "measured");

  MeanBlueTimingRows timed(true);
  const auto scorer = make_image_scorer(timed, {timed.encode(cv::Mat(4, 4, CV_8UC3, cv::Scalar(9, 0, 0)))},
                                        {timed.encode(cv::Mat(4, 4, CV_8UC3, cv::Scalar(7, 0, 0))),
                                         timed.encode(cv::Mat(4, 4, CV_8UC3, cv::Scalar(8, 0, 0)))},
                                        1, Protocol::kStandard);
  ASSERT_TRUE(scorer->measures_match_time());
  std::vector<double> piece(1);
  scorer->score_block(0, 1, 0, 1, piece.data(), 1);  // half a row: not t_m's measurement
  scorer->score_block(0, 1, 1, 2, piece.data(), 1);
  const auto m = scorer->match_s_per_pair_after_search();
  ASSERT_TRUE(m);
  EXPECT_FALSE(m->from_search_rows);
  EXPECT_LT(m->seconds_per_pair, 0.25 / 2);
}

TEST(ImageTechnique, NoFloat64VariantLeavesThatTimingEmpty) {
  testing::TempDir dir;
  const Dataset dataset = write_dataset(dir, {10}, {20});
  class NoFloat64 : public MeanBlue {
    Descriptor to_float64(const Descriptor&) const override { return {}; }
  } technique;
  const auto out = testing::evaluate_whole(technique, dataset);
  EXPECT_FALSE(out.timing.match_s_per_pair_float64);
  EXPECT_TRUE(out.timing.match_s_per_pair);
}

TEST(ImageTechnique, UnreadableImageIsOneErrorNamingTheFile) {
  testing::TempDir dir;
  Dataset dataset = write_dataset(dir, {10, 20}, {30});
  std::ofstream(dataset.query_images[1]) << "not a png";
  MeanBlue technique;
  try {
    (void)testing::evaluate_whole(technique, dataset);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("1.png"), std::string::npos) << e.what();
  }
}

TEST(ImageTechnique, DatasetWithoutImagesIsAnError) {
  Dataset empty;
  empty.root = "/nowhere";
  MeanBlue technique;
  EXPECT_THROW(technique.evaluate(empty, RunContext{}), Error);
}

}  // namespace
}  // namespace vprbench
