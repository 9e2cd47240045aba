// train-regionvlad-vocabulary on a tiny generated dataset with a one-convolution Caffe model of random
// weights. The oracle is the k-means fixed point, checked here independently: every written word is the
// mean of the regions nearest to it.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/io/image_io.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/cnn/regionvlad.h"
#include "vprbench/technique/cnn/regionvlad_vocabulary.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/model_writer.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::cnn {
namespace {

namespace fs = std::filesystem;
namespace mw = testing::model_writer;

// A 6-channel conv + in-place ReLU on 227 x 227 input (14 x 14 maps), weights scaled so that activations span
// several integers (regions of equal truncated value), a per-channel .npy mean, and a dataset of 3 + 3
// smooth random images.
struct Fixture {
  testing::TempDir tmp;
  fs::path dataset = tmp.path() / "tiny";
  std::string spec;

  Fixture() {
    const fs::path prototxt = tmp.path() / "tiny.prototxt";
    std::ofstream(prototxt) << "name: \"tiny\"\ninput: \"data\"\n"
                               "input_shape { dim: 1 dim: 3 dim: 227 dim: 227 }\n"
                               "layer { name: \"conv1\" type: \"Convolution\" bottom: \"data\" top: \"conv1\"\n"
                               "  convolution_param { num_output: 6 kernel_size: 11 stride: 16 } }\n"
                               "layer { name: \"relu1\" type: \"ReLU\" bottom: \"conv1\" top: \"conv1\" }\n";
    const fs::path weights = tmp.path() / "tiny.caffemodel";
    mw::write_caffemodel(weights,
                         {{"conv1", {mw::random_tensor({6, 3, 11, 11}, 11, 0.01f), mw::random_tensor({6}, 12, 1.0f)}}});
    const float mean[3] = {100.0f, 110.0f, 120.0f};
    write_npy(tmp.path() / "mean.npy", mean, {3});
    spec = "regionvlad:model=" + weights.string() + ",config=" + prototxt.string() +
           ",mean=" + (tmp.path() / "mean.npy").string() + ",layer=conv1,regions=20";
    cv::RNG rng(5);
    for (const char* part : {"query", "ref"}) {
      fs::create_directories(dataset / part);
      for (int i = 0; i < 3; ++i) {
        cv::Mat noise(48, 64, CV_8UC3), smooth;
        rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
        cv::GaussianBlur(noise, smooth, {0, 0}, 3);
        cv::normalize(smooth, smooth, 0, 255, cv::NORM_MINMAX);
        if (!cv::imwrite((dataset / part / (std::to_string(i) + ".png")).string(), smooth))
          throw std::runtime_error("cannot write a test image");
      }
    }
    std::ofstream(dataset / "ground_truth.csv") << "query,refs\n0,0\n1,1\n2,2\n";
  }
  RegionVladVocabularyOptions options(int words) const {
    RegionVladVocabularyOptions o;
    o.datasets = {dataset};
    o.technique = spec;
    o.words = words;
    o.seed = 7;
    o.max_regions = 0;
    return o;
  }
};

std::string file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(RegionVladVocabulary, WordsAreMeansOfTheirRegionsAndTheTechniqueReadsThem) {
  Fixture f;
  const RegionVladVocabularyResult result = train_regionvlad_vocabulary(f.options(4));
  EXPECT_EQ(result.images, 6u);
  EXPECT_TRUE(result.converged);
  ASSERT_EQ(result.centers.rows, 4);
  ASSERT_EQ(result.centers.cols, 6);
  const fs::path vocab = f.tmp.path() / "vocab.npy";
  write_regionvlad_vocabulary(vocab, result.centers);

  // The technique reads the file back (the spec's vocabulary= is the written file).
  auto technique = create_technique(f.spec + ",vocabulary=" + vocab.string());
  auto* cnn = dynamic_cast<CnnTechnique*>(technique.get());
  ASSERT_NE(cnn, nullptr);
  const cv::Mat words = read_regionvlad_vocabulary(vocab);
  ASSERT_EQ(words.rows, 4);
  ASSERT_EQ(cv::norm(words, result.centers, cv::NORM_INF), 0.0);

  // The regions of every image (non-zero rows), assigned here to their nearest word in double precision.
  std::vector<std::vector<double>> sums(4, std::vector<double>(6, 0.0));
  std::vector<int> counts(4, 0);
  std::size_t regions = 0;
  for (const char* part : {"query", "ref"})
    for (int i = 0; i < 3; ++i) {
      const cv::Mat bgr = read_image_bgr(f.dataset / part / (std::to_string(i) + ".png"));
      const cv::Mat rois = regionvlad_rois(cnn->layer_output(cnn->input_blob(bgr)), 20);
      for (int r = 0; r < rois.rows; ++r) {
        if (cv::countNonZero(rois.row(r)) == 0) continue;
        ++regions;
        int best = 0;
        double best_d = 1e300;
        for (int k = 0; k < 4; ++k) {
          double d = 0;
          for (int c = 0; c < 6; ++c) d += std::pow(double(rois.at<float>(r, c)) - words.at<float>(k, c), 2);
          if (d < best_d) {
            best_d = d;
            best = k;
          }
        }
        ++counts[best];
        for (int c = 0; c < 6; ++c) sums[best][c] += rois.at<float>(r, c);
      }
    }
  EXPECT_EQ(regions, result.regions_found);
  EXPECT_EQ(regions, result.regions_used);
  EXPECT_GT(regions, 40u);  // the weights do give regions (up to 20 per image)
  for (int k = 0; k < 4; ++k) {
    ASSERT_GT(counts[k], 0) << "word " << k << " has no region";
    for (int c = 0; c < 6; ++c) {
      const double mean = sums[k][c] / counts[k];
      EXPECT_NEAR(words.at<float>(k, c), mean, 1e-4 * (1 + std::abs(mean))) << k << " " << c;
    }
  }
  // The encoding over this vocabulary is the 4 x 6 VLAD.
  EXPECT_EQ(cnn->encode(read_image_bgr(f.dataset / "query" / "0.png")).values.total(), 24u);
}

TEST(RegionVladVocabulary, SameSeedWritesTheSameFile) {
  Fixture f;
  const fs::path a = f.tmp.path() / "a.npy", b = f.tmp.path() / "b.npy";
  write_regionvlad_vocabulary(a, train_regionvlad_vocabulary(f.options(4)).centers);
  write_regionvlad_vocabulary(b, train_regionvlad_vocabulary(f.options(4)).centers);
  EXPECT_EQ(file_bytes(a), file_bytes(b));
  EXPECT_GT(file_bytes(a).size(), 4u * 6 * 4);
}

TEST(RegionVladVocabulary, MaxRegionsTakesAnEqualShareOfEachImage) {
  Fixture f;
  auto o = f.options(3);
  o.max_regions = 12;  // 2 per image
  const auto result = train_regionvlad_vocabulary(o);
  EXPECT_EQ(result.regions_used, 12u);
  EXPECT_GT(result.regions_found, 12u);
  EXPECT_EQ(result.centers.rows, 3);
}

TEST(RegionVladVocabulary, KmeansOnTwoHandWorkedClusters) {
  // {0, 1, 2} near 0 and {10, 11} near 10: the fixed point is {1, 10.5} whatever the seeding.
  const float values[] = {0, 1, 2, 10, 11};
  const cv::Mat points(5, 1, CV_32F, const_cast<float*>(values));
  for (std::uint32_t seed : {0u, 1u, 2u, 3u}) {
    int iterations = 0;
    bool converged = false;
    const cv::Mat c = kmeans_lloyd(points, 2, seed, 100, &iterations, &converged);
    EXPECT_TRUE(converged);
    const float lo = std::min(c.at<float>(0), c.at<float>(1)), hi = std::max(c.at<float>(0), c.at<float>(1));
    EXPECT_FLOAT_EQ(lo, 1.0f) << seed;
    EXPECT_FLOAT_EQ(hi, 10.5f) << seed;
  }
}

TEST(RegionVladVocabulary, ClearErrors) {
  Fixture f;
  auto expect_error = [](const RegionVladVocabularyOptions& o, const std::string& part) {
    try {
      train_regionvlad_vocabulary(o);
      ADD_FAILURE() << "no error, expected one containing '" << part << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expect_error(f.options(100000), "at least as many regions as words");
  auto o = f.options(4);
  o.technique = "regionvlad:model=" + (f.tmp.path() / "absent.caffemodel").string() +
                ",mean=" + (f.tmp.path() / "mean.npy").string();
  expect_error(o, "absent.caffemodel: model file not found");
  o = f.options(4);
  fs::create_directories(f.tmp.path() / "empty" / "query");
  o.datasets = {f.tmp.path() / "empty"};
  expect_error(o, "no images");
  o = f.options(4);
  o.technique = "hog";
  expect_error(o, "must be a regionvlad spec");
  // Identical regions cannot make distinct words.
  const cv::Mat same = cv::Mat::ones(10, 3, CV_32F);
  int iterations = 0;
  bool converged = false;
  EXPECT_THROW(kmeans_lloyd(same, 2, 0, 10, &iterations, &converged), Error);
}

// The subcommand writes what the library trains; a missing model is one error line and a failing status.
TEST(RegionVladVocabulary, CommandLine) {
  Fixture f;
  const fs::path out = f.tmp.path() / "cli.npy", err = f.tmp.path() / "stderr.txt";
  auto run = [&](const std::string& technique) {
    const std::string command = testing::vprbench_binary() + " train-regionvlad-vocabulary --dataset " +
                                f.dataset.string() + " --out " + out.string() +
                                " --words 4 --seed 7 --max-regions 0 --technique " + technique + " 2> " + err.string() +
                                " > /dev/null";
    const int raw = std::system(command.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  };
  ASSERT_EQ(run(f.spec), 0) << file_bytes(err);
  const fs::path expected = f.tmp.path() / "lib.npy";
  write_regionvlad_vocabulary(expected, train_regionvlad_vocabulary(f.options(4)).centers);
  EXPECT_EQ(file_bytes(out), file_bytes(expected));
  EXPECT_NE(run("regionvlad:model=" + (f.tmp.path() / "absent.caffemodel").string() +
                ",mean=" + (f.tmp.path() / "mean.npy").string()),
            0);
  const std::string message = file_bytes(err);
  EXPECT_NE(message.find("absent.caffemodel: model file not found"), std::string::npos) << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
}

}  // namespace
}  // namespace vprbench::cnn
