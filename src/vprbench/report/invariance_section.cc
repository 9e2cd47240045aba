#include "vprbench/report/invariance_section.h"

#include "vprbench/core/file_names.h"
#include "vprbench/core/number_text.h"
#include "vprbench/report/html_text.h"
#include "vprbench/report/incomplete_banner.h"
#include "vprbench/report/invariance_figures.h"
#include "vprbench/report/invariance_leaderboard.h"
#include "vprbench/report/provenance_table.h"
#include "vprbench/report/value_text.h"

namespace vprbench::report {

namespace {

// What the curves and the table mean, in two sentences, then how to read the table.
constexpr const char* kExplanation =
    "<p>Each technique matches the keyframe of place A, as a single-image map, against the image of place A at "
    "every step of a variation (the solid curve: same place) and against the image of a different place B at the "
    "same step (the dashed curve: different place), with the scores divided by the keyframe's score against "
    "itself so that the keyframe scores 1. The area between the curves, ABC, is the sum over the n steps of "
    "same minus different, so its ideal (same 1, different 0 at every step) is n, and the limit (◆ in the "
    "figures) is the first step at which place A's image no longer outscores every place-B image of the axis, "
    "“none” when that never happens.</p>\n"
    "<p>Rows keep the order the techniques were run in; the best ABC and the latest limit of each axis are "
    "<b>bold</b> on green (ties all bold). Missing images score 0 and are counted per axis. Hover over a limit "
    "for its step and margin.</p>\n";

std::string ms(const std::optional<double>& seconds) {
  return seconds ? value_text(*seconds, results::Unit::kSeconds) : std::string("—");
}

std::string provenance_html(const results::InvarianceDocument& doc) {
  std::string h = provenance_table_html(
      {"invariance.json", doc.vprbench_version, doc.created_utc, doc.protocol, doc.command, doc.machine});
  h += "<div class=\"tablebox\">\n<table class=\"info\"><caption>Variation sets</caption>\n<thead><tr><th>Set</th>"
       "<th>Path</th><th>Layout</th><th>Keyframe</th><th>Images</th><th>Missing</th></tr></thead>\n<tbody>\n";
  for (const auto& s : doc.sets)
    h += "<tr><th>" + html_escape(s.name) + "</th><td class=\"mono\">" + html_escape(s.path) + "</td><td>" +
         html_escape(s.layout) + "</td><td class=\"mono\">" + html_escape(s.keyframe) + "</td><td>" +
         std::to_string(s.images) + "</td><td>" + std::to_string(s.missing_images) + "</td></tr>\n";
  h += "</tbody></table></div>\n";
  h += "<div class=\"tablebox\">\n<table class=\"info\"><caption>Invariance runs</caption>\n<thead><tr><th>Set</th>"
       "<th>Technique</th><th>Spec</th><th>Keyframe self-score (raw)</th><th>t_e (ms)</th><th>t_m (ms)</th>"
       "<th>Timing source</th><th>Notes</th></tr></thead>\n<tbody>\n";
  for (const auto& r : doc.runs) {
    std::string notes;
    for (const auto& n : r.notes) notes += html_escape(n) + "<br>";
    h += "<tr><td class=\"nobr\">" + html_escape(r.set) + "</td><td>" + html_escape(r.technique.name) +
         "</td><td class=\"mono\">" + html_escape(r.technique.spec) + "</td><td>" +
         html_escape(number_text(r.self_score)) + "</td><td>" + html_escape(ms(r.timing.encode_s_per_image)) +
         "</td><td>" + html_escape(ms(r.timing.match_s_per_pair)) + "</td><td>" +
         html_escape(r.timing.source.empty() ? "—" : r.timing.source) + "</td><td>" + notes + "</td></tr>\n";
  }
  return h + "</tbody></table></div>\n";
}

std::string caption_of(const InvarianceFigureFile& file, const InvarianceAxisKey& axis, bool any_missing) {
  std::string c = html_escape(axis_with_unit(axis.name, axis.unit)) + ", " + std::to_string(axis.steps) +
                  " steps. Solid: the keyframe against place A at each step; dashed: against place B; ◆: each "
                  "technique's limit";
  if (any_missing) c += "; ×: a missing image (scored 0)";
  c += ". The legend gives each technique's ABC / n. (SVG: figures/" + html_escape(file.svg.filename().string()) + ")";
  return c;
}

}  // namespace

InvarianceSection build_invariance_section(const results::InvarianceDocument& document,
                                           const std::filesystem::path& outdir) {
  InvarianceSection out;
  out.meta_html = "Invariance analysis: " + std::to_string(document.sets.size()) + " variation set(s) × " +
                  std::to_string(document.techniques().size()) + " technique(s), protocol <b>" +
                  html_escape(document.protocol) + "</b>, created " + html_escape(document.created_utc) +
                  " by vprbench " + html_escape(document.vprbench_version);
  out.banner_html = incomplete_banner_html(document);

  UniqueFileNames used_slugs;
  std::vector<std::string> slugs;
  for (const auto& s : document.sets) slugs.push_back(used_slugs.claim(s.name));
  out.nav_html = "<a href=\"#invariance\">Invariance</a>";
  for (std::size_t i = 0; i < document.sets.size(); ++i)
    out.nav_html += "<a href=\"#inv-" + slugs[i] + "\">Invariance: " + html_escape(document.sets[i].name) + "</a>";

  const auto files = write_invariance_figures(document, outdir / "figures");
  for (const auto& f : files) {
    out.figures.push_back(f.png);
    out.figures.push_back(f.svg);
  }

  std::string& h = out.body_html;
  h = "<h2 id=\"invariance\">Invariance</h2>\n";
  h += kExplanation;
  if (document.sets.empty()) h += "<p class=\"notes\">invariance.json holds no variation set.</p>\n";
  for (std::size_t si = 0; si < document.sets.size(); ++si) {
    const auto& set = document.sets[si];
    h += "<h3 id=\"inv-" + slugs[si] + "\">" + html_escape(set.name) + "</h3>\n";
    const auto axes = invariance_axes(document, set.name);
    if (axes.empty()) {
      h += "<p class=\"notes\">No technique was run on this set.</p>\n";
      continue;
    }
    h += invariance_leaderboard_html(build_invariance_leaderboard(document, set.name), "ilb-" + slugs[si]);
    for (const auto& axis : axes) {
      bool any_missing = false;
      for (const auto& run : document.runs)
        if (run.set == set.name)
          for (const auto& a : run.axes)
            if (a.axis == axis.name && a.missing_images > 0) any_missing = true;
      for (const auto& f : files)
        if (f.set == set.name && f.axis == axis.name)
          h += inline_png_figure_html(f.png, f.title, caption_of(f, axis, any_missing));
    }
  }
  out.provenance_html = provenance_html(document);
  return out;
}

}  // namespace vprbench::report
