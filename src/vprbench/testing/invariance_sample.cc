#include "vprbench/testing/invariance_sample.h"

#include <algorithm>
#include <cmath>

namespace vprbench::testing {

namespace {

using results::InvarianceAxisResult;
using results::InvariancePoint;
using results::InvarianceRun;

// Curves same_i = 1 - fall * i and different_i = 0.2 + 0.01 * i; the raw scores are scale times those.
InvarianceAxisResult axis(const std::string& name, const std::string& unit, const std::vector<double>& values,
                          double fall, double scale) {
  InvarianceAxisResult a;
  a.axis = name;
  a.unit = unit;
  double top_different = 0;
  for (std::size_t i = 0; i < values.size(); ++i) top_different = std::max(top_different, 0.2 + 0.01 * double(i));
  for (std::size_t i = 0; i < values.size(); ++i) {
    InvariancePoint p;
    p.value = values[i];
    p.label = name + "_" + std::to_string(i);
    p.same_image = "A/" + p.label + ".png";
    p.different_image = "B/" + p.label + ".png";
    p.same = 1 - fall * double(i);
    p.different = 0.2 + 0.01 * double(i);
    p.same_raw = p.same * scale;
    p.different_raw = p.different * scale;
    p.margin = p.same - top_different;
    a.points.push_back(p);
    a.area_between += p.same - p.different;
    if (!a.limit && p.margin <= 0) a.limit = i;
  }
  return a;
}

}  // namespace

results::InvarianceDocument sample_invariance_document() {
  results::InvarianceDocument d;
  d.vprbench_version = "0.1.0";
  d.created_utc = "2026-12-16T06:00:00Z";
  d.command = "vprbench invariance --dataset a --dataset \"b, c\" --technique hog --technique cohog --out o";
  d.protocol = "vprbench";
  d.machine = {{"hostname", "bench"}, {"cores", 2}};
  d.complete = true;
  d.sets = {{"corridor-variations", "/data/corridor-variations", "layout.json", "A/keyframe.png", 39, 1},
            {"multilane, \"quoted\"", "/data/multilane", "qut-multilane", "Place1/0.jpg", 30, 0}};

  for (const auto& set : d.sets) {
    for (const std::string technique : {"HOG", "CoHOG"}) {
      InvarianceRun run;
      run.set = set.name;
      run.technique = {technique, technique == "HOG" ? "hog:size=512" : "cohog:et=0.4"};
      run.self_score = technique == "HOG" ? 1 : 0.8125;
      const double scale = run.self_score;
      if (set.layout == "layout.json") {
        // yaw falls fast enough to cross (a limit); exposure never does; noise has negative values.
        run.axes.push_back(axis("yaw", "deg", {0, 2.5, 5, 7.5, 10, 12.5, 15, 17.5, 20, 22.5}, 0.1, scale));
        run.axes.push_back(axis("exposure", "EV", {0, -1, 1, -2, 2}, 0.05, scale));
        run.axes.push_back(axis("noise", "dB", {40, 30, 20, 10}, 0.2, scale));
      } else {
        std::vector<double> positions;
        for (int i = 0; i < 15; ++i) positions.push_back(i);
        run.axes.push_back(axis("viewpoint", "position", positions, 0.06, scale));
      }
      for (auto& a : run.axes) a.shoelace = technique == "HOG" ? std::optional<double>(0.0) : std::nullopt;
      run.timing.encode_s_per_image = technique == "HOG" ? 0.0071 : 0.0603;
      run.timing.match_s_per_pair = 7.3e-5;
      run.timing.decode_s_per_image = std::nullopt;
      run.timing.model_load_s = std::nullopt;
      run.timing.encode_wall_s = 0.5;
      run.timing.source = "measured";
      run.notes = {"1 image missing: B/yaw_03.png (scored 0)", "a note, with \"quotes\" and ünïcode"};
      d.runs.push_back(std::move(run));
    }
  }
  // A missing image scores 0; a NaN raw score (a technique that produced one) stays NaN on both scales.
  auto& yaw = d.runs[0].axes[0];
  yaw.points[3].different_missing = true;
  yaw.points[3].different = yaw.points[3].different_raw = 0;
  yaw.missing_images = 1;
  yaw.points[5].same_raw = std::nan("");
  yaw.points[5].same = std::nan("");
  yaw.points[5].margin = std::nan("");
  yaw.area_between = std::nan("");
  yaw.points[6].label = "label, with comma";
  yaw.points[7].label = "";
  yaw.points[8].label = "two\nlines";
  d.runs[1].axes[0].shoelace = 3.25;
  return d;
}

}  // namespace vprbench::testing
