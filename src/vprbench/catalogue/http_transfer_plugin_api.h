#pragma once
// The boundary between vprbench and its HTTP plugin (libvprbench_http.so, http_transfer_plugin.cc). libcurl brings
// some twenty shared libraries (GnuTLS, Kerberos, LDAP, SSH, ...) that would cost every command about 10 ms of
// start-up, while only `vprbench download` fetches anything. So it is linked into the plugin alone, which
// http_fetch.cc dlopens on the first download. The plugin makes one transfer; the resuming, the notes and the
// progress line stay in http_fetch.cc. Both sides are built by the same CMake project with the same compiler, so
// std::string crosses the boundary as it is; no exception does.
#include <cstdint>
#include <string>

namespace vprbench::catalogue {

// Bumped whenever the structs below change, so that a stale plugin is refused rather than called.
inline constexpr int kHttpPluginAbi = 1;
inline constexpr const char* kHttpPluginFile = "libvprbench_http.so";

struct HttpTransferRequest {
  std::string url;
  std::string part_file;     // appended to: the transfer resumes from its size (a Range request)
  std::uint64_t offset = 0;  // the part file's size when the transfer begins
  long connect_timeout_s = 30;
  long stall_timeout_s = 60;
  // Called as bytes arrive, with the whole file's size and the bytes it now holds (both from byte 0); may be null.
  void (*on_progress)(void* user, std::uint64_t total, std::uint64_t now) = nullptr;
  void* user = nullptr;
};

struct HttpTransferResult {
  enum class Outcome {
    kDone,                 // the file is whole
    kRangeNotSatisfiable,  // HTTP 416 to a Range request: the part file already holds everything
    kRangeIgnored,         // the server answered a Range request with the whole file: begin again from byte 0
    kInterrupted,          // the transfer broke off (resumable)
    kFailed,               // anything else
  };
  Outcome outcome = Outcome::kFailed;
  std::string reason;  // libcurl's words, or "HTTP status N"
  // A complete one-line error to stop on, whatever the outcome (the part file could not be opened, written or
  // closed; libcurl could not start): empty when none.
  std::string error;
};

struct HttpPluginApi {
  int abi = kHttpPluginAbi;
  void (*transfer)(const HttpTransferRequest& request, HttpTransferResult* result) = nullptr;
};

}  // namespace vprbench::catalogue

// The plugin's one exported symbol.
extern "C" const vprbench::catalogue::HttpPluginApi* vprbench_http_plugin_api();
