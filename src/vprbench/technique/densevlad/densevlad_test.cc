#include "vprbench/technique/densevlad/densevlad.h"

#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/technique/densevlad/train_vocabulary.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/densevlad_vlfeat.h"
#include "vprbench/testing/technique_scores.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::densevlad {
namespace {

std::string error_of(const std::string& spec) {
  try {
    create_technique(spec);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DenseVladTechnique, NeedsAVocabularyAndSaysHowToMakeOne) {
  const std::string message = error_of("densevlad");
  EXPECT_NE(message.find("vprbench train-vocabulary"), std::string::npos) << message;
  EXPECT_NE(message.find("vocabulary=FILE"), std::string::npos) << message;
  EXPECT_NE(error_of("densevlad:vocabulary=/nonexistent/v.dvlad").find("/nonexistent/v.dvlad"), std::string::npos);
  EXPECT_NE(error_of("densevlad:vocab=x").find("unknown parameter 'vocab'"), std::string::npos);
}

TEST(DenseVladTechnique, ListsItsParameters) {
  for (const auto& entry : technique_registry()) {
    if (entry.name != "densevlad") continue;
    std::vector<std::string> keys;
    for (const auto& p : technique_parameters(entry)) keys.push_back(p.key);
    EXPECT_EQ(keys, (std::vector<std::string>{"vocabulary", "sizes", "step", "shrink"}));
    return;
  }
  FAIL() << "densevlad is not registered";
}

// A tiny model trained on random-blob images, to exercise encode / match without shared/.
class TinyModel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir();
    std::filesystem::create_directories(dir_->path() / "ds" / "query");
    for (int i = 0; i < 8; ++i) {
      cv::imwrite((dir_->path() / "ds" / "query" / (std::to_string(i) + ".png")).string(), blobs(i));
    }
    TrainVocabularyOptions o;
    o.datasets = {dir_->path() / "ds"};
    o.words = 6;
    o.dims = 5;
    o.max_descriptors = 3000;
    o.sift.image_width = 64;
    o.sift.image_height = 48;
    o.sift.bin_sizes = {3, 4};
    o.sift.step = 2;
    write_vocabulary(dir_->path() / "v.dvlad", train_vocabulary(o).model);
  }
  static void TearDownTestSuite() { delete dir_; }
  static cv::Mat blobs(int seed) {
    cv::Mat img(48, 64, CV_8UC3, cv::Scalar(100, 100, 100));
    cv::RNG rng(static_cast<uint64_t>(seed) + 17);
    for (int k = 0; k < 20; ++k)
      cv::circle(img, {rng.uniform(0, 64), rng.uniform(0, 48)}, rng.uniform(2, 8), cv::Scalar::all(rng.uniform(0, 255)),
                 cv::FILLED);
    return img;
  }
  static std::string vocabulary() { return (dir_->path() / "v.dvlad").string(); }
  static testing::TempDir* dir_;
};
testing::TempDir* TinyModel::dir_ = nullptr;

TEST_F(TinyModel, EncodeIsDeterministicUnitAndSized) {
  const auto technique = create_technique("densevlad:vocabulary=" + vocabulary());
  const auto& dv = dynamic_cast<const DenseVladTechnique&>(*technique);
  EXPECT_EQ(dv.spec(), "densevlad:vocabulary=" + vocabulary() + ",sizes=3/4,step=2,shrink=1");
  const Descriptor a = dv.encode(blobs(100)), b = dv.encode(blobs(100));
  ASSERT_EQ(a.values.cols, 5);
  EXPECT_EQ(cv::norm(a.values, b.values, cv::NORM_INF), 0);
  EXPECT_NEAR(cv::norm(a.values), 1.0, 1e-5);
  const DescriptorInfo info = dv.describe(a);
  EXPECT_EQ(info.dims, 5u);
  EXPECT_EQ(info.bytes, 20u);
  EXPECT_EQ(info.dtype, "float32");
}

TEST_F(TinyModel, MatchAllAgreesWithMatchOneAndSelfScoresOne) {
  const auto technique = create_technique("densevlad:vocabulary=" + vocabulary());
  const auto& dv = dynamic_cast<const DenseVladTechnique&>(*technique);
  std::vector<Descriptor> queries, refs;
  for (int i = 0; i < 3; ++i) queries.push_back(dv.encode(blobs(200 + i)));
  for (int i = 0; i < 4; ++i) refs.push_back(dv.encode(blobs(200 + i)));
  ScoreMatrix all;
  dv.match_all(queries, refs, all, 1, Protocol::kStandard, nullptr);
  ASSERT_EQ(all.rows, 3u);
  ASSERT_EQ(all.cols, 4u);
  for (std::size_t q = 0; q < 3; ++q) {
    std::vector<double> row(4);
    dv.match_one(queries[q], refs, row.data(), Protocol::kStandard);
    for (std::size_t r = 0; r < 4; ++r) {
      EXPECT_NEAR(all.at(q, r), row[r], 1e-5);
      EXPECT_LE(std::abs(row[r]), 1.0 + 1e-5);
    }
    EXPECT_NEAR(all.at(q, q), 1.0, 1e-5);
  }
  // The float64 copy scores the same.
  std::vector<Descriptor> refs64;
  for (const auto& r : refs) refs64.push_back(dv.to_float64(r));
  std::vector<double> row64(4);
  dv.match_one(dv.to_float64(queries[0]), refs64, row64.data(), Protocol::kStandard);
  EXPECT_NEAR(row64[1], all.at(0, 1), 1e-5);
}

TEST_F(TinyModel, SpecOverridesAndBadValues) {
  const auto technique = create_technique("densevlad:vocabulary=" + vocabulary() + ",sizes=3,step=3");
  EXPECT_EQ(technique->spec(), "densevlad:vocabulary=" + vocabulary() + ",sizes=3,step=3,shrink=1");
  EXPECT_NE(error_of("densevlad:vocabulary=" + vocabulary() + ",step=two").find("'step' must be an integer"),
            std::string::npos);
  EXPECT_NE(error_of("densevlad:vocabulary=" + vocabulary() + ",sizes=3-4").find("4/6/8/10"), std::string::npos);
}

// The fast path (our flat-window dense SIFT streamed in blocks, the fused assignment kernel) gives the VLAD
// of the vl_dsift path (sgemm assignment) on real images: cosine 1 - 1e-6. Elementwise they agree to about
// 5e-6, except where a discrete choice flips on rounding: a frame whose norm is within 1e-7 of the contrast
// threshold, or a descriptor almost equidistant from two words, moves one residual (measured: 1.4e-4 on
// query/50). The words are descriptors of another image (any 128 RootSIFT vectors will do).
TEST(DenseVladTechnique, ImageVladMatchesTheVlfeatPath) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  DenseVladModel model;
  const cv::Mat words_from = prepare_grey_image(cv::imread((corridor / "ref/3.jpg").string()), model.sift);
  const cv::Mat d = dense_sift_one_scale(words_from, 8, 10, model.sift);
  ASSERT_GE(d.rows, 128);
  model.centroids = cv::Mat(128, 128, CV_32F);
  for (int k = 0; k < 128; ++k) d.row(k * (d.rows / 128)).copyTo(model.centroids.row(k));
  for (const char* name : {"query/0.jpg", "query/50.jpg", "ref/100.jpg"}) {
    const cv::Mat image = cv::imread((corridor / name).string());
    const cv::Mat fast = image_vlad(image, model, model.sift);
    const cv::Mat reference = testing::image_vlad_vlfeat(image, model, model.sift);
    double worst = 0;
    cv::minMaxLoc(cv::abs(fast - reference), nullptr, &worst);
    EXPECT_LT(worst, 5e-4) << name;
    EXPECT_GT(fast.dot(reference), 1.0 - 1e-6) << name;
  }
}

// Acceptance on real data: a vocabulary trained on corridor (query + ref), evaluated on corridor. The
// authors' DenseVLAD (their own vocabulary) has accuracy 0.70 there; ours must be far above chance (1/111).
// A lighter grid than the default (320 x 240, step 4: 16 times fewer descriptors) keeps the test near a
// minute; the full setting is measured in docs/densevlad.md.
TEST(DenseVladCorridor, TrainAndEvaluate) {
  VPRBENCH_REQUIRE_SHARED(corridor, "datasets/corridor");
  testing::TempDir dir;
  TrainVocabularyOptions o;
  o.datasets = {corridor};
  o.max_descriptors = 50000;
  o.sift.image_width = 320;
  o.sift.image_height = 240;
  o.sift.step = 4;
  const TrainVocabularyResult trained = train_vocabulary(o);
  EXPECT_EQ(trained.images, 222u);
  EXPECT_EQ(trained.model.output_dims(), 221);  // 222 images span 221 whitened dims
  write_vocabulary(dir.path() / "corridor.dvlad", trained.model);

  const Dataset dataset = load_dataset(corridor);
  const auto technique = create_technique("densevlad:vocabulary=" + (dir.path() / "corridor.dvlad").string());
  RunContext context;
  const auto out = testing::evaluate_whole(*technique, dataset, context);
  ASSERT_EQ(out.scores.rows, 111u);
  ASSERT_EQ(out.scores.cols, 111u);
  std::size_t correct = 0;
  for (std::size_t q = 0; q < 111; ++q) {
    std::size_t best = 0;
    for (std::size_t r = 0; r < 111; ++r) {
      ASSERT_TRUE(std::isfinite(out.scores.at(q, r)));
      ASSERT_LE(std::abs(out.scores.at(q, r)), 1.0 + 1e-4);
      if (out.scores.at(q, r) > out.scores.at(q, best)) best = r;
    }
    correct += dataset.ground_truth.contains(q, static_cast<int>(best));
  }
  const double accuracy = static_cast<double>(correct) / 111;
  RecordProperty("accuracy", std::to_string(accuracy));
  std::printf("densevlad on corridor (vocabulary from corridor, light grid): top-1 accuracy %.4f\n", accuracy);
  EXPECT_GT(accuracy, 0.6) << "DenseVLAD top-1 accuracy on corridor";  // 0.86 measured; 0.09 without shrinkage
}

}  // namespace
}  // namespace vprbench::densevlad
