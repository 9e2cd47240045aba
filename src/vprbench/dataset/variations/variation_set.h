#pragma once
// A variation-quantified set (VPR-Bench's invariance mode): one keyframe of place A, and for each axis of
// variation (viewpoint, illumination, ...) an ordered list of quantified steps, each with an image of place A
// at that step and an image of a different place B. The invariance analysis matches the keyframe (a
// single-image map) against every image and compares the two score curves (docs/invariance.md).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace vprbench {

// One quantified step of an axis. Image paths are relative to VariationSet::root (forward slashes), so that
// results name them portably; an image may be absent on disk (it then scores 0, and is counted).
struct VariationStep {
  double value = 0;             // the quantity, in the axis unit (degrees, metres, EV, kelvin, index, ...)
  std::string label;            // how the layout names the step ("Img012_01", "3.jpg"); may be empty
  std::string same_image;       // place A at this step
  std::string different_image;  // place B at this step
};

struct VariationAxis {
  std::string name;  // "viewpoint", "illumination", "yaw", "exposure", ... unique within a set
  std::string unit;  // "deg", "m", "EV", "K", "position", "state", ...
  std::vector<VariationStep> steps;
};

struct VariationSet {
  std::filesystem::path root;  // the folder as given
  std::string name;            // its folder name
  std::string layout;          // the layout that read it ("pointfeatures", "layout.json", ...)
  std::string keyframe;        // relative to root, like the step images
  std::vector<VariationAxis> axes;

  std::filesystem::path resolve(const std::string& relative) const { return root / relative; }
};

}  // namespace vprbench
