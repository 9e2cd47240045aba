#pragma once
// Data for the technique benchmarks: descriptors of the corridor dataset when shared/ is present (real
// kept-block counts for CoHOG), else synthetic images of the same size.
#include <cstdio>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "vprbench/core/parallel.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/io/image_io.h"
#include "vprbench/technique/image_technique.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::bench {

struct EncodedSet {
  std::vector<cv::Mat> query_images;
  std::vector<Descriptor> queries, refs;
  bool real = false;
};

inline EncodedSet encode_corridor(const ImageTechnique& technique) {
  EncodedSet set;
  std::vector<cv::Mat> query_images, ref_images;
  const auto shared = testing::shared_dir();
  if (shared && std::filesystem::exists(*shared / "datasets/corridor")) {
    const Dataset d = load_dataset(*shared / "datasets/corridor");
    for (const auto& p : d.query_images) query_images.push_back(read_image_bgr(p));
    for (const auto& p : d.ref_images) ref_images.push_back(read_image_bgr(p));
    set.real = true;
  } else {
    std::fprintf(stderr, "shared/datasets/corridor not found: benchmarking on synthetic 160x120 images\n");
    cv::RNG rng(1);
    for (int i = 0; i < 111; ++i) {
      cv::Mat img(120, 160, CV_8UC3);
      rng.fill(img, cv::RNG::UNIFORM, 0, 256);
      cv::GaussianBlur(img, img, cv::Size(0, 0), 2.0);
      query_images.push_back(img);
      ref_images.push_back(img.clone());
    }
  }
  set.query_images = query_images;
  set.queries.resize(query_images.size());
  set.refs.resize(ref_images.size());
  ScopedLibraryThreads single(1, 1);
  parallel_for_index(query_images.size(), 0,
                     [&](std::size_t i) { set.queries[i] = technique.encode(query_images[i]); });
  parallel_for_index(ref_images.size(), 0, [&](std::size_t i) { set.refs[i] = technique.encode(ref_images[i]); });
  return set;
}

}  // namespace vprbench::bench
