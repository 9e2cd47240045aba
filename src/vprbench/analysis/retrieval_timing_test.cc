// The streamed retrieval timing (analysis/retrieval_timing.h): the streaming loop matches exactly Z refs and
// finds the best, the block holds the real descriptors first and bounded synthetic ones after, the model and
// ratio follow their formulas on hand numbers, and the plain dot technique is a dot product.
#include <atomic>
#include <cmath>

#include <gtest/gtest.h>

#include "vprbench/analysis/dot_product_match.h"
#include "vprbench/analysis/retrieval_timing.h"
#include "vprbench/results/timing_record.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

using analysis::build_block;
using analysis::match_streaming;
using analysis::plan_stream;

// Scores each ref by its first value and counts every score it computes.
class RetrievalCountingTechnique : public ImageTechnique {
 public:
  std::string name() const override { return "counting"; }
  std::string spec() const override { return "counting"; }
  Descriptor encode(const cv::Mat&) const override {
    ++encodes;
    Descriptor d;
    d.values = cv::Mat(1, 4, CV_32F, cv::Scalar(1));
    return d;
  }
  void match_one(const Descriptor&, const std::vector<Descriptor>& refs, double* out_row, Protocol) const override {
    for (std::size_t r = 0; r < refs.size(); ++r) out_row[r] = refs[r].values.at<float>(0);
    scored += refs.size();
    ++calls;
  }
  mutable std::atomic<std::size_t> scored{0}, calls{0}, encodes{0};
};

// The technique's match_one as the timed retrieval runs it.
MatchOne match_of(const ImageTechnique& technique) {
  return [&technique](const Descriptor& q, const std::vector<Descriptor>& refs, double* row) {
    technique.match_one(q, refs, row, Protocol::kStandard);
  };
}

Descriptor timing_row(std::initializer_list<float> values) {
  Descriptor d;
  d.values = cv::Mat(std::vector<float>(values), true).reshape(1, 1);
  return d;
}

// A block of 7 whose best (9) sits at position 4.
std::vector<Descriptor> timing_seven_block() {
  std::vector<Descriptor> block;
  for (const float v : {1.f, 3.f, 2.f, 5.f, 9.f, 0.f, 4.f}) block.push_back(timing_row({v, 0, 0, 0}));
  return block;
}

TEST(RetrievalTiming, StreamingMatchesExactlyZRefsAndFindsTheFirstBest) {
  const RetrievalCountingTechnique technique;
  const auto block = timing_seven_block();
  std::vector<double> scratch;
  // Z = 23 = 3 passes of 7 + a tail of 2; Z = 3 < B: the tail alone (best 3 at 1); Z = 7: one pass.
  for (const auto& [z, passes, tail, best_index, best_score] :
       std::vector<std::tuple<std::size_t, std::size_t, std::size_t, std::size_t, double>>{
           {23, 3, 2, 4, 9}, {3, 0, 3, 1, 3}, {7, 1, 0, 4, 9}, {1, 0, 1, 0, 1}}) {
    technique.scored = 0;
    technique.calls = 0;
    const auto plan = plan_stream(block, z);
    EXPECT_EQ(plan.passes, passes) << z;
    EXPECT_EQ(plan.tail.size(), tail) << z;
    EXPECT_EQ(plan.z(), z);
    const auto top = match_streaming(match_of(technique), timing_row({0, 0, 0, 0}), plan, scratch);
    EXPECT_EQ(technique.scored.load(), z) << "every one of the Z refs is scored once";
    EXPECT_EQ(top.matched, z);
    EXPECT_EQ(technique.calls.load(), passes + (tail ? 1 : 0));
    EXPECT_EQ(top.index, best_index) << z;  // a later pass's equal score does not replace the first
    EXPECT_EQ(top.score, best_score) << z;
  }
}

TEST(RetrievalTiming, NanNeverWinsTheTopOne) {
  const RetrievalCountingTechnique technique;
  std::vector<Descriptor> block{timing_row({std::nanf(""), 0, 0, 0}), timing_row({-2, 0, 0, 0})};
  std::vector<double> scratch;
  const auto top = match_streaming(match_of(technique), timing_row({0}), plan_stream(block, 2), scratch);
  EXPECT_EQ(top.index, 1u);
  EXPECT_EQ(top.score, -2);
}

TEST(RetrievalTiming, ModelAndRatioOnHandNumbers) {
  // t_e = 20 ms, t_m = 1 µs: Z = 1000 gives 21 ms; no encoder gives Z t_m alone.
  EXPECT_DOUBLE_EQ(results::modelled_retrieval_s(0.02, 1e-6, 1000), 0.021);
  EXPECT_DOUBLE_EQ(results::modelled_retrieval_s(std::nullopt, 2e-6, 1e6), 2.0);
  EXPECT_DOUBLE_EQ(analysis::median_of({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(analysis::median_of({4, 1, 3, 2}), 2.5);
  EXPECT_TRUE(std::isnan(analysis::median_of({})));
}

TEST(RetrievalTiming, MeasuredCurveInterpolatesLogLogInsideItsRange) {
  results::TimingRun run;
  for (const auto& [z, t] : std::vector<std::pair<std::size_t, double>>{{100, 1e-3}, {10000, 1e-1}, {100000, 2e-1}}) {
    results::TimingPoint p;
    p.z = z;
    p.median_s = t;
    run.points.push_back(p);
  }
  // Halfway between 100 and 10^4 in log Z is 10^3, and halfway between 1e-3 and 1e-1 in log t is 1e-2.
  EXPECT_NEAR(*results::measured_retrieval_s(run, 1000), 1e-2, 1e-15);
  EXPECT_DOUBLE_EQ(*results::measured_retrieval_s(run, 100), 1e-3);
  EXPECT_DOUBLE_EQ(*results::measured_retrieval_s(run, 100000), 2e-1);
  EXPECT_FALSE(results::measured_retrieval_s(run, 99));
  EXPECT_FALSE(results::measured_retrieval_s(run, 100001));
  EXPECT_FALSE(results::measured_retrieval_s(results::TimingRun{}, 1000));
}

TEST(RetrievalTiming, BlockHoldsTheRealRefsFirstThenBoundedPerturbedCopies) {
  analysis::RetrievalTimingInput input;
  input.name = "t";
  for (const float v : {1.f, 2.f, 3.f}) input.real_refs.push_back(timing_row({v, v, v, v}));  // 16 bytes each
  // 100 bytes hold 6 descriptors of 16 bytes; a smaller largest Z bounds it too.
  const auto block = build_block(input, 1000, 100, 7);
  ASSERT_EQ(block.size(), 6u);
  EXPECT_EQ(build_block(input, 4, 100, 7).size(), 4u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(block[i].values.data, input.real_refs[i].values.data);
  for (std::size_t i = 3; i < 6; ++i) {
    EXPECT_NE(block[i].values.data, input.real_refs[i % 3].values.data) << "synthetic ones are distinct memory";
    for (int k = 0; k < 4; ++k) {
      const float real = input.real_refs[i % 3].values.at<float>(k), copy = block[i].values.at<float>(k);
      EXPECT_GE(copy, real * 0.95f - 1e-6f);
      EXPECT_LE(copy, real * 1.05f + 1e-6f);
    }
  }
}

TEST(RetrievalTiming, SyntheticBlockIsUnitVectorsOfTheGivenShape) {
  analysis::RetrievalTimingInput input;
  input.name = "dot";
  input.synthetic_dims = 64;
  input.synthetic_depth = CV_64F;
  const auto block = build_block(input, 10, std::size_t{1} << 20, 3);
  ASSERT_EQ(block.size(), 10u);
  for (const auto& d : block) {
    EXPECT_EQ(d.values.depth(), CV_64F);
    EXPECT_EQ(d.values.total(), 64u);
    EXPECT_NEAR(cv::norm(d.values), 1.0, 1e-12);
  }
  input.synthetic_dims = 0;
  EXPECT_NE(testing::error_of([&] { build_block(input, 10, 100, 3); }).find("no reference descriptors"),
            std::string::npos);
}

TEST(RetrievalTiming, DotProductMatchIsTheDotProduct) {
  const analysis::DotProductMatch dot(3, "float32");
  EXPECT_EQ(dot.name(), "dot3-float32");
  EXPECT_EQ(dot.spec(), "dims=3,dtype=float32");
  const std::vector<Descriptor> refs{timing_row({1, 0, 0}), timing_row({0.5f, 2, -1})};
  double out[2];
  dot.match_one(timing_row({2, 1, 3}), refs, out);
  EXPECT_DOUBLE_EQ(out[0], 2);
  EXPECT_DOUBLE_EQ(out[1], 1 + 2 - 3);
  EXPECT_NE(testing::error_of([] { analysis::DotProductMatch(3, "int8"); }).find("--dtype"), std::string::npos);
}

TEST(RetrievalTiming, TimeRetrievalRecordsEveryRepeatAndTheModelBesideIt) {
  const RetrievalCountingTechnique technique;
  analysis::RetrievalTimingInput input;
  input.match = match_of(technique);
  input.encode = [&](const cv::Mat& image) { return technique.encode(image); };
  input.name = "counting";
  input.spec = "counting";
  input.encode_s = 0.5;  // a made-up t_e, so the model's t_e term is known
  input.queries = {timing_row({0, 0, 0, 0})};
  input.query_images = {cv::Mat(4, 4, CV_8UC3, cv::Scalar(0))};
  input.real_refs = timing_seven_block();
  input.real_source = "hand";
  analysis::RetrievalTimingOptions options;
  options.map_sizes = {5, 20};
  options.repeats = 4;
  options.min_repeats = 4;
  options.block_bytes = 16 * 10;  // 10 descriptors of 16 bytes: 7 real + 3 synthetic
  const auto run = analysis::time_retrieval(input, options);
  EXPECT_EQ(technique.encodes.load(), 1u + 4u + 4u) << "one untimed warm-up, then one encode per timed repeat";
  EXPECT_EQ(run.block_descriptors, 10u);
  EXPECT_EQ(run.block_bytes, 160u);
  ASSERT_EQ(run.points.size(), 2u);
  EXPECT_EQ(run.points[0].distinct, 5u);
  EXPECT_EQ(run.points[0].real, 5u);
  EXPECT_EQ(run.points[1].distinct, 10u);
  EXPECT_EQ(run.points[1].real, 7u);
  for (const auto& p : run.points) {
    EXPECT_EQ(p.samples_s.size(), 4u);
    EXPECT_EQ(p.cpu_samples_s.size(), 4u);
    EXPECT_GE(p.cpu_median_s, 0);
    EXPECT_LE(p.min_s, p.median_s);
    EXPECT_LE(p.median_s, p.max_s);
    EXPECT_DOUBLE_EQ(p.model_s, 0.5 + static_cast<double>(p.z) * run.match_s_per_pair);
    EXPECT_DOUBLE_EQ(p.ratio, p.median_s / p.model_s);
  }
  EXPECT_GT(run.match_s_per_pair, 0);
  EXPECT_NE(run.descriptors.find("7 real (hand) + 3 synthetic"), std::string::npos) << run.descriptors;
}

TEST(RetrievalTiming, OptionsRefuseBadMapSizes) {
  analysis::RetrievalTimingOptions options;
  options.map_sizes = {};
  EXPECT_NE(testing::error_of([&] { options.check(); }).find("--map-sizes"), std::string::npos);
  options.map_sizes = {100, 10};
  EXPECT_NE(testing::error_of([&] { options.check(); }).find("increase"), std::string::npos);
  options.map_sizes = {0};
  EXPECT_NE(testing::error_of([&] { options.check(); }).find("at least 1"), std::string::npos);
}

}  // namespace
}  // namespace vprbench
