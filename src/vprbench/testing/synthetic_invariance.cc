#include "vprbench/testing/synthetic_invariance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vprbench::testing {

namespace {

// How one technique's same-place score falls off along each axis, and where its different-place curve lies.
struct Profile {
  double yaw_width;   // same = exp(-(yaw / width)^2)
  double exposure_k;  // same = 1 - k |EV|^1.5, darker steps 20 % worse
  double view_width;  // same = floor + (1 - floor) exp(-d / width), d = distance from the keyframe's position
  double view_floor;  //
  double different;   // the different-place curve's level (a small ripple around it)
  double self_score;  // the keyframe against itself on the technique's raw scale
  const char* spec;
};

// HOG fails on every axis; CoHOG on none (but a missing image, under vprbench); NetVLAD on yaw and viewpoint.
constexpr Profile kProfiles[] = {
    {20, 0.26, 8, 0.05, 0.30, 1.0, "hog:size=512x512,cell=16,bins=9"},
    {70, 0.08, 40, 0.45, 0.25, 2.5, "cohog:size=512x512,entropy=0.4"},
    {32, 0.05, 18, 0.20, 0.42, 0.92, "cnn:model=netvlad.onnx,layer=vlad,size=640x480"},
};

struct StepDef {
  double value;
  std::string label, same, different;
};

struct AxisDef {
  std::string name, unit;
  std::vector<StepDef> steps;
  std::size_t keyframe_step;  // the step whose same-place image shows the keyframe's conditions
};

std::string printed(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::vector<AxisDef> axes_of_set() {
  std::vector<AxisDef> axes;
  AxisDef yaw{"yaw", "deg", {}, 0};
  for (int i = 0; i < 16; ++i) {
    const std::string stem = "yaw_" + printed("%02.0f", 3.0 * i) + ".png";
    yaw.steps.push_back({3.0 * i, "yaw+" + std::to_string(3 * i), "A/" + stem, "B/" + stem});
  }
  axes.push_back(std::move(yaw));
  AxisDef exposure{"exposure", "EV", {}, 4};
  for (int i = 0; i < 9; ++i) {
    const double ev = -2 + 0.5 * i;
    const std::string stem = "exposure_" + printed("%+.1f", ev) + ".png";
    exposure.steps.push_back({ev, printed("ev%+.1f", ev), "A/" + stem, "B/" + stem});
  }
  axes.push_back(std::move(exposure));
  AxisDef viewpoint{"viewpoint", "position", {}, 0};
  for (int p = 1; p <= 119; ++p) {
    const std::string stem = "Img" + printed("%03.0f", p) + "_01.bmp";
    viewpoint.steps.push_back({static_cast<double>(p), "Img" + printed("%03.0f", p) + "_01", "A/" + stem, "B/" + stem});
  }
  axes.push_back(std::move(viewpoint));
  return axes;
}

// Distance of a DTU-like position from the keyframe's (position 1): three arcs, 1-49, 50-94 and 95-119, the
// later arcs further away, each nearest the keyframe in its middle.
double view_distance(double p) {
  if (p <= 49) return p - 1;
  if (p <= 94) return 15 + std::abs(p - 72);
  return 30 + std::abs(p - 107);
}

// The ripples' phase per step: long axes ripple more slowly, so 119 steps do not zigzag.
double phase_step(const AxisDef& axis, double per_step) {
  return per_step * std::min(1.0, 16.0 / static_cast<double>(axis.steps.size()));
}

double same_score(const AxisDef& axis, std::size_t i, const Profile& profile, double widen) {
  if (i == axis.keyframe_step) return 1;
  const double v = axis.steps[i].value;
  const double ripple = 0.02 * std::sin(phase_step(axis, 2.1) * static_cast<double>(i) + profile.yaw_width);
  double s = 0;
  if (axis.name == "yaw") {
    s = std::exp(-std::pow(v / (profile.yaw_width * widen), 2));
  } else if (axis.name == "exposure") {
    s = 1 - profile.exposure_k / widen * (v < 0 ? 1.2 : 1.0) * std::pow(std::abs(v), 1.5);
  } else {
    s = profile.view_floor + (1 - profile.view_floor) * std::exp(-view_distance(v) / (profile.view_width * widen));
  }
  return std::clamp(s + ripple, 0.0, 1.0);
}

double different_score(const AxisDef& axis, std::size_t i, const Profile& profile, double shift, int technique) {
  return std::clamp(
      profile.different + shift + 0.05 * std::sin(phase_step(axis, 1.7) * static_cast<double>(i) + technique), 0.0,
      1.0);
}

// The unsigned shoelace area of (i, same_i) then (i, different_i), same direction, closed (metrics/invariance.h).
double shoelace(const std::vector<results::InvariancePoint>& points) {
  std::vector<std::pair<double, double>> polygon;
  for (std::size_t i = 0; i < points.size(); ++i) polygon.emplace_back(static_cast<double>(i), points[i].same);
  for (std::size_t i = 0; i < points.size(); ++i) polygon.emplace_back(static_cast<double>(i), points[i].different);
  double twice = 0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const auto& [x0, y0] = polygon[k];
    const auto& [x1, y1] = polygon[(k + 1) % polygon.size()];
    twice += x0 * y1 - x1 * y0;
  }
  return std::abs(twice) / 2;
}

results::InvarianceAxisResult axis_result(const AxisDef& axis, const Profile& profile, int technique, double widen,
                                          double shift, bool vprbench, const std::string& missing_image) {
  results::InvarianceAxisResult r;
  r.axis = axis.name;
  r.unit = axis.unit;
  for (std::size_t i = 0; i < axis.steps.size(); ++i) {
    const StepDef& step = axis.steps[i];
    results::InvariancePoint p;
    p.value = step.value;
    p.label = step.label;
    p.same_image = step.same;
    p.different_image = step.different;
    p.same_missing = step.same == missing_image;
    p.different_missing = step.different == missing_image;
    p.same = p.same_missing ? 0 : same_score(axis, i, profile, widen);
    p.different = p.different_missing ? 0 : different_score(axis, i, profile, shift, technique);
    // The original scores both images of a step 0 when either is missing.
    if (vprbench && (p.same_missing || p.different_missing)) p.same = p.different = 0;
    p.same_raw = p.same * profile.self_score;
    p.different_raw = p.different * profile.self_score;
    r.missing_images += (p.same_missing ? 1 : 0) + (p.different_missing ? 1 : 0);
    r.points.push_back(std::move(p));
  }
  double highest_different = -INFINITY;
  for (const auto& p : r.points) highest_different = std::max(highest_different, p.different);
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    auto& p = r.points[i];
    r.area_between += p.same - p.different;
    p.margin = p.same - highest_different;
    if (p.margin <= 0 && !r.limit) r.limit = i;
  }
  if (vprbench) r.shoelace = shoelace(r.points);
  return r;
}

}  // namespace

std::vector<std::string> synthetic_invariance_technique_names(int count) {
  static const std::vector<std::string> names{"HOG",       "CoHOG", "NetVLAD",    "AlexNet", "AMOSNet",
                                              "HybridNet", "CALC",  "RegionVLAD", "AP-GeM",  "DenseVLAD"};
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i)
    out.push_back(i < static_cast<int>(names.size()) ? names[static_cast<std::size_t>(i)]
                                                     : "Technique" + std::to_string(i + 1));
  return out;
}

results::InvarianceDocument synthetic_invariance_document(const SyntheticInvarianceOptions& options) {
  const bool vprbench = options.protocol == "vprbench";
  results::InvarianceDocument doc;
  doc.vprbench_version = "0.1.0";
  doc.created_utc = "2026-01-01T00:00:00Z";
  doc.command = "synthetic_invariance (test data, not a measurement)";
  doc.protocol = options.protocol;
  doc.machine = {{"hostname", "synthetic"}, {"cpu", "none"}, {"cores", 2}, {"os", "none"}};
  doc.complete = true;

  const std::vector<AxisDef> axes = axes_of_set();
  struct SetDef {
    std::string name;
    double widen, shift;  // the second set is a little harder: narrower curves, a closer different place
    std::string missing_image;
  };
  const SetDef sets[] = {{"corridor-variations", 1.0, 0.0, ""},
                         {"gardens variations", 0.85, 0.03, axes[2].steps.back().different}};
  std::size_t images = 1;  // the keyframe
  for (const auto& axis : axes) images += 2 * axis.steps.size();
  for (const SetDef& set : sets) {
    doc.sets.push_back({set.name, "/nonexistent/synthetic_variations/" + set.name, "layout.json", "A/keyframe.png",
                        images, set.missing_image.empty() ? 0u : 1u});
    for (std::size_t t = 0; t < options.techniques.size(); ++t) {
      const Profile& profile = kProfiles[t % 3];
      const double widen = set.widen * (1 + 0.15 * static_cast<double>(t / 3));
      results::InvarianceRun run;
      run.set = set.name;
      run.technique = {options.techniques[t], std::string(profile.spec)};
      run.self_score = profile.self_score;
      for (const auto& axis : axes)
        run.axes.push_back(
            axis_result(axis, profile, static_cast<int>(t), widen, set.shift, vprbench, set.missing_image));
      run.timing.encode_s_per_image = 0.004 * static_cast<double>(t + 1);
      run.timing.match_s_per_pair = 2e-6 * static_cast<double>(t + 1);
      run.timing.source = "synthetic";
      run.notes = {"synthetic data: not a measurement"};
      doc.runs.push_back(std::move(run));
    }
  }
  return doc;
}

}  // namespace vprbench::testing
