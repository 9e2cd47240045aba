// regionvlad on the original's AlexNet-Places365 definition and mean file with random weights; the ROIs
// are recomputed here with a union-find labelling (the technique uses a flood fill).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "vprbench/io/image_io.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/cnn/regionvlad.h"
#include "vprbench/technique/registry.h"
#include "vprbench/testing/model_writer.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::cnn {
namespace {

namespace mw = testing::model_writer;

int find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Independent ROIs: union-find over 8-neighbours with equal truncated value, regions ordered by channel and
// by their first pixel in raster order.
std::vector<std::vector<double>> oracle_rois(const cv::Mat& f, int count) {
  const int c_count = f.size[1], h = f.size[2], w = f.size[3];
  struct R {
    double energy;
    int r0, c0, r1, c1;
  };
  std::vector<R> regions;
  for (int c = 0; c < c_count; ++c) {
    const float* m = f.ptr<float>(0, c);
    std::vector<int> parent(h * w);
    std::iota(parent.begin(), parent.end(), 0);
    for (int p = 0; p < h * w; ++p)
      for (int q = 0; q < p; ++q) {
        const int py = p / w, px = p % w, qy = q / w, qx = q % w;
        if (std::abs(py - qy) <= 1 && std::abs(px - qx) <= 1 && int(m[p]) != 0 && int(m[p]) == int(m[q]))
          parent[find(parent, p)] = find(parent, q);
      }
    std::vector<int> roots;
    for (int p = 0; p < h * w; ++p)
      if (int(m[p]) != 0 && std::find(roots.begin(), roots.end(), find(parent, p)) == roots.end())
        roots.push_back(find(parent, p));
    for (int root : roots) {
      R r{0, h, w, 0, 0};
      int n = 0;
      for (int p = 0; p < h * w; ++p)
        if (int(m[p]) != 0 && find(parent, p) == root) {
          r.energy += m[p];
          ++n;
          r.r0 = std::min(r.r0, p / w);
          r.c0 = std::min(r.c0, p % w);
          r.r1 = std::max(r.r1, p / w + 1);
          r.c1 = std::max(r.c1, p % w + 1);
        }
      r.energy /= n;
      regions.push_back(r);
    }
  }
  std::vector<double> energies;
  for (auto& r : regions) energies.push_back(r.energy);
  std::vector<double> sorted = energies;
  std::sort(sorted.rbegin(), sorted.rend());
  std::vector<std::vector<double>> rois(count, std::vector<double>(c_count, 0.0));
  for (int k = 0; k < count && k < int(sorted.size()); ++k) {
    const R& r = regions[std::find(energies.begin(), energies.end(), sorted[k]) - energies.begin()];
    for (int c = 0; c < c_count; ++c)
      for (int y = r.r0; y < r.r1; ++y)
        for (int x = r.c0; x < r.c1; ++x) rois[k][c] += f.ptr<float>(0, c, y)[x];
  }
  return rois;
}

TEST(RegionVlad, OriginalPrototxtAndMeanWithRandomWeightsEndToEnd) {
  VPRBENCH_REQUIRE_SHARED(dir, "models/vprbench_caffe_definitions/alexnet_places365");
  VPRBENCH_REQUIRE_SHARED(img, "datasets/corridor/query/11.jpg");
  testing::TempDir tmp;
  const auto weights = tmp.path() / "places.caffemodel";
  // Weights scaled so that conv3 activations span several integers (regions of equal truncated value).
  mw::write_caffemodel(weights,
                       {{"conv1", {mw::random_tensor({96, 3, 11, 11}, 1, 0.01f), mw::random_tensor({96}, 2, 0.1f)}},
                        {"conv2", {mw::random_tensor({256, 48, 5, 5}, 3, 0.02f), mw::random_tensor({256}, 4, 0.1f)}},
                        {"conv3", {mw::random_tensor({384, 256, 3, 3}, 5, 0.05f), mw::random_tensor({384}, 6, 0.5f)}}});
  const auto words = mw::random_tensor({256, 384}, 9, 20.0f);
  write_npy(tmp.path() / "vocab.npy", words.values.data(), {256, 384});
  auto technique = create_technique("regionvlad:model=" + weights.string() +
                                    ",config=" + (dir / "deploy_alexnet_places365.prototxt").string() +
                                    ",mean=" + (dir / "places365CNN_mean.binaryproto").string() +
                                    ",vocabulary=" + (tmp.path() / "vocab.npy").string());
  auto* cnn = dynamic_cast<CnnTechnique*>(technique.get());
  ASSERT_NE(cnn, nullptr);
  const cv::Mat bgr = read_image_bgr(img);
  // Pre-processing: float bilinear 227, RGB, 0..255, minus per-channel means (Places365's are ~105-117).
  const cv::Scalar mean = cnn->pipeline().preprocess.mean;
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(mean[c], 80);
    EXPECT_LT(mean[c], 140);
  }
  cv::Mat f, small;
  bgr.convertTo(f, CV_32F);
  cv::resize(f, small, {227, 227}, 0, 0, cv::INTER_LINEAR);
  const cv::Mat blob = cnn->input_blob(bgr);
  for (int y = 0; y < 227; y += 19)
    for (int x = 0; x < 227; x += 13)
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(blob.ptr<float>(0, c, y)[x], small.at<cv::Vec3f>(y, x)[2 - c] - mean[c], 1e-3);
  const cv::Mat conv3 = cnn->layer_output(blob);
  ASSERT_EQ(conv3.total(), 384u * 13 * 13);
  const auto rois = oracle_rois(conv3, 400);
  const cv::Mat got_rois = regionvlad_rois(conv3, 400);
  int nonzero = 0;
  for (int k = 0; k < 400; ++k)
    for (int c = 0; c < 384; ++c) {
      ASSERT_NEAR(got_rois.at<float>(k, c), rois[k][c], 1e-3 * (1 + std::abs(rois[k][c]))) << k << " " << c;
      nonzero += rois[k][c] != 0;
    }
  EXPECT_GT(nonzero, 1000);  // the weights do give regions
  // VLAD computed here: nearest word, residual sums, signed sqrt, L2.
  std::vector<double> v(256 * 384, 0.0);
  for (int k = 0; k < 400; ++k) {
    int best = 0;
    double best_d = 1e300;
    for (int j = 0; j < 256; ++j) {
      double d = 0;
      for (int c = 0; c < 384; ++c) d += std::pow(rois[k][c] - words.values[j * 384 + c], 2);
      if (d < best_d) {
        best_d = d;
        best = j;
      }
    }
    for (int c = 0; c < 384; ++c) v[best * 384 + c] += rois[k][c] - words.values[best * 384 + c];
  }
  double norm = 0;
  for (double& x : v) {
    x = (x > 0 ? 1 : -1) * std::sqrt(std::abs(x));
    norm += x * x;
  }
  const Descriptor d = cnn->encode(bgr);
  ASSERT_EQ(d.values.total(), 256u * 384);
  double worst = 0;
  for (int i = 0; i < 256 * 384; ++i)
    worst = std::max(worst, std::abs(d.values.ptr<float>()[i] - v[i] / std::sqrt(norm)));
  EXPECT_LT(worst, 1e-4);
  double row[1];
  cnn->match_one(d, {d}, row, Protocol::kStandard);
  EXPECT_NEAR(row[0], 1.0, 1e-5);
}

}  // namespace
}  // namespace vprbench::cnn
