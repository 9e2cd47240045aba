// MIT multi-illumination as VPR-Bench's invariance mode reads it: room folders of dir_{0..24}_mip2.jpg, one
// image per flash direction. The rooms are the folders directly in the set holding dir_0_mip2.jpg; the first
// two in name order are the same place (keyframe <room1>/dir_0_mip2.jpg) and the different place. One axis,
// "illumination", of the 25 flash directions in index order.
#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/dataset/variations/layouts/entries.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

constexpr int kDirections = 25;
const char* const kFirstImage = "dir_0_mip2.jpg";

std::vector<std::string> rooms(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& name : subfolder_names(dir))
    if (entry_exists(dir / name / kFirstImage)) found.push_back(name);
  return found;
}

bool detect_mit_multiillum(const fs::path& dir) { return !rooms(dir).empty(); }

void load_mit_multiillum(const fs::path& dir, VariationSet& set) {
  const auto found = rooms(dir);
  if (found.size() < 2)
    throw Error(dir.string() + ": mit-multiillum needs two room folders holding " + kFirstImage + ", found " +
                (found.empty() ? std::string("none") : "only " + found.front() + "/"));
  const std::string same = found[0] + "/", different = found[1] + "/";
  set.keyframe = same + kFirstImage;
  VariationAxis illumination{"illumination", "flash direction", {}};
  for (int i = 0; i < kDirections; ++i) {
    const std::string label = std::string("dir_").append(std::to_string(i));
    const std::string image = label + "_mip2.jpg";
    illumination.steps.push_back({static_cast<double>(i), label, same + image, different + image});
  }
  set.axes = {std::move(illumination)};
}

}  // namespace

VariationLayout mit_multiillum_layout() {
  return {"mit-multiillum",
          "MIT multi-illumination: 25 flash directions of two rooms (the first two in name order); keyframe "
          "<room1>/dir_0_mip2.jpg",
          "two folders of dir_{0..24}_mip2.jpg", detect_mit_multiillum, load_mit_multiillum};
}

}  // namespace vprbench
