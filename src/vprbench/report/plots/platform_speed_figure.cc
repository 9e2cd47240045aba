#include "vprbench/report/plots/platform_speed_figure.h"

#include <algorithm>
#include <cmath>
#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"
#include "vprbench/report/plots/palette.h"

namespace vprbench::report::plots {

void PlatformSpeedOptions::check() const {
  if (!std::isfinite(frames_per_metre) || frames_per_metre <= 0)
    throw Error("report option K (frames per metre): must be a positive number, got " + number_text(frames_per_metre));
  if (map_sizes.empty()) throw Error("report option Z (map sizes): give at least one map size");
  for (const double z : map_sizes)
    if (!std::isfinite(z) || z < 1)
      throw Error("report option Z (map sizes): each must be >= 1, got " + number_text(z));
  if (!std::isfinite(max_speed_mps) || max_speed_mps <= 0)
    throw Error("report option max speed: must be a positive number of m/s, got " + number_text(max_speed_mps));
}

double retrieval_fps(double encode_s, double match_s_per_pair, double map_size) {
  return 1.0 / (encode_s + match_s_per_pair * map_size);
}

double max_supported_speed(double fps, double frames_per_metre) { return fps / frames_per_metre; }

namespace {

// The measured t_R of this run's technique at map size z, when timing.json has it in range.
std::optional<double> platform_measured_s(const results::TimingDocument* measured, const results::RunRecord& run,
                                          double z) {
  if (!measured) return std::nullopt;
  const results::TimingRun* timed = measured->find(run.technique.name, run.technique.spec);
  if (!timed) return std::nullopt;
  const auto t = results::measured_retrieval_s(*timed, z);
  if (!t || !(*t > 0)) return std::nullopt;
  return t;
}

}  // namespace

std::string platform_speed_measured_text(const results::ResultsDocument& data, const std::string& dataset,
                                         const PlatformSpeedOptions& options, const results::TimingDocument* measured) {
  std::string text;
  for (const results::RunRecord* run : data.runs_of(dataset)) {
    std::string sizes;
    for (const double z : options.map_sizes)
      if (platform_measured_s(measured, *run, z)) sizes.append(sizes.empty() ? "" : ", ").append(number_text(z));
    if (sizes.empty()) continue;
    text.append(text.empty() ? "" : "; ").append(run->technique.name).append(" at Z = ").append(sizes);
  }
  return text;
}

std::optional<Figure> platform_speed_figure(const results::ResultsDocument& data, const std::string& dataset,
                                            const PlatformSpeedOptions& options,
                                            const results::TimingDocument* measured) {
  options.check();
  const auto runs = data.runs_of(dataset);
  const auto timed = [](const results::RunRecord* r) {
    return r->timing.encode_s_per_image && r->timing.match_s_per_pair &&
           *r->timing.encode_s_per_image + *r->timing.match_s_per_pair > 0;
  };
  if (std::none_of(runs.begin(), runs.end(), timed)) return std::nullopt;
  const auto all = data.techniques();

  Figure fig;
  fig.title =
      dataset + ": retrieval rate vs platform speed (K = " + number_text(options.frames_per_metre) + " frames/m)";
  fig.columns = options.map_sizes.size() == 1 ? 1 : options.map_sizes.size() <= 4 ? 2 : 3;
  const int rows = static_cast<int>((options.map_sizes.size() + fig.columns - 1) / fig.columns);
  fig.width_px = fig.columns == 1 ? 1200 : 1500;
  fig.height_px = 120 + rows * 400;

  // FPS_req = K V: a straight line from the origin; sampled densely because the y axis is logarithmic.
  Series required{"FPS_req = K V (required)", {}, {}, kBlack, LineStyle::kDashed};
  for (int i = 1; i <= 200; ++i) {
    const double v = options.max_speed_mps * i / 200.0;
    required.x.push_back(v);
    required.y.push_back(options.frames_per_metre * v);
  }
  for (const double z : options.map_sizes) {
    Panel panel;
    panel.title = "Map size Z = " + number_text(z) + (z == 1 ? " image" : " images");
    int measured_lines = 0;
    panel.x = {"Platform speed V (m/s)", 0.0, options.max_speed_mps, false};
    panel.y = {"Frames per second", std::nullopt, std::nullopt, true};
    for (const results::RunRecord* run : runs) {
      const int colour = static_cast<int>(std::find(all.begin(), all.end(), run->technique.name) - all.begin());
      if (!timed(run)) {
        panel.series.push_back({run->technique.name + " (no timing)", {}, {}, colour});
        continue;
      }
      const auto t_r = platform_measured_s(measured, *run, z);
      const double fps =
          t_r ? 1.0 / *t_r : retrieval_fps(*run->timing.encode_s_per_image, *run->timing.match_s_per_pair, z);
      if (t_r) ++measured_lines;
      panel.series.push_back({run->technique.name, {0.0, options.max_speed_mps}, {fps, fps}, colour});
    }
    // Short, so that three panels a row keep their titles apart; the caption names the measured lines.
    if (measured_lines) panel.title.append(" (").append(std::to_string(measured_lines)).append(" measured)");
    panel.series.push_back(required);
    fig.panels.push_back(std::move(panel));
  }
  // One y range for all panels, so the panels compare at a glance as Z grows.
  double lo = options.frames_per_metre * options.max_speed_mps, hi = lo;
  for (const auto& panel : fig.panels)
    for (const auto& s : panel.series)
      for (const double y : s.y)
        if (y > 0) {
          lo = std::min(lo, y);
          hi = std::max(hi, y);
        }
  for (auto& panel : fig.panels) {
    panel.y.min = lo / 1.5;
    panel.y.max = hi * 1.5;
  }
  return fig;
}

}  // namespace vprbench::report::plots
