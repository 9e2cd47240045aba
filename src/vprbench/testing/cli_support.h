#pragma once
// Running the real `vprbench` binary from tests, and the small datasets those tests feed it.
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include <sys/types.h>

namespace vprbench::testing {

struct CliResult {
  int status;       // exit status; -1 when killed by a signal
  std::string err;  // everything written to stderr
  std::string out;  // everything written to stdout (run_cli_with_stdout only)
};

// Runs `vprbench ARGS` (ARGS is shell syntax), stdout discarded, stderr captured through a file in `scratch`.
CliResult run_cli(const std::string& args, const std::filesystem::path& scratch);

// The same, keeping stdout too (through a second file in `scratch`).
CliResult run_cli_with_stdout(const std::string& args, const std::filesystem::path& scratch);

// Starts `vprbench ARGS` (shell syntax, as run_cli takes it) in the background, stdout discarded, stderr into
// `err`; returns its PID (the vprbench process itself).
pid_t spawn_cli(const std::string& args, const std::filesystem::path& err);

// Sends `signal` to `pid` once `ready()` holds (asked every 50 ms, for at most 60 s) and waits for it to end.
// Returns its exit status; -1 when it was not ready in time (it is then killed) or did not exit normally, and -2
// when it had already ended before it was ready.
int interrupt_when(pid_t pid, const std::function<bool()>& ready, int signal);

void write_text(const std::filesystem::path& file, const std::string& text);
// The whole file as text ("" when it cannot be read).
std::string read_text(const std::filesystem::path& file);

// A tiny dataset of n queries and n refs (plain 8x8 images), ground truth q -> q, in ground_truth.csv.
std::filesystem::path make_dataset(const std::filesystem::path& root, int n, bool with_images = true);

// A q x r float64 similarity matrix with the diagonal best (1.0); `nan_at` puts `special` (NaN unless
// given) at that flat index.
std::filesystem::path write_scores(const std::filesystem::path& file, std::size_t q, std::size_t r, double nan_at = -1,
                                   double special = std::nan(""));

}  // namespace vprbench::testing
