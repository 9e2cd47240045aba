// sweep.json and sweep.csv: a document written and read back is the same document (nulls included), and the
// strict reader refuses a malformed file with one line naming the file and the field.
#include "vprbench/results/sweep_json.h"

#include <fstream>

#include <gtest/gtest.h>

#include "vprbench/results/sweep_csv.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::results {
namespace {

using testing::error_of;
using testing::TempDir;

SweepDocument sample_sweep() {
  SweepDocument d;
  d.vprbench_version = "0.1.0";
  d.created_utc = "2026-12-16T09:00:00Z";
  d.command = "vprbench sweep --dataset d --technique hog --param cell=8,16 --param block=16,32";
  d.machine = {{"hostname", "h"}, {"cores", 2}};
  d.protocol = "standard";
  d.dataset = "corridor";
  d.technique = "hog";
  d.parameters = {"cell", "block"};
  SweepPoint a;
  a.values = {"8", "16"};
  a.run = "hog cell=8 block=16";
  a.spec = "hog:size=512,block=16,stride=8,cell=8,bins=9";
  a.metrics = {0.1, 1.0 / 3};  // AUC-PR, R@1: the sweep's default metrics
  a.dims = 142884;
  a.bytes = 571536;
  a.dtype = "float32";
  a.encode_s = 0.0123;
  a.match_s = 1.5e-7;
  SweepPoint b = a;
  b.values = {"16", "32"};
  b.run = "hog, \"quoted\"";  // a comma and quotes survive the CSV
  b.metrics[0].reset();       // AUC-PR undefined
  b.bytes.reset();
  b.dims.reset();
  b.dtype.clear();
  b.match_s.reset();
  d.points = {a, b};
  return d;
}

void expect_same_point(const SweepPoint& x, const SweepPoint& y) {
  EXPECT_EQ(x.values, y.values);
  EXPECT_EQ(x.run, y.run);
  EXPECT_EQ(x.spec, y.spec);
  EXPECT_EQ(x.metrics, y.metrics);
  EXPECT_EQ(x.dims, y.dims);
  EXPECT_EQ(x.bytes, y.bytes);
  EXPECT_EQ(x.dtype, y.dtype);
  EXPECT_EQ(x.encode_s, y.encode_s);
  EXPECT_EQ(x.match_s, y.match_s);
}

TEST(SweepJson, RoundTripsEveryField) {
  TempDir dir;
  const SweepDocument d = sample_sweep();
  write_sweep_json(d, dir.path() / "sweep.json");
  const SweepDocument r = read_sweep_json(dir.path() / "sweep.json");
  EXPECT_EQ(r.vprbench_version, d.vprbench_version);
  EXPECT_EQ(r.created_utc, d.created_utc);
  EXPECT_EQ(r.command, d.command);
  EXPECT_EQ(r.machine, d.machine);
  EXPECT_EQ(r.protocol, d.protocol);
  EXPECT_EQ(r.dataset, d.dataset);
  EXPECT_EQ(r.technique, d.technique);
  EXPECT_EQ(r.parameters, d.parameters);
  EXPECT_EQ(r.metrics, d.metrics);
  ASSERT_EQ(r.points.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) expect_same_point(r.points[i], d.points[i]);
  EXPECT_EQ(r.parameter(), "cell");
  EXPECT_EQ(r.parameter_label(), "cell / block");
  EXPECT_EQ(SweepDocument::value_label(r.points[1]), "16 / 32");
}

TEST(SweepJson, CsvRoundTripsEveryPoint) {
  TempDir dir;
  const SweepDocument d = sample_sweep();
  write_sweep_csv(d, dir.path() / "sweep.csv");
  std::ifstream in(dir.path() / "sweep.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "run,cell,block,auc_pr,recall_at_1,descriptor_bytes,descriptor_dims,descriptor_dtype,encode_s_per_image,"
            "match_s_per_pair,spec");
  const SweepCsv r = read_sweep_csv(dir.path() / "sweep.csv");
  EXPECT_EQ(r.parameters, d.parameters);
  EXPECT_EQ(r.metrics, d.metrics);
  ASSERT_EQ(r.points.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) expect_same_point(r.points[i], d.points[i]);
}

TEST(SweepJson, StrictReaderNamesTheFileAndTheField) {
  TempDir dir;
  const auto file = dir.path() / "sweep.json";
  const auto with = [&](const std::function<void(nlohmann::json&)>& edit) {
    write_sweep_json(sample_sweep(), file);
    std::ifstream in(file);
    nlohmann::json j = nlohmann::json::parse(in);
    edit(j);
    std::ofstream(file) << j.dump();
    return error_of([&] { read_sweep_json(file); });
  };
  const std::string f = file.string();
  EXPECT_EQ(with([](auto& j) { j["format"] = "x"; }), f + ": format: \"x\" is not \"vprbench-sweep\"");
  EXPECT_EQ(with([](auto& j) { j.erase("technique"); }), f + ": top level: missing \"technique\"");
  EXPECT_EQ(with([](auto& j) { j["points"][1]["auc_pr"] = "high"; }),
            f + ": points[1].auc_pr: expected a number or null");
  EXPECT_EQ(with([](auto& j) { j["points"][0]["values"] = {"8"}; }),
            f + ": points[0].values: holds 1 values for 2 parameters");
  EXPECT_EQ(with([](auto& j) { j["points"][0]["descriptor_bytes"] = -1; }),
            f + ": points[0].descriptor_bytes: expected a non-negative integer or null");
  EXPECT_EQ(with([](auto& j) { j["points"][1]["run"] = j["points"][0]["run"]; }),
            f + ": points[1].run: \"hog cell=8 block=16\" appears twice");
  EXPECT_EQ(with([](auto& j) { j["parameter"] = "block"; }),
            f + ": parameter: is not the first of \"parameters\" (\"cell\")");
  std::ofstream(file) << "{";
  EXPECT_NE(error_of([&] { read_sweep_json(file); }).find(f + ": not valid JSON"), std::string::npos);
}

TEST(SweepJson, CsvReaderNamesTheLine) {
  TempDir dir;
  const auto file = dir.path() / "sweep.csv";
  write_sweep_csv(sample_sweep(), file);
  std::ofstream(file, std::ios::app) << "x,1,2,high,,,,,,,s\n";
  EXPECT_EQ(error_of([&] { read_sweep_csv(file); }), file.string() + ": line 4: \"high\" is not a number");
}

}  // namespace
}  // namespace vprbench::results
