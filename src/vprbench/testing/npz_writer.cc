#include "vprbench/testing/npz_writer.h"

#include <archive.h>
#include <archive_entry.h>

#include <memory>
#include <string>

#include "vprbench/core/error.h"

namespace vprbench::testing {

std::string npy_file_bytes(const std::string& descr, const std::vector<std::size_t>& shape, const void* data,
                           std::size_t bytes) {
  std::string dims;
  for (const auto d : shape) dims += std::to_string(d) + ", ";
  if (shape.size() > 1) dims.resize(dims.size() - 2);  // "(3,)" keeps its comma for 1-d
  if (shape.size() == 1) dims.pop_back();
  std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (" + dims + "), }";
  header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
  header.push_back('\n');
  std::string out("\x93NUMPY\x01\x00", 8);
  out.push_back(static_cast<char>(header.size() & 0xff));
  out.push_back(static_cast<char>(header.size() >> 8));
  out += header;
  out.append(static_cast<const char*>(data), bytes);
  return out;
}

void write_npz(const std::filesystem::path& file, const std::vector<std::pair<std::string, std::string>>& members,
               bool compressed) {
  const auto closer = [](archive* a) { archive_write_free(a); };
  std::unique_ptr<archive, decltype(closer)> writer(archive_write_new(), closer);
  archive* a = writer.get();
  const auto message = [a] {
    const char* text = archive_error_string(a);
    return std::string(text ? text : "unknown libarchive error");
  };
  const auto check = [&](int status, const char* what) {
    if (status != ARCHIVE_OK) throw Error(file.string() + ": " + what + ": " + message());
  };
  check(archive_write_set_format_zip(a), "zip format");
  check(archive_write_set_format_option(a, "zip", "compression", compressed ? "deflate" : "store"), "compression");
  check(archive_write_open_filename(a, file.c_str()), "open");
  for (const auto& [name, bytes] : members) {
    const auto entry_closer = [](archive_entry* e) { archive_entry_free(e); };
    std::unique_ptr<archive_entry, decltype(entry_closer)> entry(archive_entry_new(), entry_closer);
    archive_entry_set_pathname(entry.get(), name.c_str());
    archive_entry_set_filetype(entry.get(), AE_IFREG);
    archive_entry_set_perm(entry.get(), 0644);
    archive_entry_set_size(entry.get(), static_cast<la_int64_t>(bytes.size()));
    check(archive_write_header(a, entry.get()), "member header");
    if (archive_write_data(a, bytes.data(), bytes.size()) != static_cast<la_ssize_t>(bytes.size()))
      throw Error(file.string() + ": writing member " + name + ": " + message());
  }
  check(archive_write_close(a), "close");
}

}  // namespace vprbench::testing
