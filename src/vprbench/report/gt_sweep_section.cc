#include "vprbench/report/gt_sweep_section.h"

#include <algorithm>
#include <optional>

#include "vprbench/core/number_text.h"
#include "vprbench/report/html_text.h"
#include "vprbench/report/provenance_table.h"
#include "vprbench/results/gt_sweep_json.h"

namespace vprbench::report {

namespace {

using results::GtSweepDocument;
using results::GtSweepLevel;
using results::GtSweepOrientation;

constexpr const char* kGtSweepFigureStem = "gt_sweep_auc_pr";

std::string gt_sweep_orientation_title(const GtSweepOrientation& o) {
  std::string t = o.name == "swapped" ? "Swapped (references as queries)" : "Original (queries against the map)";
  t.append(": ").append(std::to_string(o.num_queries)).append(" queries × ").append(std::to_string(o.num_refs));
  return t.append(" refs");
}

std::string gt_sweep_level_header(const GtSweepLevel& level) {
  return level.tolerance ? std::string("k = ").append(level.tolerance_text()) : std::string("given");
}

// What the section did, with the ground-truth construction of the document's centre.
std::string gt_sweep_explanation(const GtSweepDocument& d) {
  std::string h = "<p>Each technique was evaluated once on <b>" + html_escape(d.dataset_name) +
                  "</b>; its score matrix was then measured again against a ground truth built for every tolerance "
                  "k (frames), with the same ranking and metrics as an evaluation. ";
  if (d.centre == "diagonal")
    h += "With the centre <b>diagonal</b>, query q's ground truth is the references r with |r − q| ≤ k (the "
         "traversals are frame-aligned); ";
  else
    h += "With the centre <b>given</b>, every set of the dataset's own ground truth is widened by ±k frames "
         "(clipped to the map; a true negative stays one), so k = 0 is the given ground truth; ";
  h += "the column “given” is the dataset's own ground truth, the reference of every comparison.";
  if (d.swap)
    h += " The swapped orientation uses the references as queries and the queries as the map: the scores "
         "transposed and the ground truth inverted (reference r's set is the queries whose set holds r), then the "
         "same construction.";
  const std::string label = html_escape(results::column_of(d.rank_by).label);
  h += "</p>\n<p>Rank stability (by " + label + ", --rank-by): Kendall's τ<sub>b</sub> between the techniques' " +
       label +
       " at each ground truth and at the given one (1: same order, −1: reversed; undefined for fewer than two "
       "techniques or when all tie), and the best technique by " +
       label +
       ", with whether it differs from the tolerance before and from the given ground truth. The best value of each "
       "column is <b>bold</b> on green.</p>\n";
  return h;
}

// A technique × ground-truth table of one metric, the best of each column bold (ties all bold).
std::string gt_sweep_metric_table(const GtSweepDocument& d, const GtSweepOrientation& o, std::size_t m) {
  const results::MetricColumn column = results::column_of(d.metrics.at(m));
  const bool higher = column.direction == results::Direction::kHigherIsBetter;
  const auto value = [&](const results::GtSweepScores& s) { return m < s.values.size() ? s.values[m] : MetricValue{}; };
  std::string h = "<div class=\"tablebox\">\n<table class=\"leaderboard\"><caption>" + html_escape(column.label) +
                  "</caption>\n<thead><tr><th>Technique</th>";
  std::vector<std::optional<double>> best(o.levels.size());
  for (std::size_t i = 0; i < o.levels.size(); ++i) {
    h += "<th>" + html_escape(gt_sweep_level_header(o.levels[i])) + "</th>";
    for (const auto& s : o.levels[i].scores) {
      const auto v = value(s).value;
      if (v && (!best[i] || (higher ? *v > *best[i] : *v < *best[i]))) best[i] = v;
    }
  }
  h += "</tr></thead>\n<tbody>\n";
  for (std::size_t t = 0; t < d.techniques.size(); ++t) {
    h += "<tr><th>" + html_escape(d.techniques[t].name) + "</th>";
    for (std::size_t i = 0; i < o.levels.size(); ++i) {
      const MetricValue v = value(o.levels[i].scores[t]);
      if (!v.value) {
        h += "<td class=\"missing\" title=\"" + html_escape(v.undefined_reason) + "\">—</td>";
      } else if (best[i] && *v.value == *best[i]) {
        h += "<td class=\"best\"><b>" + fixed_text(*v.value, 3) + "</b></td>";
      } else {
        h += "<td>" + fixed_text(*v.value, 3) + "</td>";
      }
    }
    h += "</tr>\n";
  }
  return h + "</tbody></table></div>\n";
}

std::string gt_sweep_stability_html(const GtSweepDocument& d, const GtSweepOrientation& o) {
  const std::string label = html_escape(results::short_label(d.rank_by));
  std::string h =
      "<div class=\"tablebox\">\n<table class=\"info\"><caption>Rank stability</caption>\n<thead><tr>"
      "<th>Ground truth</th><th>GT pairs</th><th>True negatives</th><th>Kendall τ<sub>b</sub> vs given</th>"
      "<th>Top technique (" +
      label + ")</th><th>Changed vs previous</th><th>Changed vs given</th></tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < o.levels.size(); ++i) {
    const auto& level = o.levels[i];
    const auto& s = level.stability;
    std::string top;
    for (std::size_t j = 0; j < s.top.size(); ++j) top += (j ? " = " : "") + html_escape(s.top[j]);
    if (top.empty()) top = "— (no " + label + " defined)";
    const std::string tau =
        s.tau_b.value ? fixed_text(*s.tau_b.value, 3)
                      : "undefined <span class=\"notes\">(" + html_escape(s.tau_b.undefined_reason) + ")</span>";
    const auto flag = [](std::optional<bool> changed) {
      return !changed ? std::string("—") : *changed ? std::string("<b>yes</b>") : std::string("no");
    };
    h += "<tr><th>" + html_escape(gt_sweep_level_header(level)) + "</th><td>" + std::to_string(level.gt_pairs) +
         "</td><td>" + std::to_string(level.true_negatives) + "</td><td>" + tau + "</td><td>" + top + "</td><td>" +
         flag(s.top_changed_vs_previous) + "</td><td>" +
         flag(i > 0 ? std::optional<bool>(s.top_changed_vs_given) : std::nullopt) + "</td></tr>\n";
  }
  return h + "</tbody></table></div>\n";
}

std::string gt_sweep_provenance_html(const GtSweepDocument& d) {
  std::string h =
      provenance_table_html({"gt_sweep.json", d.vprbench_version, d.created_utc, d.protocol, d.command, d.machine});
  std::string tolerances;
  for (std::size_t i = 0; i < d.tolerances.size(); ++i)
    tolerances.append(i ? ", " : "").append(std::to_string(d.tolerances[i]));
  h += "<div class=\"tablebox\">\n<table class=\"info\"><caption>Ground-truth sweep</caption>\n<tbody>\n";
  h += info_row_html("Dataset", html_escape(d.dataset_name) + " <span class=\"mono\">" + html_escape(d.dataset_path) +
                                    "</span> (" + std::to_string(d.num_queries) + " queries × " +
                                    std::to_string(d.num_refs) + " refs)");
  h += info_row_html("Given ground truth", "<span class=\"mono\">" + html_escape(d.ground_truth_file) + "</span>");
  h += info_row_html("Centre", html_escape(d.centre));
  h += info_row_html("Tolerances (frames)", html_escape(tolerances));
  h += info_row_html("Swap", d.swap ? "yes (both orientations)" : "no");
  h += "</tbody></table></div>\n";
  h += "<div class=\"tablebox\">\n<table class=\"info\"><caption>Techniques</caption>\n<thead><tr><th>Technique</th>"
       "<th>Spec</th></tr></thead>\n<tbody>\n";
  for (const auto& t : d.techniques)
    h += "<tr><th>" + html_escape(t.name) + "</th><td class=\"mono\">" + html_escape(t.spec) + "</td></tr>\n";
  return h + "</tbody></table></div>\n";
}

}  // namespace

plots::Figure gt_sweep_figure(const GtSweepDocument& d) {
  plots::Figure fig;
  const std::size_t rank = d.rank_by_index();
  const std::string label = results::column_of(d.rank_by).label;
  fig.title = d.dataset_name + ": " + label + " against the ground-truth tolerance (centre " + d.centre + ")";
  for (const auto& o : d.orientations) {
    plots::Panel panel;
    // Short, so that two panels' titles do not run into each other.
    panel.title = o.name == "swapped" ? "Swapped: references as queries" : "Original: queries against the map";
    panel.x = {"Tolerance k (frames)", std::nullopt, std::nullopt, false};
    panel.y = {label, 0.0, 1.02, false};
    for (std::size_t t = 0; t < d.techniques.size(); ++t) {
      plots::Series s{d.techniques[t].name, {}, {}, static_cast<int>(t), plots::LineStyle::kSolid};
      s.markers = true;
      for (const auto& level : o.levels) {
        if (!level.tolerance || t >= level.scores.size() || rank >= level.scores[t].values.size() ||
            !level.scores[t].values[rank].value)
          continue;
        s.x.push_back(*level.tolerance);
        s.y.push_back(*level.scores[t].values[rank].value);
      }
      panel.series.push_back(std::move(s));
    }
    // Points drawn left to right whatever order the tolerances were listed in.
    for (auto& s : panel.series) {
      std::vector<std::size_t> order(s.x.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
      std::vector<double> x, y;
      for (const std::size_t i : order) {
        x.push_back(s.x[i]);
        y.push_back(s.y[i]);
      }
      s.x = std::move(x);
      s.y = std::move(y);
    }
    fig.panels.push_back(std::move(panel));
  }
  fig.columns = static_cast<int>(std::max<std::size_t>(1, fig.panels.size()));
  if (fig.panels.size() > 1) fig.width_px = 1500;
  return fig;
}

PageSection build_gt_sweep_section(const GtSweepDocument& d, const std::filesystem::path& outdir) {
  PageSection out;
  out.meta_html = "Ground-truth sweep: " + html_escape(d.dataset_name) + ", " + std::to_string(d.techniques.size()) +
                  " technique(s), centre <b>" + html_escape(d.centre) + "</b>" + (d.swap ? ", swapped too" : "") +
                  ", created " + html_escape(d.created_utc) + " by vprbench " + html_escape(d.vprbench_version);
  out.nav_html = "<a href=\"#gt-sweep\">Ground-truth sweep</a>";
  std::filesystem::create_directories(outdir / "figures");
  const std::filesystem::path stem = outdir / "figures" / kGtSweepFigureStem;
  plots::render_figure(gt_sweep_figure(d), stem);
  const std::filesystem::path png = stem.string() + ".png", svg = stem.string() + ".svg";
  out.figures = {png, svg};

  std::string& h = out.body_html;
  h = "<h2 id=\"gt-sweep\">Ground-truth sweep</h2>\n" + gt_sweep_explanation(d);
  const std::string label = results::column_of(d.rank_by).label;
  std::string caption = label + " of every technique at each tolerance k";
  if (d.orientations.size() > 1) caption += ", left the original orientation, right the swapped one";
  caption += "; the given ground truth's values are in the tables below. (SVG: figures/" +
             html_escape(svg.filename().string()) + ")";
  h += inline_png_figure_html(png, label + " against the ground-truth tolerance", caption);
  // The ranking metric's table, then RecallRate@1's (the others are in the files).
  std::vector<std::size_t> shown{d.rank_by_index()};
  if (const std::size_t r1 = results::index_of(d.metrics, results::MetricRef::recall_at(1));
      r1 < d.metrics.size() && r1 != shown.front())
    shown.push_back(r1);
  for (const auto& o : d.orientations) {
    h += "<h3 id=\"gt-sweep-" + html_escape(o.name) + "\">" + html_escape(gt_sweep_orientation_title(o)) + "</h3>\n";
    for (const std::size_t m : shown) h += gt_sweep_metric_table(d, o, m);
    h += gt_sweep_stability_html(d, o);
  }
  h += "<p>Every value of every metric the sweep recorded: gt_sweep.csv and gt_sweep.json.</p>\n";
  out.provenance_html = gt_sweep_provenance_html(d);
  return out;
}

PageSection gt_sweep_section_from(const std::filesystem::path& outdir) {
  return build_gt_sweep_section(results::read_gt_sweep_json(outdir / "gt_sweep.json"), outdir);
}

}  // namespace vprbench::report
