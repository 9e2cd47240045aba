// libvprbench_http.so: the one file linking libcurl (http_transfer_plugin_api.h). One transfer of a URL into a
// part file, resumed from the file's size with a Range request; http_fetch.cc decides what to do next.
#include <curl/curl.h>

#include <cstdio>
#include <memory>

#include "vprbench/catalogue/http_transfer_plugin_api.h"

namespace vprbench::catalogue {
namespace {

// The state of one transfer, shared with libcurl's callbacks.
struct Transfer {
  CURL* curl = nullptr;
  std::FILE* out = nullptr;
  const HttpTransferRequest* request = nullptr;
  bool checked_status = false;
  bool restarted = false;  // the server sent the whole file (200), so the file began again at zero
  std::string write_error;
};

std::size_t transfer_write(char* data, std::size_t size, std::size_t count, void* user) {
  auto& t = *static_cast<Transfer*>(user);
  const std::size_t bytes = size * count;
  if (!t.checked_status) {
    t.checked_status = true;
    long status = 0;
    curl_easy_getinfo(t.curl, CURLINFO_RESPONSE_CODE, &status);
    if (t.request->offset > 0 && status == 200) {
      // The server ignored the Range header: what comes is the whole file (libcurl usually stops first, with
      // CURLE_RANGE_ERROR, handled below).
      t.out = std::freopen(t.request->part_file.c_str(), "wb", t.out);
      if (!t.out) {
        t.write_error = t.request->part_file + ": cannot restart the partial file";
        return 0;
      }
      t.restarted = true;
    }
  }
  if (std::fwrite(data, 1, bytes, t.out) != bytes) {
    t.write_error = t.request->part_file + ": write failed (disk full?)";
    return 0;
  }
  return bytes;
}

int transfer_progress(void* user, curl_off_t total, curl_off_t now, curl_off_t, curl_off_t) {
  auto& t = *static_cast<Transfer*>(user);
  if (!t.request->on_progress || total <= 0) return 0;
  const std::uint64_t base = t.restarted ? 0 : t.request->offset;
  t.request->on_progress(t.request->user, base + static_cast<std::uint64_t>(total),
                         base + static_cast<std::uint64_t>(now));
  return 0;
}

bool transfer_interrupted(CURLcode code) {
  return code == CURLE_PARTIAL_FILE || code == CURLE_RECV_ERROR || code == CURLE_SEND_ERROR ||
         code == CURLE_OPERATION_TIMEDOUT || code == CURLE_GOT_NOTHING;
}

void transfer(const HttpTransferRequest& request, HttpTransferResult* result) {
  using Outcome = HttpTransferResult::Outcome;
  static const bool global_ok = curl_global_init(CURL_GLOBAL_DEFAULT) == CURLE_OK;
  if (!global_ok) {
    result->error = "libcurl: global initialisation failed";
    return;
  }
  Transfer t;
  t.request = &request;
  t.out = std::fopen(request.part_file.c_str(), "ab");
  if (!t.out) {
    result->error = request.part_file + ": cannot open the partial download for writing";
    return;
  }
  std::unique_ptr<CURL, decltype(&curl_easy_cleanup)> curl(curl_easy_init(), &curl_easy_cleanup);
  if (!curl) {
    std::fclose(t.out);
    result->error = request.url + ": libcurl could not start a transfer";
    return;
  }
  t.curl = curl.get();
  char curl_error[CURL_ERROR_SIZE] = "";
  curl_easy_setopt(curl.get(), CURLOPT_URL, request.url.c_str());
  curl_easy_setopt(curl.get(), CURLOPT_ERRORBUFFER, curl_error);
  curl_easy_setopt(curl.get(), CURLOPT_PROTOCOLS_STR, "http,https,file");
  curl_easy_setopt(curl.get(), CURLOPT_REDIR_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(curl.get(), CURLOPT_FOLLOWLOCATION, 1L);
  curl_easy_setopt(curl.get(), CURLOPT_FAILONERROR, 1L);
  curl_easy_setopt(curl.get(), CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(curl.get(), CURLOPT_CONNECTTIMEOUT, request.connect_timeout_s);
  curl_easy_setopt(curl.get(), CURLOPT_LOW_SPEED_LIMIT, 1L);
  curl_easy_setopt(curl.get(), CURLOPT_LOW_SPEED_TIME, request.stall_timeout_s);
  curl_easy_setopt(curl.get(), CURLOPT_USERAGENT, "vprbench-download");
  curl_easy_setopt(curl.get(), CURLOPT_WRITEFUNCTION, transfer_write);
  curl_easy_setopt(curl.get(), CURLOPT_WRITEDATA, &t);
  curl_easy_setopt(curl.get(), CURLOPT_XFERINFOFUNCTION, transfer_progress);
  curl_easy_setopt(curl.get(), CURLOPT_XFERINFODATA, &t);
  curl_easy_setopt(curl.get(), CURLOPT_NOPROGRESS, 0L);
  if (request.offset > 0)
    curl_easy_setopt(curl.get(), CURLOPT_RESUME_FROM_LARGE, static_cast<curl_off_t>(request.offset));
  const CURLcode code = curl_easy_perform(curl.get());
  long status = 0;
  curl_easy_getinfo(curl.get(), CURLINFO_RESPONSE_CODE, &status);
  const bool closed = t.out && std::fclose(t.out) == 0;
  if (!t.write_error.empty()) {
    result->error = t.write_error;
    return;
  }
  if (!closed) {
    result->error = request.part_file + ": write failed when closing the partial download";
    return;
  }
  result->reason = curl_error[0] ? curl_error : curl_easy_strerror(code);
  if (code == CURLE_HTTP_RETURNED_ERROR) result->reason = "HTTP status " + std::to_string(status);
  if (code == CURLE_OK)
    result->outcome = Outcome::kDone;
  else if (code == CURLE_HTTP_RETURNED_ERROR && status == 416 && request.offset > 0)
    result->outcome = Outcome::kRangeNotSatisfiable;
  else if (code == CURLE_RANGE_ERROR && request.offset > 0)
    result->outcome = Outcome::kRangeIgnored;
  else if (transfer_interrupted(code))
    result->outcome = Outcome::kInterrupted;
  else
    result->outcome = Outcome::kFailed;
}

}  // namespace
}  // namespace vprbench::catalogue

extern "C" const vprbench::catalogue::HttpPluginApi* vprbench_http_plugin_api() {
  static const vprbench::catalogue::HttpPluginApi api{vprbench::catalogue::kHttpPluginAbi,
                                                      vprbench::catalogue::transfer};
  return &api;
}
