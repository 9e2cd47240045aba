#pragma once
// The record of `vprbench timing`: for every technique, the retrieval time t_R(Z) of one query against maps of
// Z references, measured (median, min, max over repeats) beside the model t_e + Z t_m, and the machine it was
// measured on. analysis/retrieval_timing fills it, results/timing_json and results/timing_csv write and read
// it, report/timing_section and the eval report's platform-speed figure draw it.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace vprbench::results {

// One map size.
struct TimingPoint {
  std::size_t z = 0;              // map size (references matched)
  std::size_t distinct = 0;       // distinct descriptors streamed: min(Z, the block's size)
  std::size_t real = 0;           // of those, encoded from the dataset's images (the rest synthetic)
  std::vector<double> samples_s;  // t_R of each repeat, in the order run
  double median_s = 0, min_s = 0, max_s = 0;
  // The CPU time of the retrieving thread in each repeat (CLOCK_THREAD_CPUTIME_ID): the wall time less the time
  // the thread waited to be scheduled (memory stalls count), for judging wall times on a shared, loaded machine.
  std::vector<double> cpu_samples_s;
  double cpu_median_s = 0;
  double model_s = 0;  // t_e + Z t_m
  double ratio = 0;    // median_s / model_s
};

// One technique (on one DNN backend where it has a network).
struct TimingRun {
  std::string technique;  // display name, unique in the document ("hog", "cnn@opencv/cpu", "dot4096")
  std::string spec;       // the technique's full spec; "dims=4096,dtype=float32" for a synthetic dot technique
  std::string backend;    // DNN backend/target ("opencv/cpu"); empty when the technique has no network
  std::size_t dims = 0;
  std::string dtype;
  std::size_t descriptor_bytes = 0;
  std::optional<double> encode_s;     // t_e (null: no encoder, e.g. a precomputed technique)
  double match_s_per_pair = 0;        // t_m
  std::string encode_method;          // how t_e was measured, in words
  std::string match_method;           // how t_m was measured, in words
  std::string descriptors;            // where the streamed descriptors came from, in words
  std::size_t block_descriptors = 0;  // descriptors in the streamed block
  std::size_t block_bytes = 0;
  std::vector<TimingPoint> points;  // increasing z
  std::vector<std::string> notes;
};

// The machine, as far as it bears on the times.
struct TimingMachine {
  std::string hostname, os;
  std::string cpu_model;
  unsigned logical_cores = 0;
  std::string cache;         // the largest cache known, and where from ("L3 32768K (sysfs)", ...)
  int threads_used = 1;      // threads the timed retrieval ran on
  std::string blas_library;  // the shared object providing cblas (path), or what is known
  std::string blas_core;     // OpenBLAS core type (openblas_get_corename)
  std::string blas_config;   // openblas_get_config
  int blas_threads = 0;      // OpenBLAS's own thread count outside the timed scope
  std::string opencv_version;
  std::vector<std::string> dnn_backends;  // "opencv/cpu", "opencv/opencl", "cuda/cuda", ...
  bool dnn_cpu_only = true;               // no DNN backend/target other than OpenCV's CPU one
  std::string load_before, load_after;    // /proc/loadavg at the start and the end
};

struct TimingDocument {
  std::string vprbench_version, created_utc, command;
  TimingMachine machine;
  std::string dataset;  // the dataset whose images gave the real descriptors; empty for none
  std::string method;   // the measurement method and memory bound, in words (also in docs/timing.md)
  bool complete = false;
  std::vector<TimingRun> runs;

  // The run of that technique name, else the first run whose spec is `spec`; null if none.
  const TimingRun* find(const std::string& name, const std::string& spec) const;
};

// The model of VPR-Bench: t_R = t_e + Z t_m (t_e = 0 when unknown).
double modelled_retrieval_s(std::optional<double> encode_s, double match_s_per_pair, double z);

// The measured t_R at map size z, interpolated linearly in log t_R against log Z between the two measured sizes
// around it; nothing when z lies outside the measured range (or the run has no points).
std::optional<double> measured_retrieval_s(const TimingRun& run, double z);

}  // namespace vprbench::results
