#include "vprbench/cli/run_flags.h"

#include "vprbench/cli/image_flags.h"
#include "vprbench/core/protocol.h"

namespace vprbench::cli {

void RunFlags::apply(RunOptions& options) const {
  options.protocol = parse_protocol(protocol);
  options.threads = threads;
  options.images = images;
  options.cache_dir = cache;
  options.out = out;
  options.mode = output_mode_of(resume, append);
  options.force = force;
  options.write_report = !no_report;
}

namespace {

// "--threads: must be 0 (all cores) or a positive count, got '-3'", instead of CLI11's range dump.
CLI::Validator thread_count_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          std::size_t used = 0;
          const long long n = std::stoll(text, &used);
          if (used == text.size() && n >= 0 && n <= 1 << 16) return {};
        } catch (const std::exception&) {
        }
        return "must be 0 (all cores) or a positive count, got '" + text + "'";
      },
      "0 = all cores");
}

}  // namespace

CLI::Option* add_threads_flag(CLI::App* sub, int& threads) {
  return sub->add_option("--threads", threads, "worker threads (0 = all cores)")
      ->capture_default_str()
      ->check(thread_count_validator());
}

CLI::Option* add_protocol_flag(CLI::App* sub, std::string& protocol) {
  return sub
      ->add_option("--protocol", protocol,
                   "metric definitions: standard (corrected) or vprbench (the original's, quirks included)")
      ->capture_default_str();
}

void add_run_flags(CLI::App* sub, const std::shared_ptr<RunFlags>& flags, unsigned which, const std::string& record,
                   const std::string& files) {
  sub->add_option("--out", flags->out, "output folder of the " + record + " (" + files + ")")->required();
  if (which & kProtocolFlag) add_protocol_flag(sub, flags->protocol);
  if (which & kThreadsFlag) add_threads_flag(sub, flags->threads);
  if (which & kImageFlags) add_image_read_flags(sub, flags->images);
  if (which & kCacheFlag)
    sub->add_option("--cache", flags->cache,
                    "descriptor cache folder: reuse descriptors encoded before (any metric, protocol), write new ones, "
                    "resume a killed encode; refuses incomplete shards of vprbench encode (docs/cache.md)");
  CLI::Option* resume = nullptr;
  if (which & kResumeFlag)
    resume = sub->add_flag("--resume", flags->resume,
                           "finish an interrupted " + record + " in --out: only what is missing is done");
  if (which & kAppendFlag) {
    auto* append = sub->add_flag("--append", flags->append, "add to the complete " + record + " in --out");
    if (resume) resume->excludes(append);
  }
  if (which & kForceFlag) {
    auto* force = sub->add_flag("--force", flags->force, "replace an earlier " + record + " in --out");
    if (resume) resume->excludes(force);
  }
  if (which & kNoReportFlag) sub->add_flag("--no-report", flags->no_report, "do not write report.html");
}

}  // namespace vprbench::cli
