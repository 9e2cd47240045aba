#include "vprbench/report/html_report.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>

#include "vprbench/core/error.h"
#include "vprbench/core/file_names.h"
#include "vprbench/core/number_text.h"
#include "vprbench/core/phase_log.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/report/analysis_sections.h"
#include "vprbench/report/comparison_matrix.h"
#include "vprbench/report/exemplar_matches.h"
#include "vprbench/report/html_text.h"
#include "vprbench/report/incomplete_banner.h"
#include "vprbench/report/invariance_section.h"
#include "vprbench/report/leaderboard.h"
#include "vprbench/report/plots/curve_figures.h"
#include "vprbench/report/plots/platform_speed_figure.h"
#include "vprbench/report/provenance_table.h"
#include "vprbench/results/invariance_json.h"
#include "vprbench/results/metric_table.h"
#include "vprbench/results/results_json.h"
#include "vprbench/results/timing_json.h"

namespace vprbench {

using report::html_escape;

namespace {

constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 24px auto; max-width: 1260px; color: #222;
       line-height: 1.4; padding: 0 16px; }
h1 { font-size: 26px; margin-bottom: 4px; }
h2 { font-size: 21px; border-bottom: 2px solid #ddd; padding-bottom: 4px; margin-top: 36px; }
h3 { font-size: 18px; margin-top: 28px; }
.meta { color: #555; margin-top: 0; }
nav a { margin-right: 14px; }
table { border-collapse: collapse; margin: 10px 0 22px; font-size: 14px; }
caption { text-align: left; font-weight: bold; font-size: 15px; padding: 4px 0; }
p.tabletitle { font-weight: bold; font-size: 15px; margin-bottom: 0; }
caption .note, p.tabletitle .note { font-weight: normal; color: #666; font-size: 13px; margin-left: 8px; }
th, td { border: 1px solid #ccc; padding: 4px 8px; }
thead th { background: #f0f0f0; }
tbody th { text-align: left; background: #fafafa; font-weight: normal; }
/* A table wider than the page (800 px: none; 600 px: the leaderboards, datasets and runs) scrolls inside its own
   box, never the whole page. */
.tablebox { overflow-x: auto; margin: 10px 0 22px; }
.tablebox table { margin: 0; }
table.metrics { width: 100%; }
table.leaderboard td { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.leaderboard thead th { vertical-align: bottom; font-size: 13px; line-height: 1.25; }
table.leaderboard thead th .sub { font-weight: normal; color: #555; font-size: 12px; }
table.leaderboard thead th .dir { color: #2a7a2a; font-weight: bold; }
table.leaderboard tbody th { white-space: nowrap; }
/* Chromium breaks at a <wbr> even in nowrap text; a hidden one offers no break. */
table.leaderboard thead th .name, .nobr { white-space: nowrap; }
table.leaderboard thead th .name wbr { display: none; }
/* The technique names stay in view while a narrow page scrolls the table sideways. */
table.leaderboard th:first-child { position: sticky; left: 0; z-index: 1; }
table.leaderboard thead th:first-child { background: #f0f0f0; }
td.best { background: #e3f2e3; }
/* A best value not significantly better than the runner-up: shaded, not bold. */
td.best-ns { background: #f1f8f1; }
span.ci { color: #666; font-size: 11.5px; }
table.matrix td { text-align: center; font-variant-numeric: tabular-nums; white-space: nowrap; font-size: 13px; }
table.matrix td.diag { background: #f4f4f4; }
table.matrix td.sig-better { background: #dff0df; }
table.matrix td.sig-worse { background: #f8e1e1; }
table.matrix span.p { color: #444; font-size: 11.5px; }
td.missing { color: #999; text-align: center; cursor: help; }
table.info td { vertical-align: top; }
td.mono, span.mono { font-family: "DejaVu Sans Mono", monospace; font-size: 12px; word-break: break-all; }
figure { margin: 12px 0 26px; }
figure img { max-width: 100%; height: auto; border: 1px solid #e4e4e4; }
figcaption { color: #444; font-size: 14px; margin-top: 4px; }
.notes { color: #7a4b00; }
dl.legend { font-size: 13px; color: #444; margin: -10px 0 22px; }
dl.legend dt { display: inline; font-weight: bold; }
dl.legend dt::after { content: ":"; }
dl.legend dd { display: inline; margin: 0 0 0 4px; }
dl.legend dd::after { content: ""; display: block; }
/* A narrow window (800 px) keeps a whole leaderboard in view: smaller type, tighter cells, column heads that
   break (where leaderboard.cc allows). */
@media (max-width: 1100px) {
  table.leaderboard thead th .name { white-space: normal; }
  table.leaderboard thead th .name wbr { display: inline; }
  body { padding: 0 8px; }
  table.metrics { font-size: 13px; }
  table.metrics th, table.metrics td { padding: 3px 4px; }
  table.metrics thead th { font-size: 11.5px; }
  table.metrics thead th .sub { font-size: 10.5px; }
}
.banner { border: 2px solid #d08a00; background: #fff4dd; padding: 10px 14px; margin: 14px 0; }
/* The invariance leaderboard: an axis head over its columns, a footnote right under the table. */
table.invariance thead th.axis { text-align: center; font-size: 14px; }
table.invariance thead th { text-align: center; }
table.invariance td { text-align: center; }
p.footnote { font-size: 13px; color: #444; margin: -14px 0 22px; max-width: 1000px; }
)";

std::string figure_html(const std::filesystem::path& png, const std::string& alt, const std::string& caption) {
  return report::inline_png_figure_html(png, alt, caption);
}

std::string provenance_html(const results::ResultsDocument& data) {
  std::string h = report::provenance_table_html(
      {"results", data.vprbench_version, data.created_utc, data.protocol, data.command, data.machine});
  h += "<div class=\"tablebox\">\n";
  h +=
      "<table class=\"info\"><caption>Datasets</caption>\n<thead><tr><th>Dataset</th><th>Path</th><th>Queries</th>"
      "<th>References</th><th>True negatives</th><th>Ground truth</th><th>GT refs dropped</th></tr></thead>\n<tbody>\n";
  for (const auto& name : data.datasets()) {
    const results::DatasetFacts& d = data.runs_of(name).front()->dataset;
    h += "<tr><th>" + html_escape(name) + "</th><td class=\"mono\">" + html_escape(d.path) + "</td><td>" +
         std::to_string(d.queries) + "</td><td>" + std::to_string(d.refs) + "</td><td>" +
         std::to_string(d.true_negatives) + "</td><td class=\"mono\">" + html_escape(d.ground_truth_file) +
         "</td><td>" + std::to_string(d.ground_truth_dropped_refs) + "</td></tr>\n";
  }
  h += "</tbody></table></div>\n";

  h += "<div class=\"tablebox\">\n";
  h += "<table class=\"info\"><caption>Runs</caption>\n<thead><tr><th>Dataset</th><th>Technique</th><th>Spec</th>"
       "<th>Protocol</th><th>Timing source</th><th>Descriptor</th><th>Notes</th></tr></thead>\n<tbody>\n";
  for (const auto& r : data.runs) {
    std::string descriptor = "unknown";
    if (r.descriptor && r.descriptor->dims)
      descriptor = number_text(static_cast<double>(r.descriptor->dims)) + " × " +
                   (r.descriptor->dtype.empty() ? "?" : r.descriptor->dtype);
    std::string notes;
    for (const auto& n : r.notes) notes += html_escape(n) + "<br>";
    h += "<tr><td>" + html_escape(r.dataset.name) + "</td><td>" + html_escape(r.technique.name) +
         "</td><td class=\"mono\">" + html_escape(r.technique.spec) + "</td><td>" + html_escape(r.protocol) +
         "</td><td>" + html_escape(r.timing.source.empty() ? "—" : r.timing.source) + "</td><td>" +
         html_escape(descriptor) + "</td><td>" + notes + "</td></tr>\n";
  }
  h += "</tbody></table></div>\n";
  return h;
}

// Beside the platform-speed figure: the speed up to which each technique keeps up, FPS_VPR / K, per map size
// (lines of techniques with equal timings overlap in the figure; the numbers do not).
std::string max_speed_table_html(const results::ResultsDocument& data, const std::string& dataset,
                                 const ReportOptions& options) {
  std::string h =
      "<p class=\"tabletitle\">Highest platform speed each technique keeps up with (m/s): FPS_VPR / K "
      "<span class=\"note\">K = " +
      html_escape(number_text(options.frames_per_metre)) +
      " frames per metre; speeds beyond the figure's range are listed too.</span></p>\n"
      "<div class=\"tablebox\"><table class=\"leaderboard speeds\">\n<thead><tr><th>Technique</th>";
  for (const double z : options.map_sizes) h += "<th>Z = " + html_escape(number_text(z)) + "</th>";
  h += "</tr></thead>\n<tbody>\n";
  for (const results::RunRecord* run : data.runs_of(dataset)) {
    h += "<tr><th>" + html_escape(run->technique.name) + "</th>";
    const MetricValue encode = results::metric_column(results::MetricId::kEncodeTime).get(*run);
    const MetricValue match = results::metric_column(results::MetricId::kMatchTime).get(*run);
    for (const double z : options.map_sizes) {
      if (!encode.value || !match.value) {
        h += "<td class=\"missing\" title=\"" +
             html_escape(encode.value ? match.undefined_reason : encode.undefined_reason) + "\">—</td>";
        continue;
      }
      const double fps = report::plots::retrieval_fps(*encode.value, *match.value, z);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3g", report::plots::max_supported_speed(fps, options.frames_per_metre));
      h += std::string("<td>") + buf + "</td>";
    }
    h += "</tr>\n";
  }
  return h + "</tbody></table></div>\n";
}

}  // namespace

void ReportOptions::check() const {
  report::plots::PlatformSpeedOptions{frames_per_metre, map_sizes, max_speed_mps}.check();
  if (exemplar_count < 0)
    throw Error("report option exemplar count: must be >= 0, got " + std::to_string(exemplar_count));
}

namespace {

// The evaluation's parts of the page, drawn from results.json.
struct EvaluationParts {
  std::string meta, banner, nav, body, provenance;
};

EvaluationParts evaluation_parts(const results::ResultsDocument& data, const std::filesystem::path& outdir,
                                 const ReportOptions& options, ReportOutput& out) {
  const std::filesystem::path figures = outdir / "figures";
  const report::plots::PlatformSpeedOptions speed{options.frames_per_metre, options.map_sizes, options.max_speed_mps};
  const auto datasets = data.datasets();
  const auto techniques = data.techniques();
  EvaluationParts parts;
  parts.meta = std::to_string(datasets.size()) + " dataset(s) × " + std::to_string(techniques.size()) +
               " technique(s), protocol <b>" + html_escape(data.protocol) + "</b>, created " +
               html_escape(data.created_utc) + " by vprbench " + html_escape(data.vprbench_version);
  parts.banner = report::incomplete_banner_html(data);
  parts.nav = "<a href=\"#leaderboards\">Leaderboards</a>";
  // File-name-safe stems double as anchor ids (a dataset name may hold spaces).
  UniqueFileNames used_slugs;
  std::vector<std::string> slugs;
  for (const auto& d : datasets) slugs.push_back(used_slugs.claim(d));
  for (std::size_t i = 0; i < datasets.size(); ++i)
    parts.nav += "<a href=\"#ds-" + slugs[i] + "\">Figures: " + html_escape(datasets[i]) + "</a>";

  std::string& body = parts.body;
  body +=
      "<h2 id=\"leaderboards\">Leaderboards</h2>\n<p>One table per dataset, techniques as rows, metrics as "
      "columns; the best value of each column is <b>bold</b> on green (↑ highest is best, ↓ lowest is best; "
      "ties all bold). “—” marks a value that is undefined or was not measured; hover over it for the reason, "
      "over a column's head for what it measures.";
  if (data.statistics)
    body += " Under each value, its " + std::to_string(std::lround(data.statistics->confidence * 100)) +
            "% bootstrap interval over queries; a single best value is bold only where it is "
            "significantly better than the runner-up (paired bootstrap p &lt; 0.05), and only shaded otherwise "
            "(see <a href=\"#paired-tests\">Paired tests</a>).";
  body += "</p>\n";
  for (std::size_t i = 0; i < datasets.size(); ++i)
    body += report::leaderboard_html(report::build_leaderboard(data, datasets[i]), "lb-" + slugs[i]);
  body += report::leaderboard_legend_html();
  if (data.statistics) {
    parts.nav += "<a href=\"#paired-tests\">Paired tests</a>";
    body += "<h2 id=\"paired-tests\">Paired tests</h2>\n" + report::comparison_explanation_html(*data.statistics);
    for (std::size_t i = 0; i < datasets.size(); ++i)
      body += report::comparison_matrices_html(data, datasets[i], "pairs-" + slugs[i]);
  }

  body += "<h2 id=\"figures\">Figures</h2>\n";
  double render_s = 0;  // drawing and writing the figures' PNG and SVG files, for VPRBENCH_PHASES
  // PNG files still being deflated while the next figures are drawn, and where each goes in the page once done
  // (the page inlines them): its offset in `body`, filled in after the last one is written.
  struct PlacedFigure {
    report::plots::PendingFigure png;
    std::size_t at;
    std::string path, alt, caption;
  };
  std::vector<PlacedFigure> pending;
  for (std::size_t di = 0; di < datasets.size(); ++di) {
    const std::string& dataset = datasets[di];
    const std::string& slug = slugs[di];
    body += "<h3 id=\"ds-" + slug + "\">" + html_escape(dataset) + "</h3>\n";
    // The exemplar grid (image decoding, drawing and its PNG) is made on its own thread while PLplot draws the
    // figures on this one (PLplot is one figure at a time, process-wide); it goes in the page after them.
    const bool want_exemplars = options.exemplars && (options.exemplar_count > 0 || !options.exemplar_queries.empty());
    const auto exemplar_png = figures / (slug + "_exemplars.png");
    std::future<report::ExemplarResult> exemplars;
    if (want_exemplars)
      exemplars = std::async(std::launch::async, [&data, &dataset, &outdir, &options, exemplar_png] {
        const auto exemplars0 = std::chrono::steady_clock::now();
        auto result =
            report::write_exemplar_grid(data, dataset, outdir, exemplar_png,
                                        report::ExemplarOptions{options.exemplar_queries, options.exemplar_count, 120});
        log_phase("report exemplar grid " + dataset + " (beside the figures)",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - exemplars0).count());
        return result;
      });
    const auto emit = [&](const report::plots::Figure& fig, const std::string& name, const std::string& caption) {
      const auto stem = figures / (slug + "_" + name);
      const auto render0 = std::chrono::steady_clock::now();
      PlacedFigure placed{report::plots::render_figure_async(fig, stem), body.size(), stem.string() + ".png", fig.title,
                          caption + " (SVG: figures/" + html_escape(stem.filename().string()) + ".svg)"};
      render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - render0).count();
      out.figures.push_back(stem.string() + ".png");
      out.figures.push_back(stem.string() + ".svg");
      pending.push_back(std::move(placed));
    };
    const auto skipped = [&](const std::string& what, const std::string& why) {
      out.notes.push_back(dataset + ": " + what + " not drawn: " + why);
      body += "<p class=\"notes\">" + html_escape(what) + " not drawn: " + html_escape(why) + ".</p>\n";
    };
    emit(report::plots::pr_figure(data, dataset), "pr",
         "Precision-recall curves; the legend gives each technique's AUC-PR.");
    emit(report::plots::recall_at_n_figure(data, dataset), results::recall_at_n_key(),  // named after its metric
         "RecallRate@N: the fraction of queries with a correct match among the N best-scoring references.");
    if (const auto roc = report::plots::roc_figure(data, dataset))
      emit(*roc, "roc", "ROC curves; the legend gives each technique's AUC-ROC.");
    else
      skipped("ROC curves", "no run has a ROC curve (no true negatives to rank against)");
    if (const auto tp = report::plots::tp_gap_figure(data, dataset))
      emit(*tp, "tp_gaps",
           "True-positive trajectory distribution: how many correct queries follow the previous correct query "
           "after a given number of frames (ideally all at distance 1).");
    else
      skipped("True-positive trajectory distribution", "no run has a true-positive gap histogram");
    // OUTDIR/timing.json (`vprbench timing`), when there, replaces the model by the measured t_R(Z) in range.
    const auto timing = std::filesystem::exists(outdir / "timing.json")
                            ? std::optional(results::read_timing_json(outdir / "timing.json"))
                            : std::nullopt;
    const auto* measured = timing ? &*timing : nullptr;
    if (const auto fps = report::plots::platform_speed_figure(data, dataset, speed, measured)) {
      const std::string which = report::plots::platform_speed_measured_text(data, dataset, speed, measured);
      emit(*fps, "platform_speed",
           "Retrieval rate FPS_VPR = 1 / (t_e + t_m Z) of each technique (solid lines) for map sizes Z, against "
           "the rate FPS_req = K V a platform moving at V m/s needs (dashed), K = " +
               html_escape(number_text(options.frames_per_metre)) +
               " frames per metre. A technique keeps up at the speeds where its line is above the dashed one." +
               (which.empty() ? std::string()
                              : " Measured, FPS_VPR = 1 / t_R(Z) from timing.json (interpolated log-log between "
                                "measured map sizes, on " +
                                    html_escape(timing->machine.cpu_model) + "): " + html_escape(which) +
                                    "; every other line is the model."));
      body += max_speed_table_html(data, dataset, options);
    } else {
      skipped("Retrieval rate vs platform speed", "no run has both t_e and t_m");
    }
    if (want_exemplars) {
      const report::ExemplarResult ex = exemplars.get();
      if (ex.png) {
        out.figures.push_back(*ex.png);
        body += figure_html(*ex.png, dataset + ": exemplar matches",
                            "Exemplar matches: each row is a query, then the reference each technique retrieved "
                            "(<span style=\"color:#28aa28\"><b>green</b></span> = correct, "
                            "<span style=\"color:#dc2828\"><b>red</b></span> = wrong), then a ground-truth reference.");
        if (!ex.note.empty()) body += "<p class=\"notes\">" + html_escape(ex.note) + "</p>\n";
      } else {
        skipped("Exemplar matches", ex.note);
      }
    }
  }
  const auto wait0 = std::chrono::steady_clock::now();
  for (auto& figure : pending) figure.png.wait();
  render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - wait0).count();
  std::size_t inserted = 0;  // the earlier figures' HTML moves the later offsets on
  for (const auto& figure : pending) {
    const std::string html = figure_html(figure.path, figure.alt, figure.caption);
    body.insert(figure.at + inserted, html);
    inserted += html.size();
  }
  log_phase("report figures (PNG + SVG, all datasets)", render_s);
  parts.provenance = provenance_html(data);
  return parts;
}

}  // namespace

ReportOutput write_report(const ReportSources& sources, const std::filesystem::path& outdir,
                          const ReportOptions& options) {
  options.check();
  const auto analysis_sources = report::present_analysis_sections(outdir);
  if (!sources.results && !sources.invariance && analysis_sources.empty())
    throw Error(outdir.string() + ": nothing to report (neither results.json nor invariance.json)");
  ReportOutput out;
  out.html = outdir / "report.html";
  std::optional<EvaluationParts> eval;
  if (sources.results) eval = evaluation_parts(*sources.results, outdir, options, out);
  std::optional<report::InvarianceSection> inv;
  if (sources.invariance) {
    inv = report::build_invariance_section(*sources.invariance, outdir);
    out.figures.insert(out.figures.end(), inv->figures.begin(), inv->figures.end());
  }
  std::vector<std::pair<const report::AnalysisSectionSource*, report::PageSection>> analyses;
  for (const auto* source : analysis_sources) {
    analyses.emplace_back(source, source->build(outdir));
    const auto& figures = analyses.back().second.figures;
    out.figures.insert(out.figures.end(), figures.begin(), figures.end());
  }

  std::string body = eval  ? "<h1>VPR evaluation report</h1>\n"
                     : inv ? "<h1>VPR invariance report</h1>\n"
                           : "<h1>VPR analysis report</h1>\n";
  if (eval) body += "<p class=\"meta\">" + eval->meta + "</p>\n";
  if (inv) body += "<p class=\"meta\">" + inv->meta_html + "</p>\n";
  for (const auto& [source, part] : analyses)
    if (!part.meta_html.empty()) body += "<p class=\"meta\">" + part.meta_html + "</p>\n";
  if (eval) body += eval->banner;
  if (inv) body += inv->banner_html;
  for (const auto& [source, part] : analyses) body += part.banner_html;
  body += "<nav>";
  if (eval) body += eval->nav;
  if (inv) body += inv->nav_html;
  for (const auto& [source, part] : analyses) body += part.nav_html;
  body += "<a href=\"#provenance\">How these results were made</a></nav>\n";
  if (eval) body += eval->body;
  if (inv) body += inv->body_html;
  for (const auto& [source, part] : analyses) body += part.body_html;
  body += "<h2 id=\"provenance\">How these results were made</h2>\n";
  // With more than one document, each part says which file it describes.
  const bool several = (eval ? 1 : 0) + (inv ? 1 : 0) + analyses.size() > 1;
  if (several && eval) body += "<h3 id=\"provenance-evaluation\">Evaluation (results.json)</h3>\n";
  if (eval) body += eval->provenance;
  if (several && inv) body += "<h3 id=\"provenance-invariance\">Invariance analysis (invariance.json)</h3>\n";
  if (inv) body += inv->provenance_html;
  for (const auto& [source, part] : analyses) {
    if (part.provenance_html.empty()) continue;
    if (several) body += "<h3>" + html_escape(source->title) + " (" + html_escape(source->file) + ")</h3>\n";
    body += part.provenance_html;
  }

  const std::string protocol = eval ? sources.results->protocol : inv ? sources.invariance->protocol : "analysis";
  const std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>vprbench "
      "report: " +
      html_escape(protocol) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n" + body +
      "</body>\n</html>\n";
  write_file_atomically(out.html, html);
  return out;
}

ReportOutput write_report_files(const std::filesystem::path& outdir, const ReportOptions& options) {
  options.check();
  const std::filesystem::path results_json = outdir / "results.json", invariance_json = outdir / "invariance.json";
  ReportSources sources;
  if (std::filesystem::exists(results_json)) sources.results = results::read_results_json(results_json);
  if (std::filesystem::exists(invariance_json)) sources.invariance = results::read_invariance_json(invariance_json);
  if (!sources.results && !sources.invariance && report::present_analysis_sections(outdir).empty())
    throw Error(results_json.string() + ": not found, nor " + invariance_json.string() +
                " nor any meta-analysis (gt_sweep.json, sweep.json, timing.json): nothing to report");
  return write_report(sources, outdir, options);
}

}  // namespace vprbench
