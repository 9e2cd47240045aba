#pragma once
// Retrieval rate vs platform speed (VPR-Bench paper, "Retrieval Time vs Platform Speed"): a technique that
// encodes a query in t_e seconds and matches one pair in t_m seconds retrieves at FPS_VPR = 1 / (t_e + t_m Z)
// frames per second on a map of Z images; a platform moving at V m/s that needs K frames per metre needs
// FPS_req = K V. The technique keeps up at the speeds where FPS_VPR >= FPS_req.
#include <optional>
#include <string>
#include <vector>

#include "vprbench/report/plots/chart.h"
#include "vprbench/results/run_record.h"
#include "vprbench/results/timing_record.h"

namespace vprbench::report::plots {

struct PlatformSpeedOptions {
  double frames_per_metre = 0.5;                               // K
  std::vector<double> map_sizes{1, 10, 100, 500, 1000, 5000};  // Z, one panel each
  double max_speed_mps = 95;                                   // V runs over 0..max
  void check() const;                                          // throws vprbench::Error naming the bad option
};

double retrieval_fps(double encode_s, double match_s_per_pair, double map_size);
// The highest speed (m/s) at which FPS_VPR >= K V, i.e. FPS_VPR / K.
double max_supported_speed(double retrieval_fps, double frames_per_metre);

// One panel per map size; empty when no run of the dataset has both timings. With `measured` (OUTDIR/timing.json,
// `vprbench timing`), a technique it holds (matched by name, else spec) gets FPS_VPR = 1 / t_R(Z) from the measured
// curve wherever Z lies within its measured map sizes (interpolated log-log, results::measured_retrieval_s); every
// other line is the model. Each panel's title says how many of its lines are measured.
std::optional<Figure> platform_speed_figure(const results::ResultsDocument& data, const std::string& dataset,
                                            const PlatformSpeedOptions& options,
                                            const results::TimingDocument* measured = nullptr);

// For the caption: which lines of that figure are measured ("hog at Z = 1000, 5000; ...") or empty when none is.
std::string platform_speed_measured_text(const results::ResultsDocument& data, const std::string& dataset,
                                         const PlatformSpeedOptions& options, const results::TimingDocument* measured);

}  // namespace vprbench::report::plots
