// QUT multi-lane as VPR-Bench's invariance mode reads it: Place1/{0..14}.jpg (same place) and
// Place2/{0..14}.jpg (different place), 15 camera positions on a 5 lateral x 3 forward grid: position i is
// forward step i / 5 and lateral step i % 5. The keyframe is Place1/0.jpg; one axis, "viewpoint", of the
// 15 positions in index order.
#include "vprbench/dataset/dataset.h"
#include "vprbench/dataset/variations/layouts/entries.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

constexpr int kMultilanePositions = 15;

bool detect_qut_multilane(const fs::path& dir) { return entry_exists(dir / "Place1") || entry_exists(dir / "Place2"); }

void load_qut_multilane(const fs::path& dir, VariationSet& set) {
  require_folder(dir, "Place1", "is not a folder (qut-multilane: Place1/ holds the same place)");
  require_folder(dir, "Place2", "is not a folder (qut-multilane: Place2/ holds the different place)");
  set.keyframe = "Place1/0.jpg";
  VariationAxis viewpoint{"viewpoint", "position", {}};
  for (int i = 0; i < kMultilanePositions; ++i) {
    const std::string image = std::to_string(i) + ".jpg";
    viewpoint.steps.push_back({static_cast<double>(i), image, "Place1/" + image, "Place2/" + image});
  }
  set.axes = {std::move(viewpoint)};
}

}  // namespace

VariationLayout qut_multilane_layout() {
  return {"qut-multilane", "QUT multi-lane: 15 positions (5 lateral x 3 forward) of two places; keyframe Place1/0.jpg",
          "Place1/{0..14}.jpg and Place2/{0..14}.jpg", detect_qut_multilane, load_qut_multilane};
}

}  // namespace vprbench
