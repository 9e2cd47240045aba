#include "vprbench/report/timing_section.h"

#include <algorithm>

#include "vprbench/core/number_text.h"
#include "vprbench/report/html_text.h"
#include "vprbench/report/plots/chart.h"
#include "vprbench/report/plots/palette.h"
#include "vprbench/report/provenance_table.h"
#include "vprbench/results/timing_json.h"

namespace vprbench::report {

namespace {

// Seconds for a table cell, in the unit that keeps three or four significant digits.
std::string timing_seconds_text(double s) {
  if (!(s >= 0)) return "—";
  if (s >= 1) return fixed_text(s, 3) + " s";
  if (s >= 1e-3) return fixed_text(s * 1e3, 3) + " ms";
  return fixed_text(s * 1e6, 2) + " µs";
}

plots::Figure timing_figure(const results::TimingDocument& doc) {
  plots::Figure fig;
  fig.title = "Retrieval time t_R(Z): measured (points) and model t_e + Z t_m (dashed)";
  fig.width_px = 1200;
  fig.height_px = 760;
  plots::Panel panel;
  panel.x = {"Map size Z (references)", std::nullopt, std::nullopt, true};
  panel.y = {"Time to retrieve one query (s)", std::nullopt, std::nullopt, true};
  for (std::size_t i = 0; i < doc.runs.size(); ++i) {
    const auto& run = doc.runs[i];
    plots::Series measured{run.technique, {}, {}, static_cast<int>(i)};
    measured.markers = true;
    plots::Series model{"model", {}, {}, static_cast<int>(i), plots::LineStyle::kDashed};
    for (const auto& p : run.points) {
      measured.x.push_back(static_cast<double>(p.z));
      measured.y.push_back(p.median_s);
      model.x.push_back(static_cast<double>(p.z));
      model.y.push_back(p.model_s);
    }
    panel.series.push_back(std::move(measured));
    panel.series.push_back(std::move(model));
  }
  fig.panels.push_back(std::move(panel));
  return fig;
}

std::string timing_table_html(const results::TimingRun& run) {
  std::string h = "<div class=\"tablebox\">\n<table class=\"info\"><caption>" + html_escape(run.technique) + ": " +
                  std::to_string(run.dims) + " × " + html_escape(run.dtype) + " (" +
                  html_escape(number_text(static_cast<double>(run.descriptor_bytes))) + " B per descriptor), t_e " +
                  html_escape(run.encode_s ? timing_seconds_text(*run.encode_s) : std::string("none")) + ", t_m " +
                  html_escape(timing_seconds_text(run.match_s_per_pair)) + " per pair" +
                  (run.backend.empty() ? std::string() : ", DNN " + html_escape(run.backend)) +
                  "</caption>\n<thead><tr><th>Z</th><th>Measured t_R (median)</th><th>Min</th><th>Max</th>"
                  "<th>Repeats</th><th>Distinct refs (real)</th><th>Model t_e + Z t_m</th><th>Measured / model</th>"
                  "<th title=\"CPU time of the retrieving thread: the wall time less the time it waited to be "
                  "scheduled\">Thread CPU (median)</th></tr></thead>\n<tbody>\n";
  for (const auto& p : run.points)
    h += "<tr><td>" + std::to_string(p.z) + "</td><td>" + html_escape(timing_seconds_text(p.median_s)) + "</td><td>" +
         html_escape(timing_seconds_text(p.min_s)) + "</td><td>" + html_escape(timing_seconds_text(p.max_s)) +
         "</td><td>" + std::to_string(p.samples_s.size()) + "</td><td>" + std::to_string(p.distinct) + " (" +
         std::to_string(p.real) + ")</td><td>" + html_escape(timing_seconds_text(p.model_s)) + "</td><td>" +
         html_escape(fixed_text(p.ratio, 3)) + "</td><td>" + html_escape(timing_seconds_text(p.cpu_median_s)) +
         "</td></tr>\n";
  h += "</tbody></table></div>\n";
  for (const auto& note : run.notes) h += "<p class=\"notes\">" + html_escape(note) + "</p>\n";
  return h;
}

std::string timing_machine_html(const results::TimingMachine& m) {
  std::string h = "<div class=\"tablebox\">\n<table class=\"info\"><caption>Machine measured on</caption>\n<tbody>\n";
  const auto row = [&](const std::string& key, const std::string& value) {
    h += info_row_html(key, html_escape(value));
  };
  row("CPU", m.cpu_model);
  row("Logical cores", std::to_string(m.logical_cores));
  row("Cache", m.cache);
  row("Threads the timed retrieval used", std::to_string(m.threads_used));
  row("BLAS library", m.blas_library);
  row("BLAS core type", m.blas_core);
  row("BLAS build", m.blas_config);
  row("BLAS threads (outside the timing)", std::to_string(m.blas_threads));
  row("OpenCV", m.opencv_version);
  std::string backends;
  for (const auto& b : m.dnn_backends) backends.append(backends.empty() ? "" : ", ").append(b);
  row("OpenCV DNN backends/targets", backends.empty() ? "none listed" : backends);
  row("Load average (1, 5, 15 min) before → after", m.load_before + " → " + m.load_after);
  row("Host, OS", m.hostname + ", " + m.os);
  return h + "</tbody></table></div>\n";
}

std::string timing_backends_html(const results::TimingDocument& doc) {
  if (doc.machine.dnn_cpu_only)
    return "<p>DNN backends: this OpenCV build (" + html_escape(doc.machine.opencv_version) +
           ") is CPU-only (it offers " +
           html_escape(doc.machine.dnn_backends.empty() ? std::string("no backend list")
                                                        : doc.machine.dnn_backends[0]) +
           (doc.machine.dnn_backends.size() > 1 ? " and other CPU backends" : "") +
           "), so no technique could be timed on CUDA or OpenCL; there is no side-by-side comparison.</p>\n";
  std::string h =
      "<p>DNN backends compared: each network technique was timed on every backend/target this build "
      "offers; its runs are named technique@backend/target.</p>\n";
  return h;
}

}  // namespace

PageSection build_timing_section(const results::TimingDocument& doc, const std::filesystem::path& outdir) {
  PageSection out;
  out.meta_html = "timing.json: retrieval time of " + std::to_string(doc.runs.size()) + " technique(s) against map " +
                  "size, measured " + html_escape(doc.created_utc) + " by vprbench " +
                  html_escape(doc.vprbench_version);
  if (!doc.complete)
    out.banner_html =
        "<div class=\"banner\" id=\"incomplete-timing\">timing.json is incomplete (\"complete\": false): the "
        "measurement was stopped or is still running; the techniques shown are those finished.</div>\n";
  out.nav_html = "<a href=\"#timing\">Retrieval time</a>";
  std::string& h = out.body_html;
  h += "<h2 id=\"timing\">Retrieval time against map size, measured</h2>\n<p>" + html_escape(doc.method) + "</p>\n";
  if (!doc.runs.empty()) {
    const auto stem = outdir / "figures" / "timing_retrieval";
    const plots::Figure fig = timing_figure(doc);
    plots::render_figure(fig, stem);
    out.figures = {stem.string() + ".png", stem.string() + ".svg"};
    h += inline_png_figure_html(stem.string() + ".png", fig.title,
                                "Log-log: the measured t_R(Z) (points, the median over the repeats) and the model "
                                "t_e + Z t_m (dashed) per technique; a ratio above 1 is time the model misses "
                                "(memory traffic once the map outgrows the caches, the top-1). (SVG: "
                                "figures/timing_retrieval.svg)");
  } else {
    h += "<p class=\"notes\">No technique has been timed yet.</p>\n";
  }
  for (const auto& run : doc.runs) h += timing_table_html(run);
  h += timing_backends_html(doc);
  h += timing_machine_html(doc.machine);

  nlohmann::json machine = {{"hostname", doc.machine.hostname},
                            {"cpu", doc.machine.cpu_model},
                            {"cores", doc.machine.logical_cores},
                            {"os", doc.machine.os}};
  out.provenance_html = provenance_table_html(
      {"timing.json", doc.vprbench_version, doc.created_utc, "—", doc.command, std::move(machine)});
  out.provenance_html +=
      "<div class=\"tablebox\">\n<table class=\"info\"><caption>Timed techniques</caption>\n<thead><tr>"
      "<th>Technique</th><th>Spec</th><th>t_e measured as</th><th>t_m measured as</th><th>Descriptors streamed</th>"
      "</tr></thead>\n<tbody>\n";
  for (const auto& run : doc.runs)
    out.provenance_html += "<tr><td>" + html_escape(run.technique) + "</td><td class=\"mono\">" +
                           html_escape(run.spec) + "</td><td>" + html_escape(run.encode_method) + "</td><td>" +
                           html_escape(run.match_method) + "</td><td>" + html_escape(run.descriptors) + "</td></tr>\n";
  out.provenance_html += "</tbody></table></div>\n";
  return out;
}

PageSection build_timing_section_from(const std::filesystem::path& outdir) {
  return build_timing_section(results::read_timing_json(outdir / "timing.json"), outdir);
}

}  // namespace vprbench::report
