#pragma once
// The plan of a generated variation-quantified set: which images exist, what each one's exact variation
// from its place's photograph is, and the axes a reader of the set finds (docs/invariance.md, "Making a
// variation-quantified set"). Pure data: dataset/variations/make_variations.h renders and writes it.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vprbench/dataset/variations/camera_model.h"
#include "vprbench/dataset/variations/illumination.h"
#include "vprbench/dataset/variations/variation_set.h"

namespace vprbench {

// The folder structure of the set, as the invariance layouts read them (dataset/variations/).
enum class VariationNaming {
  kLayoutJson,     // A/, B/ and layout.json (any axes)
  kPointFeatures,  // SET001/ (A), SET002/ (B): Img{001..119}_{01..19}.bmp
  kQutMultilane,   // Place1/ (A), Place2/ (B): {0..14}.jpg
  kMitMultiIllum,  // room1/ (A), room2/ (B): dir_{0..24}_mip2.jpg
};
VariationNaming parse_variation_naming(const std::string& name);  // throws naming the choices
std::string variation_naming_name(VariationNaming naming);

// One image's variation from its place's photograph. Applied in this order: the scene's light (direction,
// then colour), the camera's pose, then the camera's exposure, gamma and noise.
struct ImageVariation {
  std::optional<DirectionalLight> light;  // none: the photograph's own light (taken to come from the camera)
  double kelvin = 6500;
  CameraPose pose;
  double ev = 0;
  double gamma = 1;
  std::optional<double> snr_db;  // none: no noise added

  bool is_identity() const {
    return !light && kelvin == 6500 && pose.is_identity() && ev == 0 && gamma == 1 && !snr_db;
  }
};

// START:STOP:STEP, values START + i * STEP up to STOP (either direction).
struct AxisRange {
  double start = 0, stop = 0, step = 1;
};
// Parses "START:STOP:STEP"; throws naming `what` (the option) and the text.
AxisRange parse_axis_range(const std::string& text, const std::string& what);

// The axes the layout-json naming can write, in their standard order: yaw, pitch, forward, lateral,
// exposure, gamma, light, colour-temperature, noise.
std::vector<std::string> standard_axis_names();
// An axis's default range, in its parameter's unit (noise: the SNR in dB).
AxisRange default_axis_range(const std::string& axis);

struct VariationPlanOptions {
  VariationNaming naming = VariationNaming::kLayoutJson;
  // layout-json: the axes to write, in this order (empty: all, in the standard order), and ranges that
  // replace an axis's default. Each axis starts with its zero variation, prepended when its range does not.
  std::vector<std::string> axes;
  std::map<std::string, AxisRange> ranges;
  double light_azimuth_deg = 180;   // layout-json's light axis: from the left, its elevation falling
  bool full_grid = false;           // pointfeatures: all 119 x 19 images, not only those the axes use
  double lane_step_m = 1.2;         // qut-multilane: lateral step between lanes (the paper: about 1.2 m)
  double qut_forward_step_m = 3.5;  // qut-multilane: forward step (the paper: about 3.5 m)
  double scene_depth_m = 20;        // the camera model's d (pointfeatures' arcs are orbits about the scene)
};

struct PlannedImage {
  std::string place;  // "A" (the keyframe's place) or "B" (the different place)
  std::string file;   // relative to the set's folder, forward slashes
  std::string axis;   // the axis it is a step of; "base" for the unvaried photograph; "grid" for an image no
                      // axis uses (pointfeatures --full-grid)
  double value = 0;   // its value on that axis
  std::string label;
  ImageVariation variation;
};

struct VariationPlan {
  std::string keyframe;              // relative to the set's folder
  std::vector<VariationAxis> axes;   // what a reader of the set finds (same and different image per step)
  std::vector<PlannedImage> images;  // every file to write, once each, A's before B's
  // Render with the background plane alone (pointfeatures: its table-top scenes sit at the orbits' centre,
  // and a near plane would leave the frame on orbits of several metres).
  bool single_plane = false;
};

// Throws vprbench::Error naming the bad option (an unknown axis, a range of no steps, too many steps).
VariationPlan plan_variations(const VariationPlanOptions& options);

// pointfeatures: the camera pose of position 1..119 (three orbit arcs about the scene, docs) and the light
// of state 1..19 (none for state 1; the paper's LED angles for the others).
CameraPose pointfeatures_pose(int position, double scene_depth_m);
std::optional<DirectionalLight> pointfeatures_light(int state);

}  // namespace vprbench
