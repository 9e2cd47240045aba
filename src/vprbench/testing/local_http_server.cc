#include "vprbench/testing/local_http_server.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace vprbench::testing {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPython = "/usr/bin/python3";

// Range: only "bytes=N-" and "bytes=N-M", which is what libcurl's resume sends.
constexpr const char* kServerScript = R"PY(
import http.server, os, sys, threading

root, port_file, log_file = sys.argv[1], sys.argv[2], sys.argv[3]
dropped = set()
lock = threading.Lock()

class Handler(http.server.BaseHTTPRequestHandler):
    protocol_version = "HTTP/1.1"
    def log_message(self, *args):
        pass
    def do_GET(self):
        rng = self.headers.get("Range")
        with lock:
            with open(log_file, "a") as log:
                log.write("GET %s range=%s\n" % (self.path, rng or "none"))
        path = self.path
        drop = path.startswith("/drop/")
        if drop:
            path = path[len("/drop"):]
        if path.startswith("/norange/"):
            path = path[len("/norange"):]
            rng = None
        file = os.path.join(root, path.lstrip("/"))
        if not os.path.isfile(file):
            self.send_response(404)
            self.send_header("Content-Length", "0")
            self.end_headers()
            return
        data = open(file, "rb").read()
        start, end = 0, len(data) - 1
        status = 200
        if rng and rng.startswith("bytes="):
            first, _, last = rng[len("bytes="):].partition("-")
            start = int(first)
            if last:
                end = min(int(last), end)
            if start >= len(data):
                self.send_response(416)
                self.send_header("Content-Range", "bytes */%d" % len(data))
                self.send_header("Content-Length", "0")
                self.end_headers()
                return
            status = 206
        body = data[start:end + 1]
        self.send_response(status)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Accept-Ranges", "bytes")
        if status == 206:
            self.send_header("Content-Range", "bytes %d-%d/%d" % (start, end, len(data)))
        self.end_headers()
        with lock:
            first_time = drop and self.path not in dropped
            if first_time:
                dropped.add(self.path)
        if first_time:
            self.wfile.write(body[:len(body) // 2])
            self.wfile.flush()
            self.close_connection = True
            self.connection.shutdown(2)
            return
        self.wfile.write(body)

server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
with open(port_file + ".tmp", "w") as f:
    f.write(str(server.server_address[1]))
os.rename(port_file + ".tmp", port_file)
server.serve_forever()
)PY";

constexpr const char* kArchiveScript = R"PY(
import hashlib, io, os, random, sys, tarfile

out = sys.argv[1]
random.seed(12)
big = bytes(random.getrandbits(8) for _ in range(256 * 1024))

def add_bytes(tar, name, data):
    info = tarfile.TarInfo(name)
    info.size = len(data)
    info.mode = 0o644
    tar.addfile(info, io.BytesIO(data))

def add_link(tar, name, target, kind):
    info = tarfile.TarInfo(name)
    info.type = kind
    info.linkname = target
    tar.addfile(info)

def folder(tar, name):
    info = tarfile.TarInfo(name)
    info.type = tarfile.DIRTYPE
    info.mode = 0o755
    tar.addfile(info)

with tarfile.open(os.path.join(out, "good.tar.gz"), "w:gz") as tar:
    folder(tar, "query")
    folder(tar, "ref")
    add_bytes(tar, "query/0.txt", b"query zero\n")
    add_bytes(tar, "ref/0.txt", b"ref zero\n")
    add_bytes(tar, "ref/big.bin", big)
    add_link(tar, "ref/link.txt", "../query/0.txt", tarfile.SYMTYPE)
    add_link(tar, "ref/hard.txt", "ref/0.txt", tarfile.LNKTYPE)
good = open(os.path.join(out, "good.tar.gz"), "rb").read()
open(os.path.join(out, "good.tar.gz.sha256"), "w").write(hashlib.sha256(good).hexdigest())
open(os.path.join(out, "truncated.tar.gz"), "wb").write(good[: len(good) * 6 // 10])

def bad(name, build):
    with tarfile.open(os.path.join(out, name), "w:gz") as tar:
        add_bytes(tar, "fine.txt", b"fine\n")
        build(tar)

bad("traversal.tar.gz", lambda tar: add_bytes(tar, "../evil.txt", b"evil\n"))
bad("absolute.tar.gz", lambda tar: add_bytes(tar, os.path.join(os.path.abspath(out), "absolute-evil.txt"), b"evil\n"))
bad("symlink-out.tar.gz", lambda tar: add_link(tar, "sub/link", "../../outside", tarfile.SYMTYPE))
bad("hardlink-out.tar.gz", lambda tar: add_link(tar, "hard", "../outside.txt", tarfile.LNKTYPE))
)PY";

std::string read_whole_file(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

bool LocalHttpServer::available() { return fs::exists(kPython); }

LocalHttpServer::LocalHttpServer(const fs::path& root, const fs::path& scratch) {
  if (!available()) throw std::runtime_error("LocalHttpServer: /usr/bin/python3 is missing");
  const auto script = scratch / "local_http_server.py";
  std::ofstream(script) << kServerScript;
  const auto port_file = scratch / "local_http_server.port";
  log_ = scratch / "local_http_server.log";
  fs::remove(port_file);
  std::ofstream(log_, std::ios::trunc).close();
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("LocalHttpServer: fork failed");
  if (pid_ == 0) {
    execl(kPython, kPython, script.c_str(), root.c_str(), port_file.c_str(), log_.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 200 && !fs::exists(port_file); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!fs::exists(port_file)) {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    throw std::runtime_error("LocalHttpServer: the server did not start within 10 s");
  }
  port_ = std::atoi(read_whole_file(port_file).c_str());
}

LocalHttpServer::~LocalHttpServer() {
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
}

std::string LocalHttpServer::url(const std::string& path) const {
  std::string text = "http://127.0.0.1:";
  text.append(std::to_string(port_)).append("/").append(path);
  return text;
}

std::vector<std::string> LocalHttpServer::requests() const {
  std::vector<std::string> lines;
  std::ifstream in(log_);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_test_archives(const fs::path& dir) {
  fs::create_directories(dir);
  const auto script = dir / "make_archives.py";
  std::ofstream(script) << kArchiveScript;
  std::string command = kPython;
  command.append(" '").append(script.string()).append("' '").append(dir.string()).append("'");
  if (std::system(command.c_str()) != 0) throw std::runtime_error("write_test_archives: " + command + " failed");
}

}  // namespace vprbench::testing
