// libFuzzer target for the CSV ground-truth reader (dataset/formats/csv_ground_truth.cc), reached the way
// the pipeline reaches it: load_ground_truth_file on a file named ground_truth.csv, through the format
// table. Any input must end in a GroundTruth or a vprbench::Error; another exception, a sanitizer report, a
// leak, a timeout, or a result that breaks the loader's promises (sorted, unique, in-range lists; emptied
// queries are true negatives) is a bug. See fuzz/README.md.
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "vprbench/core/error.h"
#include "vprbench/dataset/ground_truth.h"

namespace {

namespace fs = std::filesystem;

// The reader takes a path, so each input goes through one file, rewritten per run; /dev/shm keeps that
// off the disk. The folder is per process so parallel jobs (-jobs=N) do not share it, and is removed at
// exit by the destructor (an atexit handler would run after the static path it needs is gone).
struct ScratchFile {
  fs::path dir, file;
  ScratchFile() {
    std::error_code ec;
    const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
    dir = base / ("vprbench_csv_fuzz." + std::to_string(getpid()));
    fs::create_directories(dir);
    file = dir / "ground_truth.csv";
  }
  ~ScratchFile() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

const fs::path& scratch_file() {
  static const ScratchFile scratch;
  return scratch.file;
}

// Stops the run on a broken promise, so libFuzzer saves the input.
void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "csv_ground_truth_fuzz: broken invariant: %s\n", what);
  std::abort();
}

void check(const vprbench::GroundTruth& gt, const vprbench::GroundTruthLoadReport& report, std::size_t num_refs) {
  require(gt.num_queries() > 0, "a loaded ground truth lists queries");
  for (const auto& refs : gt.refs) {
    require(std::is_sorted(refs.begin(), refs.end()), "lists are sorted");
    require(std::adjacent_find(refs.begin(), refs.end()) == refs.end(), "lists are unique");
    for (const int r : refs) require(r >= 0 && (num_refs == 0 || static_cast<std::size_t>(r) < num_refs), "in range");
  }
  require(std::is_sorted(report.emptied_queries.begin(), report.emptied_queries.end()), "emptied queries in order");
  for (const std::size_t q : report.emptied_queries)
    require(q < gt.num_queries() && gt.is_true_negative(q), "an emptied query is a true negative");
  require(report.emptied_queries.size() <= report.dropped_out_of_range, "each emptied query dropped a ref");
  require(vprbench::ground_truth_cleaning_warning(report, num_refs).empty() == (report.dropped_out_of_range == 0),
          "the warning appears exactly when refs were dropped");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path& file = scratch_file();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  // Map size unknown (ground truth alone) and known (small, so mutated indices fall on both sides of it).
  for (const std::size_t num_refs : {std::size_t{0}, std::size_t{7}}) {
    try {
      vprbench::GroundTruthLoadReport report;
      const vprbench::GroundTruth gt = vprbench::load_ground_truth_file(file, num_refs, &report);
      check(gt, report, num_refs);
    } catch (const vprbench::Error&) {
    }
  }
  return 0;
}
