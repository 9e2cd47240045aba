#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "vprbench/cli/commands.h"
#include "vprbench/cli/run_flags.h"
#include "vprbench/core/error.h"
#include "vprbench/dataset/variations/make_variations.h"

namespace vprbench::cli {

namespace {

void parse_size(const std::string& text, MakeVariationsOptions& options) {
  char x = 0, tail = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &options.width, &x, &options.height, &tail) != 3 || x != 'x' ||
      options.width < 8 || options.height < 8)
    throw Error("--size: expected WIDTHxHEIGHT of at least 8x8 px, e.g. 320x240, got '" + text + "'");
}

cv::Rect2d parse_region(const std::string& text) {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &x0, &y0, &x1, &y1, &tail) != 4)
    throw Error("--foreground-region: expected X0,Y0,X1,Y1 in fractions of the image, e.g. 0.3,0.5,0.7,1, got '" +
                text + "'");
  return {x0, y0, x1 - x0, y1 - y0};
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

}  // namespace

void add_make_dataset_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions) {
  auto* group = app.add_subcommand("make-dataset", "Generate datasets from real photographs (docs/invariance.md)");
  group->require_subcommand(1);
  auto* sub = group->add_subcommand(
      "variations",
      "A variation-quantified set for `vprbench invariance`: two places of a dataset under exactly stated camera "
      "poses and illumination (docs/invariance.md)");
  struct Args {
    std::string from, out, naming = "layout-json", size, axes, region, border = "replicate", name;
    std::vector<std::string> ranges;
    long long place_a = -1, place_b = -1;
    std::uint64_t seed = 1;
    bool full_grid = false, force = false;
    int threads = 0;
    MakeVariationsOptions defaults;
  };
  auto args = std::make_shared<Args>();
  auto& d = args->defaults;
  sub->add_option("--from", args->from, "source dataset folder (its reference images are the places)")->required();
  sub->add_option("--out", args->out, "output folder (new or empty)")->required();
  sub->add_option("--naming", args->naming, "layout-json, pointfeatures, qut-multilane or mit-multiillum")
      ->capture_default_str();
  sub->add_option("--place-a", args->place_a, "reference index of place A, the keyframe's (default R/4)");
  sub->add_option("--place-b", args->place_b, "reference index of place B, the different place (default 3R/4)");
  sub->add_option("--size", args->size, "resize both photographs to WIDTHxHEIGHT first (default: place A's size)");
  sub->add_option("--seed", args->seed, "seed of the sensor noise")->capture_default_str();
  sub->add_option("--axes", args->axes,
                  "layout-json: the axes, comma-separated (default: yaw,pitch,forward,lateral,exposure,gamma,light,"
                  "colour-temperature,noise)");
  sub->add_option("--range", args->ranges,
                  "layout-json: AXIS=START:STOP:STEP replacing an axis's default range (repeatable; noise: SNR in dB)");
  sub->add_option("--light-azimuth-deg", d.plan.light_azimuth_deg,
                  "layout-json light axis: the light's azimuth (0 right, 90 above, 180 left)")
      ->capture_default_str();
  sub->add_flag("--full-grid", args->full_grid, "pointfeatures: all 119 x 19 images, not only the two axes");
  sub->add_option("--lane-step-m", d.plan.lane_step_m, "qut-multilane: lateral step between lanes, metres")
      ->capture_default_str();
  sub->add_option("--forward-step-m", d.plan.qut_forward_step_m, "qut-multilane: forward step, metres")
      ->capture_default_str();
  sub->add_option("--hfov-deg", d.camera.hfov_deg, "camera's horizontal field of view, degrees")->capture_default_str();
  sub->add_option("--scene-depth-m", d.camera.scene_depth_m, "depth of the background plane, metres")
      ->capture_default_str();
  sub->add_option("--foreground-depth-m", d.camera.foreground_depth_m,
                  "depth of the foreground plane, metres (0 = none)")
      ->capture_default_str();
  sub->add_option("--foreground-region", args->region,
                  "the foreground plane's part of the image, X0,Y0,X1,Y1 fractions (default 0.3,0.5,0.7,1; not used by "
                  "pointfeatures)");
  sub->add_option("--foreground-feather", d.camera.foreground_feather,
                  "the foreground's edges fade in over this fraction of the width")
      ->capture_default_str();
  sub->add_option("--border", args->border, "what fills views outside the photograph: replicate or black")
      ->capture_default_str();
  sub->add_option("--surface-curvature", d.surface.curvature, "the lit surface's tunnel curvature")
      ->capture_default_str();
  sub->add_option("--relief", d.surface.relief, "bumps of the lit surface fitted from the image's grey level")
      ->capture_default_str();
  sub->add_option("--ambient", d.surface.ambient, "part of the light that ignores the surface's orientation")
      ->capture_default_str();
  sub->add_option("--name", args->name, "the set's name (default: <source>-variations)");
  sub->add_flag("--force", args->force, "replace the set an earlier make-dataset wrote in --out");
  add_threads_flag(sub, args->threads);
  actions.emplace_back(sub, [args] {
    const auto start = std::chrono::steady_clock::now();
    MakeVariationsOptions options = args->defaults;
    options.from = args->from;
    options.out = args->out;
    options.plan.naming = parse_variation_naming(args->naming);
    options.place_a = args->place_a;
    options.place_b = args->place_b;
    if (!args->size.empty()) parse_size(args->size, options);
    options.seed = args->seed;
    options.plan.axes = split_commas(args->axes);
    for (const auto& range : args->ranges) {
      const auto eq = range.find('=');
      if (eq == std::string::npos || eq == 0)
        throw Error("--range: expected AXIS=START:STOP:STEP (e.g. yaw=0:20:5), got '" + range + "'");
      const std::string axis = range.substr(0, eq);
      if (options.plan.ranges.count(axis)) throw Error("--range " + axis + ": given twice");
      options.plan.ranges[axis] = parse_axis_range(range.substr(eq + 1), "--range " + axis);
    }
    options.plan.full_grid = args->full_grid;
    if (!args->region.empty()) options.camera.foreground = parse_region(args->region);
    if (args->border == "black") {
      options.camera.border = BorderFill::kBlack;
    } else if (args->border != "replicate") {
      throw Error("--border: expected replicate or black, got '" + args->border + "'");
    }
    options.name = args->name;
    options.force = args->force;
    options.threads = args->threads;
    options.show_progress = true;
    const MakeVariationsSummary summary = make_variations(options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s: %zu images (%s) in %.1f s\n", summary.out.c_str(), summary.images, args->naming.c_str(), seconds);
    std::printf("place A: %s (ref %zu), place B: %s (ref %zu), %dx%d\n", summary.image_a.c_str(), summary.place_a,
                summary.image_b.c_str(), summary.place_b, summary.width, summary.height);
    std::printf("parameters of every image: %s\n", (summary.out / "variations.csv").c_str());
    return 0;
  });
}

}  // namespace vprbench::cli
