#include "vprbench/report/comparison_matrix.h"

#include <cmath>
#include <cstdio>

#include "vprbench/report/html_text.h"
#include "vprbench/results/metric_table.h"

namespace vprbench::report {

namespace {

std::string matrix_number(double v, const char* format) {
  if (!std::isfinite(v)) return "—";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string matrix_p(double p) { return p < 0.001 ? std::string("&lt; 0.001") : matrix_number(p, "%.3f"); }

// A bootstrap p of 0 means no resample crossed zero: all it says is p < 2 / R.
std::string matrix_bootstrap_p(double p, std::size_t replicates) {
  if (p == 0.0 && replicates > 0) return "&lt; " + matrix_number(2.0 / static_cast<double>(replicates), "%.3g");
  return matrix_p(p);
}

// The techniques of a dataset's tests, in run order.
std::vector<std::string> matrix_techniques(const results::ResultsDocument& data, const std::string& dataset) {
  std::vector<std::string> names;
  for (const results::RunRecord* run : data.runs_of(dataset))
    if (!run->intervals.empty()) names.push_back(run->technique.name);
  return names;
}

std::string matrix_head(const std::vector<std::string>& names, const std::string& corner) {
  std::string h = "<thead><tr><th scope=\"col\">" + corner + "</th>";
  for (const auto& n : names) h += "<th scope=\"col\">" + html_escape(n) + "</th>";
  return h + "</tr></thead>\n<tbody>\n";
}

// A cell's class: the row technique significantly better (Holm p < 0.05), worse, or neither.
std::string matrix_class(double difference, double p_holm) {
  if (!(p_holm < 0.05) || !std::isfinite(difference) || difference == 0.0) return "";
  return difference > 0 ? " class=\"sig-better\"" : " class=\"sig-worse\"";
}

const results::McNemarTest* matrix_mcnemar(const results::DatasetStatistics& s, const std::string& a,
                                           const std::string& b, bool& flipped) {
  for (const auto& t : s.mcnemar) {
    if (t.a == a && t.b == b) return flipped = false, &t;
    if (t.a == b && t.b == a) return flipped = true, &t;
  }
  return nullptr;
}

}  // namespace

std::string comparison_explanation_html(const results::StatisticsRecord& statistics) {
  const int percent = static_cast<int>(std::lround(statistics.confidence * 100));
  return "<p>Intervals are " + std::to_string(percent) + "% percentile intervals of a bootstrap over queries (" +
         std::to_string(statistics.replicates) + " resamples, seed " + std::to_string(statistics.seed) +
         ", moving blocks of neighbouring queries, block length " + html_escape(statistics.block_length_rule) +
         "). In the leaderboards a single best value is <b>bold</b> only where the paired bootstrap against the "
         "runner-up gives p &lt; 0.05; otherwise it is shaded but not bold (hover for the test). The matrices below "
         "test every pair on the same queries: the AUC-PR difference row − column with its interval and "
         "Holm-adjusted p (over the dataset's pairs), and McNemar's exact test on top-1 correctness (queries only "
         "the row technique got right / only the column one). Green: the row technique is significantly better "
         "(Holm p &lt; 0.05); red: significantly worse.</p>\n";
}

std::string comparison_matrices_html(const results::ResultsDocument& data, const std::string& dataset,
                                     const std::string& id) {
  if (!data.statistics) return "";
  const results::DatasetStatistics* s = data.statistics->find(dataset);
  if (!s || s->paired.empty()) return "";
  const auto names = matrix_techniques(data, dataset);
  const int percent = static_cast<int>(std::lround(data.statistics->confidence * 100));
  std::string h = "<div class=\"tablebox\">\n<table class=\"matrix\" id=\"" + html_escape(id) + "\">\n<caption>" +
                  html_escape(dataset) + ": AUC-PR, row − column <span class=\"note\">" + std::to_string(percent) +
                  "% interval; Holm-adjusted p; " + std::to_string(s->queries) + " queries, block length " +
                  std::to_string(s->block_length) + "</span></caption>\n" + matrix_head(names, "row − column");
  for (const auto& a : names) {
    h += "<tr><th scope=\"row\">" + html_escape(a) + "</th>";
    for (const auto& b : names) {
      const auto test = a == b ? std::nullopt : s->find(a, b, results::metric_column(results::MetricId::kAucPr).key);
      if (!test) {
        h += "<td class=\"diag\"></td>";
        continue;
      }
      h += "<td" + matrix_class(test->difference, test->p_holm) +
           " title=\"p = " + matrix_bootstrap_p(test->p_value, test->replicates) + " unadjusted\">" +
           matrix_number(test->difference, "%+.3f") + "<br><span class=\"ci\">[" + matrix_number(test->lower, "%.3f") +
           ", " + matrix_number(test->upper, "%.3f") + "]</span><br><span class=\"p\">p " +
           matrix_bootstrap_p(test->p_holm, test->replicates) + "</span></td>";
    }
    h += "</tr>\n";
  }
  h += "</tbody></table></div>\n";

  h += "<div class=\"tablebox\">\n<table class=\"matrix\">\n<caption>" + html_escape(dataset) +
       ": McNemar, top-1 correct <span class=\"note\">queries right only for the row / only for the column; "
       "Holm-adjusted exact p</span></caption>\n" +
       matrix_head(names, "row / column");
  for (const auto& a : names) {
    h += "<tr><th scope=\"row\">" + html_escape(a) + "</th>";
    for (const auto& b : names) {
      bool flipped = false;
      const results::McNemarTest* t = a == b ? nullptr : matrix_mcnemar(*s, a, b, flipped);
      if (!t) {
        h += "<td class=\"diag\"></td>";
        continue;
      }
      const std::int64_t row_only = flipped ? t->b_only : t->a_only, column_only = flipped ? t->a_only : t->b_only;
      h += "<td" + matrix_class(static_cast<double>(row_only - column_only), t->p_holm) +
           " title=\"p = " + matrix_p(t->p_value) + " unadjusted\">" + std::to_string(row_only) + " / " +
           std::to_string(column_only) + "<br><span class=\"p\">p " + matrix_p(t->p_holm) + "</span></td>";
    }
    h += "</tr>\n";
  }
  return h + "</tbody></table></div>\n";
}

}  // namespace vprbench::report
