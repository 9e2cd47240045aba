#include "vprbench/technique/encode_stage.h"

#include <atomic>
#include <mutex>
#include <set>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "vprbench/core/error.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

// The descriptor is the image's blue value; with a batch size, encode_batch records every batch it is given.
class BatchedBlue : public ImageTechnique {
 public:
  explicit BatchedBlue(std::size_t batch, int answer_less = 0) : batch_(batch), answer_less_(answer_less) {}
  std::string name() const override { return "batchedblue"; }
  std::string spec() const override { return "batchedblue"; }
  std::size_t encode_batch_size() const override { return batch_; }
  Descriptor encode(const cv::Mat& bgr) const override {
    ++encodes;
    Descriptor d;
    d.values = (cv::Mat_<float>(1, 1) << static_cast<float>(bgr.at<cv::Vec3b>(0, 0)[0]));
    return d;
  }
  std::vector<Descriptor> encode_batch(const std::vector<cv::Mat>& bgr) const override {
    {
      std::lock_guard lock(mutex);
      batch_sizes.push_back(bgr.size());
    }
    std::vector<Descriptor> out;
    for (const cv::Mat& image : bgr) {
      Descriptor d;
      d.values = (cv::Mat_<float>(1, 1) << static_cast<float>(image.at<cv::Vec3b>(0, 0)[0]));
      out.push_back(d);
    }
    for (int i = 0; i < answer_less_ && !out.empty(); ++i) out.pop_back();
    return out;
  }
  void match_one(const Descriptor&, const std::vector<Descriptor>&, double*, Protocol) const override {}

  mutable std::atomic<int> encodes{0};
  mutable std::mutex mutex;
  mutable std::vector<std::size_t> batch_sizes;

 private:
  std::size_t batch_;
  int answer_less_;
};

// Images 0..n-1 of 4 x 4 pixels whose blue value is 10 * (i + 1).
std::vector<std::filesystem::path> write_blue_images(const testing::TempDir& dir, int n) {
  std::vector<std::filesystem::path> paths;
  for (int i = 0; i < n; ++i) {
    std::string name = "b";  // appended, not "b" + ...: GCC 12's false -Wstringop-overflow
    paths.push_back(dir.path() / name.append(std::to_string(i)).append(".png"));
    cv::imwrite(paths.back().string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(10 * (i + 1), 0, 0)));
  }
  return paths;
}

TEST(EncodeStage, ABatchSizeOfOneEncodesImageByImage) {
  testing::TempDir dir;
  const auto paths = write_blue_images(dir, 5);
  BatchedBlue technique(1);
  EncodeStageOptions options;
  options.threads = 2;
  const EncodedImages out = encode_images(technique, paths, options);
  EXPECT_EQ(technique.encodes.load(), 5);
  EXPECT_TRUE(technique.batch_sizes.empty());
  EXPECT_EQ(out.batch_size, 1u);
  EXPECT_EQ(out.batches, 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(out.descriptors[i].values.at<float>(0, 0), 10.0f * (i + 1));
}

TEST(EncodeStage, BatchesOfConsecutiveImagesGiveTheSameDescriptorsInOrder) {
  testing::TempDir dir;
  const auto paths = write_blue_images(dir, 7);
  for (int threads : {1, 3}) {
    BatchedBlue technique(3);
    EncodeStageOptions options;
    options.threads = threads;
    const EncodedImages out = encode_images(technique, paths, options);
    EXPECT_EQ(technique.encodes.load(), 0) << "encode() is not called when the technique batches";
    // 7 images in batches of at most 3: 3 + 3 + 1, in whatever order the threads took them.
    const std::multiset<std::size_t> sizes(technique.batch_sizes.begin(), technique.batch_sizes.end());
    EXPECT_EQ(sizes, (std::multiset<std::size_t>{1, 3, 3})) << threads << " threads";
    EXPECT_EQ(out.batch_size, 3u);
    EXPECT_EQ(out.batches, 3u);
    ASSERT_EQ(out.descriptors.size(), 7u);
    for (int i = 0; i < 7; ++i) EXPECT_EQ(out.descriptors[i].values.at<float>(0, 0), 10.0f * (i + 1));
    // t_e per image: one batch's images share its time divided by its size, so images 0..2 have one value.
    EXPECT_EQ(out.encode_s[0], out.encode_s[1]);
    EXPECT_EQ(out.encode_s[1], out.encode_s[2]);
    for (int i = 0; i < 7; ++i) EXPECT_GT(out.decode_s[i], 0.0);
  }
}

TEST(EncodeStage, ABatchAnsweredWithTooFewDescriptorsIsAnError) {
  testing::TempDir dir;
  const auto paths = write_blue_images(dir, 4);
  BatchedBlue technique(4, 1);
  EncodeStageOptions options;
  options.threads = 1;
  EXPECT_EQ(testing::error_of([&] { encode_images(technique, paths, options); }),
            "batchedblue: encode_batch gave 3 descriptors for a batch of 4 images");
}

TEST(EncodeStage, BatchesFillAndReadTheCache) {
  testing::TempDir dir;
  const auto paths = write_blue_images(dir, 5);
  EncodeStageOptions options;
  options.threads = 1;
  options.cache_dir = dir.path() / "cache";
  BatchedBlue first(2);
  const EncodedImages encoded = encode_images(first, paths, options);
  EXPECT_EQ(encoded.encoded, 5u);
  EXPECT_EQ(first.batch_sizes, (std::vector<std::size_t>{2, 2, 1}));
  BatchedBlue again(2);
  const EncodedImages cached = encode_images(again, paths, options);
  EXPECT_EQ(cached.from_cache, 5u);
  EXPECT_EQ(cached.encoded, 0u);
  EXPECT_TRUE(again.batch_sizes.empty());
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(cached.descriptors[i].values.at<float>(0, 0), 10.0f * (i + 1));
    EXPECT_DOUBLE_EQ(cached.encode_s[i], encoded.encode_s[i]);  // as measured when encoded
  }
}

}  // namespace
}  // namespace vprbench
