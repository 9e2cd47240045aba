#include "vprbench/results/sweep_json.h"

#include <fstream>
#include <set>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/results/json_reader.h"
#include "vprbench/results/json_values.h"

namespace vprbench::results {

namespace {

using nlohmann::json;

const char* const kParamSweepFormat = "vprbench-sweep";
constexpr int kParamSweepVersion = 1;

json param_sweep_optional_count(const std::optional<std::size_t>& v) { return v ? json(*v) : json(nullptr); }

json param_sweep_point_to_json(const SweepPoint& p) {
  return {{"value", p.values.empty() ? std::string() : p.values.front()},
          {"values", p.values},
          {"run", p.run},
          {"spec", p.spec},
          {"auc_pr", json_number(p.auc_pr)},
          {"recall_at_1", json_number(p.recall_at_1)},
          {"descriptor_dims", param_sweep_optional_count(p.dims)},
          {"descriptor_bytes", param_sweep_optional_count(p.bytes)},
          {"descriptor_dtype", p.dtype},
          {"encode_s_per_image", json_number(p.encode_s)},
          {"match_s_per_pair", json_number(p.match_s)}};
}

// Every key the writer writes is required; errors name the file and the JSON path of the problem:
// "file: points[2].auc_pr: expected a number or null".
struct ParamSweepReader : StrictJsonReader {
  using StrictJsonReader::StrictJsonReader;
  std::vector<std::string> names(const json& parent, const std::string& key, const std::string& where) const {
    const json& v = at(parent, key, where);
    if (!v.is_array()) fail(key_path(where, key), "expected an array of strings");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_string() || v[i].get<std::string>().empty())
        fail(key_path(where, key) + "[" + std::to_string(i) + "]", "expected a non-empty string");
      out.push_back(v[i].get<std::string>());
    }
    return out;
  }
};

SweepPoint read_param_sweep_point(const ParamSweepReader& r, const json& p, const std::string& where,
                                  std::size_t parameters) {
  if (!p.is_object()) r.fail(where, "expected an object");
  SweepPoint out;
  out.values = r.names(p, "values", where);
  if (out.values.size() != parameters)
    r.fail(where + ".values",
           "holds " + std::to_string(out.values.size()) + " values for " + std::to_string(parameters) + " parameters");
  if (r.string(p, "value", where) != out.values.front())
    r.fail(where + ".value", "is not the first of \"values\" (\"" + out.values.front() + "\")");
  out.run = r.name(p, "run", where);
  out.spec = r.name(p, "spec", where);
  out.auc_pr = r.optional_number(p, "auc_pr", where);
  out.recall_at_1 = r.optional_number(p, "recall_at_1", where);
  out.dims = r.optional_count(p, "descriptor_dims", where);
  out.bytes = r.optional_count(p, "descriptor_bytes", where);
  out.dtype = r.string(p, "descriptor_dtype", where);
  out.encode_s = r.optional_number(p, "encode_s_per_image", where);
  out.match_s = r.optional_number(p, "match_s_per_pair", where);
  return out;
}

SweepDocument param_sweep_from_json(const json& root, const std::string& source) {
  const ParamSweepReader r{source};
  r.expect_format(root, kParamSweepFormat, kParamSweepVersion);
  SweepDocument out;
  out.vprbench_version = r.string(root, "vprbench_version", "");
  out.created_utc = r.string(root, "created_utc", "");
  out.command = r.string(root, "command", "");
  out.protocol = r.string(root, "protocol", "");
  if (out.protocol != "standard" && out.protocol != "vprbench")
    r.fail("protocol", "\"" + out.protocol + "\" is not \"standard\" or \"vprbench\"");
  const json& machine = r.at(root, "machine", "");
  if (!machine.is_object()) r.fail("machine", "expected an object");
  out.machine = machine;
  out.dataset = r.name(root, "dataset", "");
  out.technique = r.name(root, "technique", "");
  out.parameters = r.names(root, "parameters", "");
  if (out.parameters.empty()) r.fail("parameters", "empty");
  if (std::set<std::string>(out.parameters.begin(), out.parameters.end()).size() != out.parameters.size())
    r.fail("parameters", "a parameter appears twice");
  if (r.string(root, "parameter", "") != out.parameters.front())
    r.fail("parameter", "is not the first of \"parameters\" (\"" + out.parameters.front() + "\")");
  const json& points = r.at(root, "points", "");
  if (!points.is_array()) r.fail("points", "expected an array");
  std::set<std::string> runs;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string where = "points[" + std::to_string(i) + "]";
    out.points.push_back(read_param_sweep_point(r, points[i], where, out.parameters.size()));
    if (!runs.insert(out.points.back().run).second)
      r.fail(where + ".run", "\"" + out.points.back().run + "\" appears twice");
  }
  return out;
}

}  // namespace

void write_sweep_json(const SweepDocument& d, const std::filesystem::path& file) {
  json points = json::array();
  for (const auto& p : d.points) points.push_back(param_sweep_point_to_json(p));
  const json root = {{"format", kParamSweepFormat},
                     {"version", kParamSweepVersion},
                     {"vprbench_version", d.vprbench_version},
                     {"created_utc", d.created_utc},
                     {"command", d.command},
                     {"machine", d.machine},
                     {"protocol", d.protocol},
                     {"results", "results.json"},
                     {"dataset", d.dataset},
                     {"technique", d.technique},
                     {"parameter", d.parameters.empty() ? std::string() : d.parameters.front()},
                     {"parameters", d.parameters},
                     {"points", std::move(points)}};
  write_file_atomically(file, root.dump(1, ' ', false, json::error_handler_t::replace));
}

SweepDocument read_sweep_json(const std::filesystem::path& file) {
  return param_sweep_from_json(parse_json_file(file, "sweep"), file.string());
}

}  // namespace vprbench::results
