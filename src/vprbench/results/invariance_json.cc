#include "vprbench/results/invariance_json.h"

#include <cmath>
#include <fstream>
#include <set>
#include <utility>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/results/json_reader.h"
#include "vprbench/results/json_values.h"

namespace vprbench::results {

namespace {

using nlohmann::json;

const char* const kFormat = "vprbench-invariance";
constexpr int kVersion = 1;

// ---- writing ----

json point_to_json(const InvariancePoint& p) {
  return {{"value", json_number(p.value)},
          {"label", p.label},
          {"same_image", p.same_image},
          {"different_image", p.different_image},
          {"same_raw", json_number(p.same_raw)},
          {"different_raw", json_number(p.different_raw)},
          {"same", json_number(p.same)},
          {"different", json_number(p.different)},
          {"margin", json_number(p.margin)},
          {"same_missing", p.same_missing},
          {"different_missing", p.different_missing}};
}

json axis_to_json(const InvarianceAxisResult& a) {
  json points = json::array();
  for (const auto& p : a.points) points.push_back(point_to_json(p));
  json out = {{"axis", a.axis},
              {"unit", a.unit},
              {"steps", a.points.size()},
              {"area_between", json_number(a.area_between)},
              {"limit", a.limit ? json(*a.limit) : json(nullptr)},
              {"missing_images", a.missing_images},
              {"points", std::move(points)}};
  // For people and pandas: the step value at the limit (the reader recomputes it from `limit`).
  if (a.limit && *a.limit < a.points.size()) out["limit_value"] = json_number(a.points[*a.limit].value);
  // Only under --protocol vprbench; null there means "not a finite number".
  if (a.shoelace) out["shoelace"] = json_number(*a.shoelace);
  return out;
}

json run_to_json(const InvarianceRun& run) {
  json axes = json::array();
  for (const auto& a : run.axes) axes.push_back(axis_to_json(a));
  return {{"set", run.set},
          {"technique", {{"name", run.technique.name}, {"spec", run.technique.spec}}},
          {"self_score", json_number(run.self_score)},
          {"timing", timing_to_json(run.timing)},
          {"notes", run.notes},
          {"axes", std::move(axes)}};
}

json set_to_json(const VariationSetFacts& s) {
  return {{"name", s.name},         {"path", s.path},     {"layout", s.layout},
          {"keyframe", s.keyframe}, {"images", s.images}, {"missing_images", s.missing_images}};
}

json to_json(const InvarianceDocument& d) {
  json sets = json::array();
  for (const auto& s : d.sets) sets.push_back(set_to_json(s));
  json runs = json::array();
  for (const auto& r : d.runs) runs.push_back(run_to_json(r));
  json out = {{"format", kFormat},
              {"version", kVersion},
              {"complete", d.complete},
              {"sets", std::move(sets)},
              {"runs", std::move(runs)}};
  provenance_to_json(d, out);
  return out;
}

// ---- reading ----

// Every key the writer writes is required (this format has had one version), except "shoelace", which is
// present only under --protocol vprbench, and "limit_value", which is derived. Errors name the file and the
// JSON path of the problem: "file: runs[0].axes[1].points[3].same: expected a number or null".
struct InvarianceReader : StrictJsonReader {
  using StrictJsonReader::StrictJsonReader;
};

std::string indexed(const std::string& where, std::size_t i) { return where + "[" + std::to_string(i) + "]"; }

InvariancePoint read_point(const InvarianceReader& r, const json& p, const std::string& where) {
  r.expect_object(p, where);
  InvariancePoint out;
  out.value = r.number(p, "value", where);
  out.label = r.string(p, "label", where);
  out.same_image = r.string(p, "same_image", where);
  out.different_image = r.string(p, "different_image", where);
  out.same_raw = r.number(p, "same_raw", where);
  out.different_raw = r.number(p, "different_raw", where);
  out.same = r.number(p, "same", where);
  out.different = r.number(p, "different", where);
  out.margin = r.number(p, "margin", where);
  out.same_missing = r.boolean(p, "same_missing", where);
  out.different_missing = r.boolean(p, "different_missing", where);
  return out;
}

InvarianceAxisResult read_axis(const InvarianceReader& r, const json& a, const std::string& where) {
  r.expect_object(a, where);
  InvarianceAxisResult out;
  out.axis = r.name(a, "axis", where);
  out.unit = r.string(a, "unit", where);
  out.area_between = r.number(a, "area_between", where);
  out.missing_images = r.count(a, "missing_images", where);
  const json& points = r.array(a, "points", where);
  for (std::size_t i = 0; i < points.size(); ++i)
    out.points.push_back(read_point(r, points[i], indexed(where + ".points", i)));
  if (const std::size_t steps = r.count(a, "steps", where); steps != out.points.size())
    r.fail(where + ".steps",
           "says " + std::to_string(steps) + " but \"points\" holds " + std::to_string(out.points.size()));
  const json& limit = r.at(a, "limit", where);
  if (!limit.is_null()) {
    out.limit = r.count_value(limit, where + ".limit");
    if (*out.limit >= out.points.size())
      r.fail(where + ".limit", "step " + std::to_string(*out.limit) + " is past the last of the " +
                                   std::to_string(out.points.size()) + " points");
  }
  if (a.contains("shoelace")) out.shoelace = r.number(a, "shoelace", where);
  return out;
}

TechniqueTiming read_timing(const InvarianceReader& r, const json& t, const std::string& where) {
  TechniqueTiming out;
  out.encode_s_per_image = r.optional_number(t, "encode_s_per_image", where);
  out.match_s_per_pair = r.optional_number(t, "match_s_per_pair", where);
  out.match_s_per_pair_float64 = r.optional_number(t, "match_s_per_pair_float64", where);
  out.decode_s_per_image = r.optional_number(t, "decode_s_per_image", where);
  out.model_load_s = r.optional_number(t, "model_load_s", where);
  out.encode_wall_s = r.optional_number(t, "encode_wall_s", where);
  out.match_wall_s = r.optional_number(t, "match_wall_s", where);
  out.source = r.string(t, "source", where);
  return out;
}

InvarianceRun read_run(const InvarianceReader& r, const json& run, const std::string& where) {
  r.expect_object(run, where);
  InvarianceRun out;
  out.set = r.name(run, "set", where);
  const json& technique = r.object(run, "technique", where);
  out.technique.name = r.name(technique, "name", where + ".technique");
  out.technique.spec = r.string(technique, "spec", where + ".technique");
  out.self_score = r.number(run, "self_score", where);
  out.timing = read_timing(r, r.object(run, "timing", where), where + ".timing");
  const json& notes = r.array(run, "notes", where);
  for (std::size_t i = 0; i < notes.size(); ++i) {
    if (!notes[i].is_string()) r.fail(indexed(where + ".notes", i), "expected a string");
    out.notes.push_back(notes[i].get<std::string>());
  }
  const json& axes = r.array(run, "axes", where);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::string at = indexed(where + ".axes", i);
    out.axes.push_back(read_axis(r, axes[i], at));
    if (!seen.insert(out.axes.back().axis).second) r.fail(at, "axis \"" + out.axes.back().axis + "\" appears twice");
  }
  return out;
}

VariationSetFacts read_set(const InvarianceReader& r, const json& s, const std::string& where) {
  r.expect_object(s, where);
  VariationSetFacts out;
  out.name = r.name(s, "name", where);
  out.path = r.string(s, "path", where);
  out.layout = r.string(s, "layout", where);
  out.keyframe = r.string(s, "keyframe", where);
  out.images = r.count(s, "images", where);
  out.missing_images = r.count(s, "missing_images", where);
  return out;
}

InvarianceDocument from_json(const json& root, const std::string& source) {
  const InvarianceReader r{source};
  r.expect_format(root, kFormat, kVersion);

  InvarianceDocument out;
  static_cast<Provenance&>(out) = provenance_from_json(r, root);
  out.complete = r.boolean(root, "complete", "");

  const json& sets = r.array(root, "sets", "");
  std::set<std::string> set_names;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    out.sets.push_back(read_set(r, sets[i], indexed("sets", i)));
    if (!set_names.insert(out.sets.back().name).second)
      r.fail(indexed("sets", i), "set \"" + out.sets.back().name + "\" appears twice");
  }
  const json& runs = r.array(root, "runs", "");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string where = indexed("runs", i);
    InvarianceRun run = read_run(r, runs[i], where);
    if (!set_names.count(run.set)) r.fail(where + ".set", "\"" + run.set + "\" is not one of \"sets\"");
    if (out.find(run.set, run.technique.name))
      r.fail(where, "technique \"" + run.technique.name + "\" appears twice on set \"" + run.set + "\"");
    out.runs.push_back(std::move(run));
  }
  return out;
}

}  // namespace

void write_invariance_json(const InvarianceDocument& document, const std::filesystem::path& file) {
  // A name that is not UTF-8 (a file name from disk) is written with U+FFFD rather than failing the run.
  write_file_atomically(file, to_json(document).dump(1, ' ', false, json::error_handler_t::replace));
}

InvarianceDocument read_invariance_json(const std::filesystem::path& file) {
  return from_json(parse_json_file(file, "invariance"), file.string());
}

}  // namespace vprbench::results
