// DTU Point Features as VPR-Bench's invariance mode reads it: SETnnn/Img{001..119}_{01..19}.bmp, image p
// (1..119) of a position on three arcs around the scene, under LED state l (1..19). The keyframe is
// SET001/Img001_01.bmp; the viewpoint axis is Img{p}_01 (position p, first light state) and the
// illumination axis Img001_{l} (first position, light state l), of SET001 (same place) and of a second SET
// (different place): SET004 as in the original when present, else the next SET folder after SET001 in
// name order (wrapping round to the first).
#include <algorithm>
#include <cctype>

#include "vprbench/core/error.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/dataset/variations/layouts/entries.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

constexpr int kPointFeaturesPositions = 119;
constexpr int kLightStates = 19;
const char* const kSameSet = "SET001";
const char* const kOriginalOtherSet = "SET004";

bool is_set_name(const std::string& name) {
  return name.size() == 6 && name.compare(0, 3, "SET") == 0 &&
         std::all_of(name.begin() + 3, name.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

std::string image_name(int position, int light) {
  std::string name = "Img";
  return name.append(padded(position, 3)).append("_").append(padded(light, 2)).append(".bmp");
}

bool detect_pointfeatures(const fs::path& dir) { return entry_exists(dir / kSameSet); }

std::string other_set(const fs::path& dir) {
  std::vector<std::string> sets;
  for (const auto& name : subfolder_names(dir))
    if (is_set_name(name) && name != kSameSet) sets.push_back(name);
  if (std::find(sets.begin(), sets.end(), kOriginalOtherSet) != sets.end()) return kOriginalOtherSet;
  if (sets.empty())
    throw Error(dir.string() + ": pointfeatures needs a second SETnnn folder for the different place, found only " +
                kSameSet);
  const auto after = std::upper_bound(sets.begin(), sets.end(), std::string(kSameSet));
  return after != sets.end() ? *after : sets.front();
}

void load_pointfeatures(const fs::path& dir, VariationSet& set) {
  require_folder(dir, kSameSet, "is not a folder (pointfeatures: SET001/ holds the same place)");
  const std::string other = other_set(dir);
  const std::string same_prefix = std::string(kSameSet) + "/";
  const std::string other_prefix = other + "/";
  set.keyframe = same_prefix + image_name(1, 1);

  VariationAxis viewpoint{"viewpoint", "position", {}};
  for (int p = 1; p <= kPointFeaturesPositions; ++p) {
    const std::string image = image_name(p, 1);
    viewpoint.steps.push_back(
        {static_cast<double>(p), image.substr(0, image.size() - 4), same_prefix + image, other_prefix + image});
  }
  VariationAxis illumination{"illumination", "state", {}};
  for (int l = 1; l <= kLightStates; ++l) {
    const std::string image = image_name(1, l);
    illumination.steps.push_back(
        {static_cast<double>(l), image.substr(0, image.size() - 4), same_prefix + image, other_prefix + image});
  }
  set.axes = {std::move(viewpoint), std::move(illumination)};
}

}  // namespace

VariationLayout pointfeatures_layout() {
  return {"pointfeatures",
          "DTU Point Features: 119 positions and 19 light states; keyframe SET001/Img001_01.bmp, different place "
          "SET004 (else the next SET)",
          "SET001/ and another SETnnn/ folder of Img{001..119}_{01..19}.bmp", detect_pointfeatures, load_pointfeatures};
}

}  // namespace vprbench
