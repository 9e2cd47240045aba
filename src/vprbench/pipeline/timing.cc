#include "vprbench/pipeline/timing.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <numeric>

#include <opencv2/core/version.hpp>

#include "vprbench/analysis/dot_product_match.h"
#include "vprbench/analysis/retrieval_timing.h"
#include "vprbench/core/error.h"
#include "vprbench/core/file_names.h"
#include "vprbench/core/number_text.h"
#include "vprbench/core/parallel.h"
#include "vprbench/core/protocol.h"
#include "vprbench/core/text_table.h"
#include "vprbench/core/version.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/pipeline/console_cells.h"
#include "vprbench/pipeline/record_folder.h"
#include "vprbench/pipeline/timing_machine.h"
#include "vprbench/report/html_report.h"
#include "vprbench/results/provenance.h"
#include "vprbench/results/timing_csv.h"
#include "vprbench/results/timing_json.h"
#include "vprbench/technique/cnn/dnn_backends.h"
#include "vprbench/technique/registry.h"

namespace vprbench {

namespace fs = std::filesystem;

namespace {

using TimingPipelineClock = std::chrono::steady_clock;

const char* const kTimingMethod =
    "t_R(Z) = wall time, on one thread with OpenCV and BLAS single-threaded, of encoding one query image (none "
    "for a technique given by --dims/--dtype), matching it against Z reference descriptors with the technique's "
    "own match_one, and taking the top-1. The Z references are streamed: one block of distinct descriptors "
    "(at most --block-mb, 1 GiB by default, larger than the last-level cache) is matched pass after pass, then "
    "its first Z mod B, so every pass reads the block from memory again and no more than the block is ever held. "
    "Median, min and max over the repeats. Model: t_e + Z t_m, with t_e the mean single-thread encode time of "
    "the query images and t_m measured as an eval measures it (ImageTechnique: one query against the dataset's "
    "map with match_one, divided by R).";

// One technique to time, built before anything is written.
struct TimingTechnique {
  std::unique_ptr<Technique> built;                // the technique of a spec, timed as encode + match_one
  const ImageTechnique* image = nullptr;           // its encode + match
  std::unique_ptr<analysis::DotProductMatch> dot;  // or a plain dot product (--dims/--dtype), no encoder
  std::string name, spec, backend;
};

std::vector<TimingTechnique> build_timing_techniques(const TimingCommandOptions& options,
                                                     std::vector<std::string>& notes) {
  std::vector<TimingTechnique> out;
  const auto add_dot = [&](const std::string& name, const std::string& spec) {
    TimingTechnique t;
    t.dot = std::make_unique<analysis::DotProductMatch>(*options.dims, options.dtype);
    t.name = name.empty() ? t.dot->name() : name;
    t.spec = spec.empty() ? t.dot->spec() : spec + " (timed as a plain dot product, " + t.dot->spec() + ")";
    out.push_back(std::move(t));
  };
  for (const auto& spec_text : options.techniques) {
    std::unique_ptr<Technique> technique = create_technique(spec_text);
    const ImageTechnique* image = technique->image_technique();
    if (!image) {
      if (!options.dims)
        throw Error("timing: technique '" + spec_text +
                    "' has no encoder or descriptors to time (it reads precomputed scores); give --dims and --dtype "
                    "to time a plain dot-product match of its descriptor shape");
      add_dot(technique->name(), technique->spec());
      continue;
    }
    if (options.dataset.empty())
      throw Error("timing: technique '" + spec_text +
                  "' encodes images: give --dataset (a folder with query/ and ref/ images) for its real descriptors");
    TimingTechnique t;
    t.name = technique->name();
    t.spec = technique->spec();
    t.image = image;
    t.backend = technique->backend();
    // Every other backend the technique can run on (a network's DNN backends), side by side.
    const std::vector<TechniqueVariant> variants = technique->backend_variants();
    t.built = std::move(technique);
    out.push_back(std::move(t));
    const TimingTechnique& first = out.back();
    if (!first.backend.empty() && variants.empty() && !cnn::offers_other_than_cpu())
      notes.push_back(first.name + ": this OpenCV build (" + CV_VERSION +
                      ") offers no DNN backend other than its CPU one, so it is timed on the CPU only");
    const std::string base_name = first.name;
    for (const auto& variant : variants) {
      TimingTechnique v;
      v.built = create_technique(variant.spec);
      v.image = v.built->image_technique();
      v.name = base_name + "@" + variant.backend;
      v.spec = v.built->spec();
      v.backend = variant.backend;
      out.push_back(std::move(v));
    }
  }
  if (options.dims && std::none_of(out.begin(), out.end(), [](const auto& t) { return t.dot != nullptr; }))
    add_dot("", "");
  std::vector<std::string> names;
  for (const auto& t : out) names.push_back(t.name);
  const auto unique = unique_display_names(names);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].name = unique[i];
  return out;
}

// Decoded images (at most `cap`, spread evenly over the list).
std::vector<fs::path> timing_spread_paths(const std::vector<fs::path>& all, std::size_t cap) {
  if (all.size() <= cap) return all;
  std::vector<fs::path> out;
  for (std::size_t i = 0; i < cap; ++i) out.push_back(all[i * all.size() / cap]);
  return out;
}

std::vector<cv::Mat> timing_decode_all(const std::vector<fs::path>& paths, const ImageReadOptions& images) {
  std::vector<cv::Mat> out(paths.size());
  parallel_for_index(paths.size(), 0, [&](std::size_t i) { out[i] = read_image(paths[i], images).bgr; });
  return out;
}

// Encodes on the calling thread with the libraries single-threaded, each image timed: the paper's t_e.
std::vector<Descriptor> timing_encode_timed(const ImageTechnique& technique, const std::vector<cv::Mat>& images,
                                            std::vector<double>* seconds, Progress* progress) {
  ScopedLibraryThreads single(1, 1);
  std::vector<Descriptor> out;
  for (const auto& image : images) {
    const auto t0 = TimingPipelineClock::now();
    out.push_back(technique.encode(image));
    if (seconds) seconds->push_back(std::chrono::duration<double>(TimingPipelineClock::now() - t0).count());
    if (progress) progress->advance();
  }
  return out;
}

void write_timing_record(const results::TimingDocument& document, const fs::path& json_file, const fs::path& csv_file) {
  results::write_timing_json(document, json_file);
  results::write_timing_csv(document, csv_file);
}

}  // namespace

void TimingCommandOptions::check() const {
  if (techniques.empty() && !dims) throw Error("timing: give at least one --technique, or --dims with --dtype");
  if (dims.has_value() != !dtype.empty())
    throw Error(dims ? "timing: --dims needs --dtype (float32 or float64)" : "timing: --dtype needs --dims");
  if (dims && (*dims == 0 || *dims > (std::size_t{1} << 24)))
    throw Error("timing: --dims must be between 1 and 16777216, got " + std::to_string(*dims));
  if (!dtype.empty() && dtype != "float32" && dtype != "float64")
    throw Error("timing: --dtype must be float32 or float64, got '" + dtype + "'");
  RunOptions::check("timing");
  if (map_sizes.empty()) throw Error("timing: --map-sizes: give at least one map size");
  for (std::size_t i = 0; i < map_sizes.size(); ++i) {
    if (map_sizes[i] < 1) throw Error("timing: --map-sizes: each must be at least 1, got 0");
    if (map_sizes[i] > 100'000'000)
      throw Error("timing: --map-sizes: at most 100000000, got " + std::to_string(map_sizes[i]));
    if (i > 0 && map_sizes[i] <= map_sizes[i - 1])
      throw Error("timing: --map-sizes must increase, got " + std::to_string(map_sizes[i - 1]) + " then " +
                  std::to_string(map_sizes[i]));
  }
  if (repeats < 1) throw Error("timing: --repeats must be at least 1, got " + std::to_string(repeats));
  if (block_mb < 1 || block_mb > 8192) throw Error("timing: --block-mb must be between 1 and 8192");
  if (max_queries < 1 || max_refs < 1) throw Error("timing: --max-queries and --max-refs must be at least 1");
  if (!dataset.empty()) {
    std::error_code ec;
    if (!fs::is_directory(dataset, ec)) throw Error(dataset.string() + ": no such dataset folder (--dataset)");
  }
}

TimingSummary run_timing(const TimingCommandOptions& options) {
  options.check();
  std::vector<std::string> backend_notes;
  std::vector<TimingTechnique> techniques = build_timing_techniques(options, backend_notes);
  std::optional<Dataset> dataset;
  if (!options.dataset.empty()) {
    dataset = load_dataset(options.dataset);
    if (!dataset->has_images()) throw Error(options.dataset.string() + ": --dataset has no query/ and ref/ images");
  }

  results::TimingDocument document;
  document.vprbench_version = kVersion;
  document.created_utc = results::utc_timestamp();
  document.command = options.command_line;
  document.machine = pipeline::probe_timing_machine();
  document.dataset = dataset ? dataset->name : "";
  document.method = kTimingMethod;

  pipeline::RecordFolder folder(options.out, options.command_line);
  const fs::path json_file = options.out / "timing.json";
  const fs::path csv_file = options.out / "timing.csv";
  pipeline::RecordFiles files;
  files.command = "timing";
  files.what = "a timing measurement";
  files.main = "timing.json";
  files.beside = {"timing.csv"};
  if (const auto earlier = folder.claim_record(files, options.mode, options.force, &results::read_timing_json)) {
    for (std::size_t i = 0; i < earlier->runs.size(); ++i)
      if (i >= techniques.size() || earlier->runs[i].technique != techniques[i].name)
        throw Error(json_file.string() + ": run " + std::to_string(i + 1) + " there times " +
                    earlier->runs[i].technique +
                    ", which this command does not time there; resume with the command "
                    "that made it: " +
                    earlier->command);
    document.runs = earlier->runs;
  }
  folder.watch_record(
      files,
      [&] {
        document.complete = false;
        write_timing_record(document, json_file, csv_file);
        return "the timings of the " + std::to_string(document.runs.size()) + " finished techniques";
      },
      options.exit_on_interrupt);

  analysis::RetrievalTimingOptions timing;
  timing.map_sizes = options.map_sizes;
  timing.repeats = options.repeats;
  timing.min_repeats = std::min(3, options.repeats);
  timing.budget_s_per_size = options.budget_s_per_size;
  timing.block_bytes = options.block_mb * 1024 * 1024;
  timing.show_progress = options.show_progress;

  std::vector<cv::Mat> query_images, ref_images;
  if (dataset && std::any_of(techniques.begin(), techniques.end(), [](const auto& t) { return t.dot == nullptr; })) {
    query_images = timing_decode_all(timing_spread_paths(dataset->query_images, options.max_queries), options.images);
    ref_images = timing_decode_all(timing_spread_paths(dataset->ref_images, options.max_refs), options.images);
  }
  const ProgressStyle style = ProgressStyle::for_stderr(options.show_progress);
  for (std::size_t i = document.runs.size(); i < techniques.size(); ++i) {
    const TimingTechnique& t = techniques[i];
    const auto start = TimingPipelineClock::now();
    analysis::RetrievalTimingInput input;
    if (t.dot) {
      input.match = [&t](const Descriptor& q, const std::vector<Descriptor>& refs, double* row) {
        t.dot->match_one(q, refs, row);
      };
    } else {
      const Protocol protocol = options.protocol;
      input.match = [&t, protocol](const Descriptor& q, const std::vector<Descriptor>& refs, double* row) {
        t.image->match_one(q, refs, row, protocol);
      };
      input.encode = [&t](const cv::Mat& image) { return t.image->encode(image); };
      input.describe = [&t](const Descriptor& d) { return t.image->describe(d); };
    }
    input.name = t.name;
    input.spec = t.spec;
    input.backend = t.backend;
    if (t.dot) {
      input.synthetic_dims = t.dot->dims();
      input.synthetic_depth = t.dot->depth();
      const std::vector<Descriptor> probe =
          analysis::build_block(input, 8, std::size_t{1} << 30, timing.seed + 1000);  // synthetic queries
      input.queries = probe;
      input.encode_method = "none: a technique given by --dims/--dtype has no encoder (t_e = 0)";
    } else {
      Progress progress(t.name + ": encoding the real descriptors", "images", query_images.size() + ref_images.size(),
                        style);
      std::vector<double> seconds;
      input.queries = timing_encode_timed(*t.image, query_images, &seconds, &progress);
      input.real_refs = timing_encode_timed(*t.image, ref_images, nullptr, &progress);
      progress.finish();
      input.query_images = query_images;
      input.encode_s = std::accumulate(seconds.begin(), seconds.end(), 0.0) / static_cast<double>(seconds.size());
      input.encode_method = "mean single-thread encode time of " + std::to_string(seconds.size()) +
                            " query images of " + dataset->name + " (decode excluded), as an eval measures t_e";
      input.real_source = dataset->name + " ref images";
    }
    results::TimingRun run = analysis::time_retrieval(input, timing);
    for (const auto& note : backend_notes)
      if (note.rfind(t.name + ":", 0) == 0) run.notes.push_back(note);
    folder.write([&] {
      document.runs.push_back(std::move(run));
      // Keep what is finished on disk at every step: a later failure loses nothing already computed.
      write_timing_record(document, json_file, csv_file);
    });
    const double seconds = std::chrono::duration<double>(TimingPipelineClock::now() - start).count();
    std::fprintf(stderr, "[%zu/%zu] %s timed in %.1f s\n", i + 1, techniques.size(), t.name.c_str(), seconds);
  }
  folder.write_last([&] {
    document.machine.load_after = pipeline::load_average_text();
    document.complete = true;
    write_timing_record(document, json_file, csv_file);
  });

  // The table on stdout: Z, measured median (min..max), model, ratio, per technique.
  for (const auto& run : document.runs) {
    std::printf("\n%s (%s, %zu x %s, t_e %s, t_m %s per pair)\n", run.technique.c_str(),
                run.backend.empty() ? "no network" : run.backend.c_str(), run.dims, run.dtype.c_str(),
                run.encode_s ? pipeline::seconds_cell(*run.encode_s).c_str() : "none",
                pipeline::seconds_cell(run.match_s_per_pair).c_str());
    std::vector<std::vector<std::string>> rows{{"Z", "measured t_R (median)", "min", "max", "repeats",
                                                "model t_e + Z t_m", "measured / model", "CPU (median)"}};
    for (const auto& p : run.points)
      rows.push_back({std::to_string(p.z), pipeline::seconds_cell(p.median_s), pipeline::seconds_cell(p.min_s),
                      pipeline::seconds_cell(p.max_s), std::to_string(p.samples_s.size()),
                      pipeline::seconds_cell(p.model_s), fixed_text(p.ratio, 3),
                      pipeline::seconds_cell(p.cpu_median_s)});
    std::printf("%s", text_table(rows, "  ").c_str());
  }
  std::printf("\nmachine: %s, %u cores, BLAS %s (core %s), OpenCV %s, DNN %s; load %s -> %s\n",
              document.machine.cpu_model.c_str(), document.machine.logical_cores, document.machine.blas_library.c_str(),
              document.machine.blas_core.c_str(), document.machine.opencv_version.c_str(),
              document.machine.dnn_cpu_only ? "CPU only" : "CPU and other backends",
              document.machine.load_before.c_str(), document.machine.load_after.c_str());
  std::fflush(stdout);
  if (options.write_report) {
    const ReportOutput report = write_report_files(options.out);
    for (const auto& note : report.notes) std::fprintf(stderr, "vprbench: note: %s\n", note.c_str());
  }
  return {json_file, csv_file, document.runs.size()};
}

}  // namespace vprbench
