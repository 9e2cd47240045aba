#include "vprbench/catalogue/http_fetch.h"

#include <curl/curl.h>

#include <cstdio>
#include <memory>
#include <optional>

#include "vprbench/core/error.h"
#include "vprbench/core/progress.h"

namespace vprbench::catalogue {

namespace fs = std::filesystem;

namespace {

void curl_global_once() {
  static const bool done = [] {
    if (curl_global_init(CURL_GLOBAL_DEFAULT) != CURLE_OK) throw Error("libcurl: global initialisation failed");
    return true;
  }();
  (void)done;
}

// The state of one attempt, shared with libcurl's callbacks.
struct FetchAttempt {
  CURL* curl = nullptr;
  std::FILE* out = nullptr;
  fs::path file;
  std::uint64_t offset = 0;  // bytes in the file when the attempt began
  bool checked_status = false;
  bool restarted = false;  // the server sent the whole file (200), so the file began again at zero
  std::uint64_t written = 0;
  std::string write_error;
  const FetchOptions* options = nullptr;
  std::optional<Progress> progress;
  std::size_t progress_kib = 0;
};

std::size_t fetch_write_callback(char* data, std::size_t size, std::size_t count, void* user) {
  auto& attempt = *static_cast<FetchAttempt*>(user);
  const std::size_t bytes = size * count;
  if (!attempt.checked_status) {
    attempt.checked_status = true;
    long status = 0;
    curl_easy_getinfo(attempt.curl, CURLINFO_RESPONSE_CODE, &status);
    if (attempt.offset > 0 && status == 200) {
      // The server ignored the Range header: what comes is the whole file (libcurl usually stops first, with
      // CURLE_RANGE_ERROR, handled below).
      attempt.out = std::freopen(attempt.file.c_str(), "wb", attempt.out);
      if (!attempt.out) {
        attempt.write_error = attempt.file.string() + ": cannot restart the partial file";
        return 0;
      }
      attempt.restarted = true;
    }
  }
  if (std::fwrite(data, 1, bytes, attempt.out) != bytes) {
    attempt.write_error = attempt.file.string() + ": write failed (disk full?)";
    return 0;
  }
  attempt.written += bytes;
  return bytes;
}

int fetch_progress_callback(void* user, curl_off_t total, curl_off_t now, curl_off_t, curl_off_t) {
  auto& attempt = *static_cast<FetchAttempt*>(user);
  if (!attempt.options->progress || total <= 0) return 0;
  const std::uint64_t base = attempt.restarted ? 0 : attempt.offset;
  if (!attempt.progress) {
    attempt.progress.emplace(attempt.options->progress_label, "KiB", static_cast<std::size_t>((base + total) / 1024),
                             ProgressStyle::for_stderr(true));
    attempt.progress->advance(static_cast<std::size_t>(base / 1024));
    attempt.progress_kib = static_cast<std::size_t>(base / 1024);
  }
  const auto kib = static_cast<std::size_t>((base + static_cast<std::uint64_t>(now)) / 1024);
  if (kib > attempt.progress_kib) {
    attempt.progress->advance(kib - attempt.progress_kib);
    attempt.progress_kib = kib;
  }
  return 0;
}

bool curl_code_is_interruption(CURLcode code) {
  return code == CURLE_PARTIAL_FILE || code == CURLE_RECV_ERROR || code == CURLE_SEND_ERROR ||
         code == CURLE_OPERATION_TIMEDOUT || code == CURLE_GOT_NOTHING;
}

std::uint64_t file_size_or_zero(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  return ec ? 0 : static_cast<std::uint64_t>(size);
}

}  // namespace

FetchResult fetch_resumable(const std::string& url, const fs::path& part_file, const FetchOptions& options) {
  curl_global_once();
  const auto note = [&](const std::string& line) {
    if (options.note)
      options.note(line);
    else
      std::fprintf(stderr, "%s\n", line.c_str());
  };
  FetchResult result;
  for (int attempt_number = 1;; ++attempt_number) {
    FetchAttempt attempt;
    attempt.file = part_file;
    attempt.offset = file_size_or_zero(part_file);
    attempt.options = &options;
    attempt.out = std::fopen(part_file.c_str(), "ab");
    if (!attempt.out) throw Error(part_file.string() + ": cannot open the partial download for writing");
    std::unique_ptr<CURL, decltype(&curl_easy_cleanup)> curl(curl_easy_init(), &curl_easy_cleanup);
    if (!curl) {
      std::fclose(attempt.out);
      throw Error(url + ": libcurl could not start a transfer");
    }
    attempt.curl = curl.get();
    char curl_error[CURL_ERROR_SIZE] = "";
    curl_easy_setopt(curl.get(), CURLOPT_URL, url.c_str());
    curl_easy_setopt(curl.get(), CURLOPT_ERRORBUFFER, curl_error);
    curl_easy_setopt(curl.get(), CURLOPT_PROTOCOLS_STR, "http,https,file");
    curl_easy_setopt(curl.get(), CURLOPT_REDIR_PROTOCOLS_STR, "http,https");
    curl_easy_setopt(curl.get(), CURLOPT_FOLLOWLOCATION, 1L);
    curl_easy_setopt(curl.get(), CURLOPT_FAILONERROR, 1L);
    curl_easy_setopt(curl.get(), CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(curl.get(), CURLOPT_CONNECTTIMEOUT, options.connect_timeout_s);
    curl_easy_setopt(curl.get(), CURLOPT_LOW_SPEED_LIMIT, 1L);
    curl_easy_setopt(curl.get(), CURLOPT_LOW_SPEED_TIME, options.stall_timeout_s);
    curl_easy_setopt(curl.get(), CURLOPT_USERAGENT, "vprbench-download");
    curl_easy_setopt(curl.get(), CURLOPT_WRITEFUNCTION, fetch_write_callback);
    curl_easy_setopt(curl.get(), CURLOPT_WRITEDATA, &attempt);
    curl_easy_setopt(curl.get(), CURLOPT_XFERINFOFUNCTION, fetch_progress_callback);
    curl_easy_setopt(curl.get(), CURLOPT_XFERINFODATA, &attempt);
    curl_easy_setopt(curl.get(), CURLOPT_NOPROGRESS, 0L);
    if (attempt.offset > 0) {
      curl_easy_setopt(curl.get(), CURLOPT_RESUME_FROM_LARGE, static_cast<curl_off_t>(attempt.offset));
      if (attempt.offset > result.resumed_from) result.resumed_from = attempt.offset;
    }
    const CURLcode code = curl_easy_perform(curl.get());
    long status = 0;
    curl_easy_getinfo(curl.get(), CURLINFO_RESPONSE_CODE, &status);
    const bool closed = attempt.out && std::fclose(attempt.out) == 0;
    if (attempt.progress && code == CURLE_OK) attempt.progress->finish();
    attempt.progress.reset();
    result.attempts = attempt_number;
    if (!attempt.write_error.empty()) throw Error(attempt.write_error);
    if (!closed) throw Error(part_file.string() + ": write failed when closing the partial download");
    if (code == CURLE_OK) {
      result.bytes = file_size_or_zero(part_file);
      return result;
    }
    if (code == CURLE_HTTP_RETURNED_ERROR && status == 416 && attempt.offset > 0) {
      // The range starts at or past the end: the partial file already holds everything.
      result.bytes = attempt.offset;
      return result;
    }
    if (code == CURLE_RANGE_ERROR && attempt.offset > 0 && attempt_number < options.max_attempts) {
      // libcurl stops when the answer to a Range request is the whole file (200): begin again from byte 0.
      std::error_code ec;
      fs::remove(part_file, ec);
      std::string line = "download: ";
      line.append(url).append(": the server ignores Range requests; starting again from byte 0");
      note(line);
      continue;
    }
    std::string reason = curl_error[0] ? curl_error : curl_easy_strerror(code);
    if (code == CURLE_HTTP_RETURNED_ERROR) reason = std::string("HTTP status ").append(std::to_string(status));
    if (curl_code_is_interruption(code) && attempt_number < options.max_attempts) {
      std::string line = "download: ";
      line.append(url).append(": interrupted after ").append(std::to_string(file_size_or_zero(part_file)));
      line.append(" bytes (").append(reason).append("); resuming (attempt ").append(std::to_string(attempt_number + 1));
      line.append(" of ").append(std::to_string(options.max_attempts)).append(")");
      note(line);
      continue;
    }
    std::string message = url;
    message.append(": download failed (").append(reason).append(")");
    if (curl_code_is_interruption(code))
      message.append(" after ").append(std::to_string(attempt_number)).append(" attempts; run again to resume");
    throw Error(message);
  }
}

}  // namespace vprbench::catalogue
