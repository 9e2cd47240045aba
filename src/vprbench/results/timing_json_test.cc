// timing.json and timing.csv: a document written and read back field for field, the strict reader's one-line
// errors naming the file and the field, and the CSV's tidy rows.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "vprbench/results/timing_csv.h"
#include "vprbench/results/timing_json.h"
#include "vprbench/testing/cli_support.h"
#include "vprbench/testing/test_support.h"

namespace vprbench {
namespace {

results::TimingDocument timing_sample_document() {
  results::TimingDocument d;
  d.vprbench_version = "1.2.3";
  d.created_utc = "2026-12-16T09:00:00Z";
  d.command = "vprbench timing --dims 4 --dtype float32 --out x";
  d.machine.hostname = "host";
  d.machine.os = "Linux";
  d.machine.cpu_model = "AMD EPYC";
  d.machine.logical_cores = 2;
  d.machine.cache = "1024 KB";
  d.machine.blas_library = "/usr/lib/libopenblas.so";
  d.machine.blas_core = "Zen";
  d.machine.blas_config = "OpenBLAS 0.3.21";
  d.machine.blas_threads = 2;
  d.machine.opencv_version = "4.6.0";
  d.machine.dnn_backends = {"opencv/cpu"};
  d.machine.load_before = "1.00 0.50 0.25";
  d.machine.load_after = "2.00 1.00 0.50";
  d.dataset = "corridor";
  d.method = "streamed";
  d.complete = true;
  results::TimingRun run;
  run.technique = "hog, big";  // a comma, so the CSV quotes it
  run.spec = "hog:size=512";
  run.dims = 35721;
  run.dtype = "float32";
  run.descriptor_bytes = 142884;
  run.encode_s = 0.02;
  run.match_s_per_pair = 1.5e-5;
  run.encode_method = "e";
  run.match_method = "m";
  run.descriptors = "111 real";
  run.block_descriptors = 7000;
  run.block_bytes = 1000000000;
  run.notes = {"a note"};
  for (const std::size_t z : {100, 1000}) {
    results::TimingPoint p;
    p.z = z;
    p.distinct = z;
    p.real = 100;
    p.samples_s = {0.1, 0.3, 0.2};
    p.cpu_samples_s = {0.1, 0.2, 0.2};
    p.cpu_median_s = 0.2;
    p.median_s = 0.2;
    p.min_s = 0.1;
    p.max_s = 0.3;
    p.model_s = 0.02 + static_cast<double>(z) * 1.5e-5;
    p.ratio = p.median_s / p.model_s;
    run.points.push_back(p);
  }
  d.runs.push_back(run);
  results::TimingRun dot = run;
  dot.technique = "dot4-float32";
  dot.encode_s = std::nullopt;
  dot.backend = "";
  d.runs.push_back(dot);
  return d;
}

TEST(TimingJson, RoundTripsEveryField) {
  testing::TempDir dir;
  const auto written = timing_sample_document();
  results::write_timing_json(written, dir.path() / "timing.json");
  const auto read = results::read_timing_json(dir.path() / "timing.json");
  EXPECT_EQ(read.vprbench_version, "1.2.3");
  EXPECT_EQ(read.command, written.command);
  EXPECT_EQ(read.machine.cpu_model, "AMD EPYC");
  EXPECT_EQ(read.machine.logical_cores, 2u);
  EXPECT_EQ(read.machine.blas_core, "Zen");
  EXPECT_EQ(read.machine.dnn_backends, std::vector<std::string>{"opencv/cpu"});
  EXPECT_TRUE(read.machine.dnn_cpu_only);
  EXPECT_EQ(read.machine.load_after, "2.00 1.00 0.50");
  EXPECT_EQ(read.dataset, "corridor");
  EXPECT_TRUE(read.complete);
  ASSERT_EQ(read.runs.size(), 2u);
  EXPECT_EQ(read.runs[0].technique, "hog, big");
  EXPECT_EQ(*read.runs[0].encode_s, 0.02);
  EXPECT_FALSE(read.runs[1].encode_s);
  EXPECT_EQ(read.runs[0].block_bytes, 1000000000u);
  EXPECT_EQ(read.runs[0].notes, std::vector<std::string>{"a note"});
  ASSERT_EQ(read.runs[0].points.size(), 2u);
  EXPECT_EQ(read.runs[0].points[1].z, 1000u);
  EXPECT_EQ(read.runs[0].points[1].samples_s, (std::vector<double>{0.1, 0.3, 0.2}));
  EXPECT_EQ(read.runs[0].points[1].ratio, written.runs[0].points[1].ratio);
  EXPECT_EQ(read.runs[0].points[1].cpu_samples_s, (std::vector<double>{0.1, 0.2, 0.2}));
  EXPECT_EQ(read.runs[0].points[1].cpu_median_s, 0.2);
  EXPECT_EQ(read.find("dot4-float32", "")->technique, "dot4-float32");
  EXPECT_EQ(read.find("HOG", "hog:size=512")->technique, "hog, big") << "falls back to the spec";
  EXPECT_EQ(read.find("x", "y"), nullptr);
}

TEST(TimingJson, ReaderNamesTheFileAndTheField) {
  testing::TempDir dir;
  const auto file = dir.path() / "timing.json";
  results::write_timing_json(timing_sample_document(), file);
  nlohmann::json root;
  std::ifstream(file) >> root;
  const auto broken = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json copy = root;
    edit(copy);
    testing::write_text(file, copy.dump());
    return testing::error_of([&] { results::read_timing_json(file); });
  };
  EXPECT_EQ(broken([](auto& j) { j["runs"][0]["points"][1].erase("median_s"); }),
            file.string() + ": runs[0].points[1]: missing \"median_s\"");
  EXPECT_EQ(broken([](auto& j) { j["runs"][1]["points"][0]["z"] = "ten"; }),
            file.string() + ": runs[1].points[0].z: expected a non-negative integer");
  EXPECT_EQ(broken([](auto& j) { j["runs"][0]["points"][1]["z"] = 50; }),
            file.string() + ": runs[0].points[1].z: map sizes must increase");
  EXPECT_EQ(broken([](auto& j) { j["runs"][0]["points"][0]["repeats"] = 2; }),
            file.string() + ": runs[0].points[0].repeats: says 2 but \"samples_s\" holds 3");
  EXPECT_EQ(broken([](auto& j) { j["runs"][0]["points"][0]["cpu_samples_s"] = {0.1}; }),
            file.string() + ": runs[0].points[0].cpu_samples_s: holds 1 values, \"samples_s\" 3");
  EXPECT_EQ(broken([](auto& j) { j["machine"].erase("blas_core"); }),
            file.string() + ": machine: missing \"blas_core\"");
  EXPECT_EQ(broken([](auto& j) { j["format"] = "vprbench-results"; }),
            file.string() + ": format: \"vprbench-results\" is not \"vprbench-timing\"");
  EXPECT_EQ(broken([](auto& j) { j["runs"][1]["technique"] = "hog, big"; }),
            file.string() + ": runs[1].technique: \"hog, big\" appears twice");
  testing::write_text(file, "{");
  EXPECT_NE(testing::error_of([&] { results::read_timing_json(file); }).find("not valid JSON"), std::string::npos);
}

TEST(TimingCsv, RoundTripsTheTidyRows) {
  testing::TempDir dir;
  const auto file = dir.path() / "timing.csv";
  const auto doc = timing_sample_document();
  results::write_timing_csv(doc, file);
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "technique,z,measured_s_median,measured_s_min,measured_s_max,model_s,ratio,repeats,distinct,real,"
            "cpu_s_median");
  const auto rows = results::read_timing_csv(file);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].technique, "hog, big");
  EXPECT_EQ(rows[1].z, 1000u);
  EXPECT_EQ(rows[1].median_s, 0.2);
  EXPECT_EQ(rows[1].min_s, 0.1);
  EXPECT_EQ(rows[1].max_s, 0.3);
  EXPECT_EQ(rows[1].model_s, doc.runs[0].points[1].model_s);
  EXPECT_EQ(rows[1].ratio, doc.runs[0].points[1].ratio);
  EXPECT_EQ(rows[1].repeats, 3u);
  EXPECT_EQ(rows[1].cpu_median_s, 0.2);
  EXPECT_EQ(rows[3].technique, "dot4-float32");
  testing::write_text(file, "technique,z\nhog,1\n");
  EXPECT_NE(testing::error_of([&] { results::read_timing_csv(file); }).find(":1: expected 11 fields"),
            std::string::npos);
}

}  // namespace
}  // namespace vprbench
