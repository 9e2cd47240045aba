#include "vprbench/report/incomplete_banner.h"

#include "vprbench/report/html_text.h"

namespace vprbench::report {

namespace {

std::string quoted(const std::string& name) { return "“" + html_escape(name) + "”"; }

std::string interruption_html(const results::Interruption& stop) {
  std::string h = "Stopped by " + (stop.signal.empty() ? std::string("a signal") : html_escape(stop.signal));
  if (!stop.technique.empty() && !stop.dataset.empty())
    h += " while running technique " + quoted(stop.technique) + " on dataset " + quoted(stop.dataset) +
         ": that run and any after it are missing.";
  else if (!stop.technique.empty())
    h += " at technique " + quoted(stop.technique) + ".";
  else if (!stop.dataset.empty())
    h += " at dataset " + quoted(stop.dataset) + ".";
  else
    h += " outside any run (while loading, or between runs).";
  return h;
}

// Per dataset, the techniques run on some other dataset but not on this one: the runs known to be missing
// (a technique run on no dataset at all cannot be told from results.json).
std::string missing_runs_html(const results::ResultsDocument& data) {
  std::string list;
  for (const auto& dataset : data.datasets()) {
    std::string techniques;
    for (const auto& technique : data.techniques())
      if (!data.find(dataset, technique)) techniques += (techniques.empty() ? "" : ", ") + quoted(technique);
    if (!techniques.empty())
      list += (list.empty() ? "" : "; ") + std::string("on ") + quoted(dataset) + ": " + techniques;
  }
  return list.empty() ? "" : " Runs missing from results.json: " + list + ".";
}

}  // namespace

std::string incomplete_banner_html(const results::ResultsDocument& data) {
  if (data.complete) return "";
  std::string h =
      "<div class=\"banner\" id=\"incomplete\"><b>Incomplete results.</b> results.json says "
      "<span class=\"mono\">\"complete\": false</span>: the evaluation was stopped, a run failed, or it is "
      "still running, so runs may be missing below.";
  // ' ', not " ": `" " + temporary` trips GCC 12's -Wrestrict false positive at -O3.
  if (data.interrupted) h += ' ' + interruption_html(*data.interrupted);
  h += missing_runs_html(data);
  return h + "</div>\n";
}

std::string incomplete_banner_html(const results::InvarianceDocument& data) {
  if (data.complete) return "";
  std::string h =
      "<div class=\"banner\" id=\"incomplete-invariance\"><b>Incomplete invariance analysis.</b> invariance.json "
      "says <span class=\"mono\">\"complete\": false</span>: the analysis was stopped, a run failed, or it is "
      "still running, so runs may be missing below.";
  std::string list;
  for (const auto& set : data.sets) {
    std::string techniques;
    for (const auto& technique : data.techniques())
      if (!data.find(set.name, technique)) techniques += (techniques.empty() ? "" : ", ") + quoted(technique);
    if (!techniques.empty())
      list += (list.empty() ? "" : "; ") + std::string("on ") + quoted(set.name) + ": " + techniques;
  }
  if (!list.empty()) h.append(" Runs missing from invariance.json: ").append(list).append(".");
  return h + "</div>\n";
}

}  // namespace vprbench::report
