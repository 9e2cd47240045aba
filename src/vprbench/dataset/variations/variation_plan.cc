#include "vprbench/dataset/variations/variation_plan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <initializer_list>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"

namespace vprbench {

namespace {

constexpr std::size_t kMaxSteps = 1000;

// One axis of the layout-json naming: its unit, default range, the parameter value that changes nothing,
// and how a value becomes a variation, a label and the number a reader plots.
struct AxisDefinition {
  std::string name, unit;
  AxisRange range;
  double zero;               // the range value of the unvaried photograph
  bool always_prepend_zero;  // noise: its range is an SNR, and "no noise" is not one of its values
  std::function<void(double, ImageVariation&)> apply;
  std::function<std::string(double)> label;
  std::function<double(double)> axis_value;  // range value -> layout value (identity but for noise)
};

std::string signed_text(double v) { return (v >= 0 ? "+" : "") + number_text(v); }

// Noise is plotted as the noise's RMS over the signal's (0 = none), rising with the variation.
double noise_ratio(double snr_db) { return std::round(std::pow(10.0, -snr_db / 20.0) * 1e9) / 1e9; }

const std::vector<AxisDefinition>& axis_definitions() {
  const auto identity = [](double v) { return v; };
  static const std::vector<AxisDefinition> axes = {
      {"yaw",
       "deg",
       {0, 30, 2},
       0,
       false,
       [](double v, ImageVariation& x) { x.pose.yaw_deg = v; },
       [](double v) { return "yaw" + signed_text(v); },
       identity},
      {"pitch",
       "deg",
       {0, 20, 2},
       0,
       false,
       [](double v, ImageVariation& x) { x.pose.pitch_deg = v; },
       [](double v) { return "pitch" + signed_text(v); },
       identity},
      {"forward",
       "m",
       {0, 5, 0.5},
       0,
       false,
       [](double v, ImageVariation& x) { x.pose.forward_m = v; },
       [](double v) { return "forward" + signed_text(v) + "m"; },
       identity},
      {"lateral",
       "m",
       {0, 2, 0.2},
       0,
       false,
       [](double v, ImageVariation& x) { x.pose.lateral_m = v; },
       [](double v) { return "lateral" + signed_text(v) + "m"; },
       identity},
      {"exposure",
       "EV",
       {0, -4, -0.5},
       0,
       false,
       [](double v, ImageVariation& x) { x.ev = v; },
       [](double v) { return "ev" + signed_text(v); },
       identity},
      {"gamma",
       "gamma",
       {1, 3, 0.25},
       1,
       false,
       [](double v, ImageVariation& x) { x.gamma = v; },
       [](double v) { return "gamma" + number_text(v); },
       identity},
      // The angle between the light and the optical axis: 0 is the photograph's own light (from the camera).
      {"light",
       "deg",
       {0, 80, 10},
       0,
       false,
       nullptr,
       [](double v) { return "light" + number_text(v) + "deg"; },
       identity},
      {"colour-temperature",
       "K",
       {6500, 2500, -500},
       6500,
       false,
       [](double v, ImageVariation& x) { x.kelvin = v; },
       [](double v) { return number_text(v) + "K"; },
       identity},
      {"noise",
       "noise/signal rms",
       {40, 10, -5},
       0,
       true,
       [](double v, ImageVariation& x) { x.snr_db = v; },
       [](double v) { return "snr" + number_text(v) + "dB"; },
       noise_ratio},
  };
  return axes;
}

const AxisDefinition& axis_definition(const std::string& name) {
  for (const auto& axis : axis_definitions())
    if (axis.name == name) return axis;
  std::string names;
  for (const auto& axis : axis_definitions()) names += (names.empty() ? "" : ", ") + axis.name;
  throw Error("unknown axis '" + name + "' (axes: " + names + ")");
}

// The range's values, each rounded to 1e-9 so that 0.2 * 3 is written 0.6.
std::vector<double> range_values(const AxisRange& r, const std::string& axis) {
  const std::string what =
      "--range " + axis + "=" + number_text(r.start) + ":" + number_text(r.stop) + ":" + number_text(r.step);
  if (!std::isfinite(r.start) || !std::isfinite(r.stop) || !std::isfinite(r.step) || r.step == 0)
    throw Error(what + ": the step must be a non-zero number");
  const double span = (r.stop - r.start) / r.step;
  if (span < -1e-9) throw Error(what + ": the step goes away from STOP (give it the sign of STOP - START)");
  const double count = std::floor(span + 1e-9) + 1;
  if (count > kMaxSteps) throw Error(what + ": more than " + std::to_string(kMaxSteps) + " steps");
  std::vector<double> values;
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i)
    values.push_back(std::round((r.start + static_cast<double>(i) * r.step) * 1e9) / 1e9 + 0.0);
  return values;
}

std::string step_file(const std::string& place, const std::string& axis, std::size_t index, std::size_t count) {
  const int width = count > 100 ? 3 : 2;
  char digits[16];
  std::snprintf(digits, sizeof digits, "%0*zu", width, index);
  return place + "/" + axis + "_" + digits + ".png";
}

VariationPlan plan_layout_json(const VariationPlanOptions& options) {
  VariationPlan plan;
  plan.keyframe = "A/base.png";
  std::vector<PlannedImage> a_images{{"A", "A/base.png", "base", 0, "base", {}}};
  std::vector<PlannedImage> b_images{{"B", "B/base.png", "base", 0, "base", {}}};
  const std::vector<std::string> names = options.axes.empty() ? standard_axis_names() : options.axes;
  for (const auto& entry : options.ranges) {
    axis_definition(entry.first);  // an unknown name in --range is refused too
    if (std::find(names.begin(), names.end(), entry.first) == names.end())
      throw Error("--range " + entry.first + ": that axis is not among --axes");
  }
  for (std::size_t n = 0; n < names.size(); ++n) {
    const AxisDefinition& def = axis_definition(names[n]);
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(n), def.name) !=
        names.begin() + static_cast<std::ptrdiff_t>(n))
      throw Error("--axes: '" + def.name + "' is given twice");
    const auto given = options.ranges.find(def.name);
    const std::vector<double> values =
        range_values(given != options.ranges.end() ? given->second : def.range, def.name);
    const bool zero_first = !def.always_prepend_zero && values.front() == def.zero;
    VariationAxis axis{def.name, def.unit, {}};
    // Step 0 is the unvaried photograph of each place: the keyframe itself for place A.
    axis.steps.push_back({def.always_prepend_zero ? 0.0 : def.axis_value(def.zero),
                          def.always_prepend_zero ? "none" : def.label(def.zero), "A/base.png", "B/base.png"});
    const std::size_t count = values.size() + (zero_first ? 0 : 1);
    for (std::size_t i = zero_first ? 1 : 0; i < values.size(); ++i) {
      const double v = values[i];
      ImageVariation variation;
      if (def.name == "light") {
        if (!(v >= 0 && v <= 90)) throw Error("--range light: the angle from the camera must be within 0..90 degrees");
        variation.light = DirectionalLight{options.light_azimuth_deg, 90 - v};
      } else {
        def.apply(v, variation);
      }
      const std::size_t index = axis.steps.size();
      const std::string same = step_file("A", def.name, index, count);
      const std::string different = step_file("B", def.name, index, count);
      const double value = def.axis_value(v);
      axis.steps.push_back({value, def.label(v), same, different});
      a_images.push_back({"A", same, def.name, value, def.label(v), variation});
      b_images.push_back({"B", different, def.name, value, def.label(v), variation});
    }
    plan.axes.push_back(std::move(axis));
  }
  plan.images = std::move(a_images);
  plan.images.insert(plan.images.end(), b_images.begin(), b_images.end());
  return plan;
}

std::string pointfeatures_file(const std::string& set, int position, int state) {
  char name[64];
  std::snprintf(name, sizeof name, "%s/Img%03d_%02d.bmp", set.c_str(), position, state);
  return name;
}

VariationPlan plan_pointfeatures(const VariationPlanOptions& options) {
  VariationPlan plan;
  plan.keyframe = pointfeatures_file("SET001", 1, 1);
  plan.single_plane = true;
  VariationAxis viewpoint{"viewpoint", "position", {}}, illumination{"illumination", "state", {}};
  for (int p = 1; p <= 119; ++p) {
    char label[16];
    std::snprintf(label, sizeof label, "Img%03d_01", p);
    viewpoint.steps.push_back(
        {static_cast<double>(p), label, pointfeatures_file("SET001", p, 1), pointfeatures_file("SET002", p, 1)});
  }
  for (int l = 1; l <= 19; ++l) {
    char label[16];
    std::snprintf(label, sizeof label, "Img001_%02d", l);
    illumination.steps.push_back(
        {static_cast<double>(l), label, pointfeatures_file("SET001", 1, l), pointfeatures_file("SET002", 1, l)});
  }
  plan.axes = {viewpoint, illumination};
  for (const auto& [place, set] :
       std::initializer_list<std::pair<std::string, std::string>>{{"A", "SET001"}, {"B", "SET002"}})
    for (int p = 1; p <= 119; ++p)
      for (int l = 1; l <= 19; ++l) {
        const bool on_axis = l == 1 || p == 1;
        if (!on_axis && !options.full_grid) continue;
        PlannedImage image{place, pointfeatures_file(set, p, l), "grid", 0, {}, {}};
        if (p == 1 && l == 1) {
          image.axis = "base";
        } else if (l == 1) {
          image.axis = "viewpoint";
          image.value = p;
        } else if (p == 1) {
          image.axis = "illumination";
          image.value = l;
        }
        image.label = image.file.substr(set.size() + 1, 9);
        image.variation.pose = pointfeatures_pose(p, options.scene_depth_m);
        image.variation.light = pointfeatures_light(l);
        plan.images.push_back(std::move(image));
      }
  return plan;
}

VariationPlan plan_qut_multilane(const VariationPlanOptions& options) {
  if (!(std::isfinite(options.lane_step_m) && std::isfinite(options.qut_forward_step_m)))
    throw Error("--lane-step-m and --forward-step-m must be numbers of metres");
  VariationPlan plan;
  plan.keyframe = "Place1/0.jpg";
  VariationAxis viewpoint{"viewpoint", "position", {}};
  for (int i = 0; i < 15; ++i) {
    const std::string name = std::to_string(i) + ".jpg";
    viewpoint.steps.push_back({static_cast<double>(i), name, "Place1/" + name, "Place2/" + name});
  }
  plan.axes = {viewpoint};
  for (const std::string place : {"A", "B"})
    for (int i = 0; i < 15; ++i) {
      const std::string name = std::to_string(i) + ".jpg";
      PlannedImage image{place,
                         (place == "A" ? "Place1/" : "Place2/") + name,
                         i == 0 ? "base" : "viewpoint",
                         static_cast<double>(i),
                         name,
                         {}};
      // Position i: forward step i / 5 and lateral (lane) step i % 5: 5 lanes x 3 forward positions.
      image.variation.pose.forward_m = (i / 5) * options.qut_forward_step_m;
      image.variation.pose.lateral_m = (i % 5) * options.lane_step_m;
      plan.images.push_back(std::move(image));
    }
  return plan;
}

// mit-multiillum: direction 0 is the photograph's own light; 1..24 are 8 azimuths (every 45 degrees from the
// right) at elevations 60, 40 and 20 degrees.
std::optional<DirectionalLight> mit_light(int direction) {
  if (direction == 0) return std::nullopt;
  static constexpr std::array<double, 3> kElevations = {60, 40, 20};
  return DirectionalLight{45.0 * ((direction - 1) % 8), kElevations[static_cast<std::size_t>((direction - 1) / 8)]};
}

VariationPlan plan_mit_multiillum(const VariationPlanOptions&) {
  VariationPlan plan;
  plan.keyframe = "room1/dir_0_mip2.jpg";
  VariationAxis illumination{"illumination", "flash direction", {}};
  for (int k = 0; k < 25; ++k) {
    const std::string name = "dir_" + std::to_string(k) + "_mip2.jpg";
    illumination.steps.push_back({static_cast<double>(k), name, "room1/" + name, "room2/" + name});
  }
  plan.axes = {illumination};
  for (const std::string place : {"A", "B"})
    for (int k = 0; k < 25; ++k) {
      const std::string name = "dir_" + std::to_string(k) + "_mip2.jpg";
      PlannedImage image{place,
                         (place == "A" ? "room1/" : "room2/") + name,
                         k == 0 ? "base" : "illumination",
                         static_cast<double>(k),
                         name,
                         {}};
      image.variation.light = mit_light(k);
      plan.images.push_back(std::move(image));
    }
  return plan;
}

}  // namespace

VariationNaming parse_variation_naming(const std::string& name) {
  if (name == "layout-json") return VariationNaming::kLayoutJson;
  if (name == "pointfeatures") return VariationNaming::kPointFeatures;
  if (name == "qut-multilane") return VariationNaming::kQutMultilane;
  if (name == "mit-multiillum") return VariationNaming::kMitMultiIllum;
  throw Error("--naming: unknown naming '" + name +
              "' (namings: layout-json, pointfeatures, qut-multilane, mit-multiillum)");
}

std::string variation_naming_name(VariationNaming naming) {
  switch (naming) {
    case VariationNaming::kLayoutJson:
      return "layout-json";
    case VariationNaming::kPointFeatures:
      return "pointfeatures";
    case VariationNaming::kQutMultilane:
      return "qut-multilane";
    case VariationNaming::kMitMultiIllum:
      return "mit-multiillum";
  }
  return "layout-json";
}

AxisRange parse_axis_range(const std::string& text, const std::string& what) {
  AxisRange r;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf:%lf:%lf%c", &r.start, &r.stop, &r.step, &tail) != 3)
    throw Error(what + ": expected START:STOP:STEP (e.g. 0:30:2), got '" + text + "'");
  return r;
}

std::vector<std::string> standard_axis_names() {
  std::vector<std::string> names;
  for (const auto& axis : axis_definitions()) names.push_back(axis.name);
  return names;
}

AxisRange default_axis_range(const std::string& axis) { return axis_definition(axis).range; }

VariationPlan plan_variations(const VariationPlanOptions& options) {
  if (options.naming != VariationNaming::kLayoutJson && (!options.axes.empty() || !options.ranges.empty()))
    throw Error("--axes and --range choose the axes of --naming layout-json; " + variation_naming_name(options.naming) +
                " has fixed axes");
  if (options.full_grid && options.naming != VariationNaming::kPointFeatures)
    throw Error("--full-grid is for --naming pointfeatures (119 positions x 19 illuminations)");
  switch (options.naming) {
    case VariationNaming::kLayoutJson:
      return plan_layout_json(options);
    case VariationNaming::kPointFeatures:
      return plan_pointfeatures(options);
    case VariationNaming::kQutMultilane:
      return plan_qut_multilane(options);
    case VariationNaming::kMitMultiIllum:
      return plan_mit_multiillum(options);
  }
  return {};
}

// Three arcs about the scene point ahead of the keyframe (the paper's Point Features figure: arcs of 40, 25
// and 20 degrees at radii 0.5, 0.65 and 0.8 m), scaled so that arc 1's radius is the scene depth d; the
// arcs share their middle direction, and position 1 (arc 1's first) is the keyframe's pose.
CameraPose pointfeatures_pose(int position, double scene_depth_m) {
  struct Arc {
    int first, count;
    double span_deg, radius_ratio;
  };
  static constexpr std::array<Arc, 3> kArcs = {{{1, 49, 40, 1.0}, {50, 45, 25, 1.3}, {95, 25, 20, 1.6}}};
  if (position < 1 || position > 119) throw Error("pointfeatures: position must be 1..119");
  constexpr double kMiddle = 20;  // arc 1 runs 0..40 degrees
  for (const Arc& arc : kArcs)
    if (position < arc.first + arc.count) {
      const double t = static_cast<double>(position - arc.first) / (arc.count - 1);
      CameraPose pose =
          orbit_pose(scene_depth_m, scene_depth_m * arc.radius_ratio, kMiddle - arc.span_deg / 2 + t * arc.span_deg);
      pose.lateral_m += 0.0;  // -0 -> 0
      return pose;
    }
  return {};
}

// The paper's table of the 19 LEDs (azimuth, elevation in degrees). Its header letters are swapped against
// its caption; the 0..360 column is taken as the azimuth and the 56..86 one as the elevation. State 1 is
// the keyframe's light, so LED 1's angles are not used.
std::optional<DirectionalLight> pointfeatures_light(int state) {
  static constexpr std::array<std::array<double, 2>, 19> kLeds = {{{264, 57},
                                                                   {277, 57},
                                                                   {227, 68},
                                                                   {245, 72},
                                                                   {270, 73},
                                                                   {297, 72},
                                                                   {314, 68},
                                                                   {174, 74},
                                                                   {170, 80},
                                                                   {152, 86},
                                                                   {28, 86},
                                                                   {10, 80},
                                                                   {6, 74},
                                                                   {125, 65},
                                                                   {109, 68},
                                                                   {89, 69},
                                                                   {69, 68},
                                                                   {53, 64},
                                                                   {97, 56}}};
  if (state < 1 || state > 19) throw Error("pointfeatures: illumination state must be 1..19");
  if (state == 1) return std::nullopt;
  const auto& led = kLeds[static_cast<std::size_t>(state - 1)];
  return DirectionalLight{led[0], led[1]};
}

}  // namespace vprbench
