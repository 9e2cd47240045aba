#include "vprbench/results/sweep_json.h"

#include <fstream>
#include <set>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/results/json_reader.h"
#include "vprbench/results/json_values.h"
#include "vprbench/results/metric_table.h"

namespace vprbench::results {

namespace {

using nlohmann::json;

const char* const kParamSweepFormat = "vprbench-sweep";
constexpr int kParamSweepVersion = 1;

json param_sweep_optional_count(const std::optional<std::size_t>& v) { return v ? json(*v) : json(nullptr); }

const std::string& param_sweep_bytes_key() { return metric_column(MetricId::kDescriptorBytes).key; }

json param_sweep_point_to_json(const SweepPoint& p, const std::vector<MetricRef>& metrics) {
  json out = {{"value", p.values.empty() ? std::string() : p.values.front()},
              {"values", p.values},
              {"run", p.run},
              {"spec", p.spec},
              {"descriptor_dims", param_sweep_optional_count(p.dims)},
              {param_sweep_bytes_key(), param_sweep_optional_count(p.bytes)},
              {"descriptor_dtype", p.dtype},
              {"encode_s_per_image", json_number(p.encode_s)},
              {"match_s_per_pair", json_number(p.match_s)}};
  for (std::size_t i = 0; i < metrics.size(); ++i)
    out[column_of(metrics[i]).key] = json_number(i < p.metrics.size() ? p.metrics[i] : std::nullopt);
  return out;
}

// Every key the writer writes is required; errors name the file and the JSON path of the problem:
// "file: points[2].descriptor_dims: expected a count or null".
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
                                  std::size_t parameters, const std::vector<MetricRef>& metrics) {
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
  for (const auto& metric : metrics) out.metrics.push_back(r.optional_number(p, column_of(metric).key, where));
  out.dims = r.optional_count(p, "descriptor_dims", where);
  out.bytes = r.optional_count(p, param_sweep_bytes_key(), where);
  out.dtype = r.string(p, "descriptor_dtype", where);
  out.encode_s = r.optional_number(p, "encode_s_per_image", where);
  out.match_s = r.optional_number(p, "match_s_per_pair", where);
  return out;
}

SweepDocument param_sweep_from_json(const json& root, const std::string& source) {
  const ParamSweepReader r{source};
  r.expect_format(root, kParamSweepFormat, kParamSweepVersion);
  SweepDocument out;
  static_cast<Provenance&>(out) = provenance_from_json(r, root);
  out.dataset = r.name(root, "dataset", "");
  out.technique = r.name(root, "technique", "");
  out.parameters = r.names(root, "parameters", "");
  if (out.parameters.empty()) r.fail("parameters", "empty");
  if (std::set<std::string>(out.parameters.begin(), out.parameters.end()).size() != out.parameters.size())
    r.fail("parameters", "a parameter appears twice");
  if (r.string(root, "parameter", "") != out.parameters.front())
    r.fail("parameter", "is not the first of \"parameters\" (\"" + out.parameters.front() + "\")");
  // The metrics each point holds; a sweep written before they were listed holds AUC-PR and R@1.
  if (root.contains("metrics")) {
    out.metrics.clear();
    for (const auto& key : r.names(root, "metrics", "")) {
      try {
        out.metrics.push_back(metric_ref_of_key(key, "metrics"));
      } catch (const Error& e) {
        r.fail("metrics", e.what());
      }
    }
  }
  const json& points = r.at(root, "points", "");
  if (!points.is_array()) r.fail("points", "expected an array");
  std::set<std::string> runs;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string where = "points[" + std::to_string(i) + "]";
    out.points.push_back(read_param_sweep_point(r, points[i], where, out.parameters.size(), out.metrics));
    if (!runs.insert(out.points.back().run).second)
      r.fail(where + ".run", "\"" + out.points.back().run + "\" appears twice");
  }
  return out;
}

}  // namespace

void write_sweep_json(const SweepDocument& d, const std::filesystem::path& file) {
  json points = json::array();
  for (const auto& p : d.points) points.push_back(param_sweep_point_to_json(p, d.metrics));
  json metrics = json::array();
  for (const auto& metric : d.metrics) metrics.push_back(column_of(metric).key);
  json root = {
      {"format", kParamSweepFormat}, {"version", kParamSweepVersion},
      {"results", "results.json"},   {"dataset", d.dataset},
      {"technique", d.technique},    {"parameter", d.parameters.empty() ? std::string() : d.parameters.front()},
      {"parameters", d.parameters},  {"points", std::move(points)}};
  root["metrics"] = std::move(metrics);
  provenance_to_json(d, root);
  write_file_atomically(file, root.dump(1, ' ', false, json::error_handler_t::replace));
}

SweepDocument read_sweep_json(const std::filesystem::path& file) {
  return param_sweep_from_json(parse_json_file(file, "sweep"), file.string());
}

}  // namespace vprbench::results
