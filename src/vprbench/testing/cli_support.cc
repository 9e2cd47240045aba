#include "vprbench/testing/cli_support.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "vprbench/io/npy.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::testing {

namespace fs = std::filesystem;

CliResult run_cli(const std::string& args, const fs::path& scratch) {
  const fs::path err = scratch / "stderr.txt";
  const std::string command = vprbench_binary() + " " + args + " 2> " + err.string() + " > /dev/null";
  const int raw = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text.str(), {}};
}

CliResult run_cli_with_stdout(const std::string& args, const fs::path& scratch) {
  const fs::path err = scratch / "stderr.txt", out = scratch / "stdout.txt";
  const std::string command = vprbench_binary() + " " + args + " 2> " + err.string() + " > " + out.string();
  const int raw = std::system(command.c_str());
  const auto slurp = [](const fs::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(err), slurp(out)};
}

pid_t spawn_cli(const std::string& args, const fs::path& err) {
  const std::string command = "exec " + vprbench_binary() + " " + args + " 2> " + err.string() + " > /dev/null";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

int interrupt_when(pid_t pid, const std::function<bool()>& ready, int signal) {
  int status = 0;
  for (int i = 0; i < 1200; ++i) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return -2;
    bool now = false;
    try {
      now = ready();
    } catch (const std::exception&) {  // a file read while it is being replaced
    }
    if (now) {
      ::kill(pid, signal);
      if (::waitpid(pid, &status, 0) != pid) return -1;
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

void write_text(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path make_dataset(const fs::path& root, int n, bool with_images) {
  fs::create_directories(root);
  std::string gt = "query,refs\n";
  for (int i = 0; i < n; ++i) gt += std::to_string(i) + "," + std::to_string(i) + "\n";
  write_text(root / "ground_truth.csv", gt);
  if (with_images) {
    fs::create_directories(root / "query");
    fs::create_directories(root / "ref");
    for (int i = 0; i < n; ++i) {
      cv::Mat image(8, 8, CV_8UC3, cv::Scalar(10 * i, 20, 30));
      cv::imwrite((root / "query" / (std::to_string(i) + ".png")).string(), image);
      cv::imwrite((root / "ref" / (std::to_string(i) + ".png")).string(), image);
    }
  }
  return root;
}

fs::path write_scores(const fs::path& file, std::size_t q, std::size_t r, double nan_at, double special) {
  std::vector<double> values(q * r);
  for (std::size_t i = 0; i < q; ++i)
    for (std::size_t j = 0; j < r; ++j) values[i * r + j] = i == j ? 1.0 : 0.1 * static_cast<double>((i + j) % 5);
  if (nan_at >= 0) values[static_cast<std::size_t>(nan_at)] = special;
  write_npy(file, values.data(), {q, r});
  return file;
}

}  // namespace vprbench::testing
