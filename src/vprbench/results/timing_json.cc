#include "vprbench/results/timing_json.h"

#include <cmath>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/results/json_reader.h"
#include "vprbench/results/json_values.h"
#include "vprbench/results/metric_table.h"

namespace vprbench::results {

namespace {

using nlohmann::json;

const char* const kTimingFormat = "vprbench-timing";
constexpr int kTimingFormatVersion = 1;

// ---- writing ----

json timing_point_json(const TimingPoint& p) {
  json samples = json::array();
  for (const double s : p.samples_s) samples.push_back(json_number(s));
  json cpu_samples = json::array();
  for (const double s : p.cpu_samples_s) cpu_samples.push_back(json_number(s));
  return {{"z", p.z},
          {"distinct", p.distinct},
          {"real", p.real},
          {"repeats", p.samples_s.size()},
          {"samples_s", std::move(samples)},
          {"median_s", json_number(p.median_s)},
          {"min_s", json_number(p.min_s)},
          {"max_s", json_number(p.max_s)},
          {"cpu_samples_s", std::move(cpu_samples)},
          {"cpu_median_s", json_number(p.cpu_median_s)},
          {"model_s", json_number(p.model_s)},
          {"ratio", json_number(p.ratio)}};
}

json timing_run_json(const TimingRun& r) {
  json points = json::array();
  for (const auto& p : r.points) points.push_back(timing_point_json(p));
  return {{"technique", r.technique},
          {"spec", r.spec},
          {"backend", r.backend},
          {"dims", r.dims},
          {"dtype", r.dtype},
          {metric_column(MetricId::kDescriptorBytes).key, r.descriptor_bytes},
          {metric_column(MetricId::kEncodeTime).key, json_number(r.encode_s)},
          {"match_s_per_pair", json_number(r.match_s_per_pair)},
          {"encode_method", r.encode_method},
          {"match_method", r.match_method},
          {"descriptors", r.descriptors},
          {"block_descriptors", r.block_descriptors},
          {"block_bytes", r.block_bytes},
          {"notes", r.notes},
          {"points", std::move(points)}};
}

json timing_machine_json(const TimingMachine& m) {
  return {{"hostname", m.hostname},
          {"os", m.os},
          {"cpu", m.cpu_model},
          {"cores", m.logical_cores},
          {"cache", m.cache},
          {"threads_used", m.threads_used},
          {"blas_library", m.blas_library},
          {"blas_core", m.blas_core},
          {"blas_config", m.blas_config},
          {"blas_threads", m.blas_threads},
          {"opencv_version", m.opencv_version},
          {"dnn_backends", m.dnn_backends},
          {"dnn_cpu_only", m.dnn_cpu_only},
          {"load_before", m.load_before},
          {"load_after", m.load_after}};
}

json timing_document_json(const TimingDocument& d) {
  json runs = json::array();
  for (const auto& r : d.runs) runs.push_back(timing_run_json(r));
  return {{"format", kTimingFormat},
          {"version", kTimingFormatVersion},
          {"vprbench_version", d.vprbench_version},
          {"created_utc", d.created_utc},
          {"command", d.command},
          {"machine", timing_machine_json(d.machine)},
          {"dataset", d.dataset},
          {"method", d.method},
          {"complete", d.complete},
          {"runs", std::move(runs)}};
}

// ---- reading ----

// Every key the writer writes is required. Errors name the file and the JSON path:
// "file: runs[0].points[2].median_s: expected a number or null".
struct TimingReader : StrictJsonReader {
  using StrictJsonReader::StrictJsonReader;
};

std::string timing_indexed(const std::string& where, std::size_t i) { return where + "[" + std::to_string(i) + "]"; }

TimingPoint read_timing_point(const TimingReader& r, const json& p, const std::string& where) {
  TimingPoint out;
  out.z = r.count(p, "z", where);
  if (out.z == 0) r.fail(where + ".z", "a map size must be at least 1");
  out.distinct = r.count(p, "distinct", where);
  out.real = r.count(p, "real", where);
  if (out.real > out.distinct) r.fail(where + ".real", "more real descriptors than distinct ones");
  const json& samples = r.array(p, "samples_s", where);
  for (std::size_t i = 0; i < samples.size(); ++i)
    out.samples_s.push_back(r.number_value(samples[i], timing_indexed(where + ".samples_s", i)));
  if (const std::size_t repeats = r.count(p, "repeats", where); repeats != out.samples_s.size())
    r.fail(where + ".repeats",
           "says " + std::to_string(repeats) + " but \"samples_s\" holds " + std::to_string(out.samples_s.size()));
  out.median_s = r.number(p, "median_s", where);
  out.min_s = r.number(p, "min_s", where);
  out.max_s = r.number(p, "max_s", where);
  const json& cpu_samples = r.array(p, "cpu_samples_s", where);
  for (std::size_t i = 0; i < cpu_samples.size(); ++i)
    out.cpu_samples_s.push_back(r.number_value(cpu_samples[i], timing_indexed(where + ".cpu_samples_s", i)));
  if (out.cpu_samples_s.size() != out.samples_s.size())
    r.fail(where + ".cpu_samples_s", "holds " + std::to_string(out.cpu_samples_s.size()) + " values, \"samples_s\" " +
                                         std::to_string(out.samples_s.size()));
  out.cpu_median_s = r.number(p, "cpu_median_s", where);
  out.model_s = r.number(p, "model_s", where);
  out.ratio = r.number(p, "ratio", where);
  return out;
}

TimingRun read_timing_run(const TimingReader& r, const json& run, const std::string& where) {
  TimingRun out;
  out.technique = r.string(run, "technique", where);
  if (out.technique.empty()) r.fail(where + ".technique", "empty name");
  out.spec = r.string(run, "spec", where);
  out.backend = r.string(run, "backend", where);
  out.dims = r.count(run, "dims", where);
  out.dtype = r.string(run, "dtype", where);
  out.descriptor_bytes = r.count(run, metric_column(MetricId::kDescriptorBytes).key, where);
  out.encode_s = r.optional_number(run, metric_column(MetricId::kEncodeTime).key, where);
  out.match_s_per_pair = r.number(run, "match_s_per_pair", where);
  out.encode_method = r.string(run, "encode_method", where);
  out.match_method = r.string(run, "match_method", where);
  out.descriptors = r.string(run, "descriptors", where);
  out.block_descriptors = r.count(run, "block_descriptors", where);
  out.block_bytes = r.count(run, "block_bytes", where);
  out.notes = r.strings(run, "notes", where);
  const json& points = r.array(run, "points", where);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string at = timing_indexed(where + ".points", i);
    out.points.push_back(read_timing_point(r, points[i], at));
    if (i > 0 && out.points[i].z <= out.points[i - 1].z) r.fail(at + ".z", "map sizes must increase");
  }
  return out;
}

TimingMachine read_timing_machine(const TimingReader& r, const json& m, const std::string& where) {
  TimingMachine out;
  out.hostname = r.string(m, "hostname", where);
  out.os = r.string(m, "os", where);
  out.cpu_model = r.string(m, "cpu", where);
  out.logical_cores = static_cast<unsigned>(r.count(m, "cores", where));
  out.cache = r.string(m, "cache", where);
  out.threads_used = r.integer(m, "threads_used", where);
  out.blas_library = r.string(m, "blas_library", where);
  out.blas_core = r.string(m, "blas_core", where);
  out.blas_config = r.string(m, "blas_config", where);
  out.blas_threads = r.integer(m, "blas_threads", where);
  out.opencv_version = r.string(m, "opencv_version", where);
  out.dnn_backends = r.strings(m, "dnn_backends", where);
  out.dnn_cpu_only = r.boolean(m, "dnn_cpu_only", where);
  out.load_before = r.string(m, "load_before", where);
  out.load_after = r.string(m, "load_after", where);
  return out;
}

TimingDocument read_timing_document(const json& root, const std::string& source) {
  const TimingReader r{source};
  r.expect_format(root, kTimingFormat, kTimingFormatVersion);
  TimingDocument out;
  out.vprbench_version = r.string(root, "vprbench_version", "");
  out.created_utc = r.string(root, "created_utc", "");
  out.command = r.string(root, "command", "");
  out.machine = read_timing_machine(r, r.at(root, "machine", ""), "machine");
  out.dataset = r.string(root, "dataset", "");
  out.method = r.string(root, "method", "");
  out.complete = r.boolean(root, "complete", "");
  const json& runs = r.array(root, "runs", "");
  std::set<std::string> names;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string where = timing_indexed("runs", i);
    out.runs.push_back(read_timing_run(r, runs[i], where));
    if (!names.insert(out.runs.back().technique).second)
      r.fail(where + ".technique", "\"" + out.runs.back().technique + "\" appears twice");
  }
  return out;
}

}  // namespace

void write_timing_json(const TimingDocument& document, const std::filesystem::path& file) {
  write_file_atomically(file, timing_document_json(document).dump(1, ' ', false, json::error_handler_t::replace));
}

TimingDocument read_timing_json(const std::filesystem::path& file) {
  return read_timing_document(parse_json_file(file, "timing"), file.string());
}

}  // namespace vprbench::results
