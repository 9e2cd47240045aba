#include "vprbench/io/npz.h"

#include <archive.h>
#include <archive_entry.h>

#include <algorithm>
#include <cstdint>
#include <memory>

#include "vprbench/core/error.h"
#include "vprbench/io/printable_text.h"

namespace vprbench {

namespace {

namespace fs = std::filesystem;

struct ArchiveCloser {
  void operator()(archive* a) const { archive_read_free(a); }
};
using ArchiveReader = std::unique_ptr<archive, ArchiveCloser>;

std::string archive_message(archive* a) {
  const char* text = archive_error_string(a);
  return text ? printable_text(text) : std::string("unknown libarchive error");
}

// np.load names a member "x.npy" as "x"; other member names stay as they are.
std::string array_name(const std::string& member) {
  constexpr std::string_view kSuffix = ".npy";
  if (member.size() > kSuffix.size() && member.ends_with(kSuffix))
    return member.substr(0, member.size() - kSuffix.size());
  return member;
}

std::vector<std::uint8_t> read_member(archive* a, const std::string& where) {
  std::vector<std::uint8_t> bytes;
  std::uint8_t chunk[1 << 16];
  while (true) {
    const la_ssize_t n = archive_read_data(a, chunk, sizeof(chunk));
    if (n == 0) break;
    // Also a wrong CRC, a truncated member, or a compression method this libarchive cannot decode.
    if (n < 0) throw Error(where + ": cannot read the member: " + archive_message(a));
    bytes.insert(bytes.end(), chunk, chunk + n);
  }
  return bytes;
}

}  // namespace

NpzArchive read_npz(const fs::path& file, const std::function<bool(const std::string&)>& wanted, bool allow_objects) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw Error(file.string() + ": file does not exist");
  if (fs::is_directory(file, ec)) throw Error(file.string() + ": is a folder, not an .npz file");
  ArchiveReader reader(archive_read_new());
  if (!reader) throw Error(file.string() + ": cannot start libarchive");
  archive* a = reader.get();
  // Zip only: a .npz is never a tar or anything else libarchive could read.
  archive_read_support_format_zip(a);
  if (archive_read_open_filename(a, file.c_str(), 1 << 16) != ARCHIVE_OK)
    throw Error(file.string() + ": cannot open as an .npz (zip) archive: " + archive_message(a));
  NpzArchive out;
  archive_entry* entry = nullptr;
  while (true) {
    const int status = archive_read_next_header(a, &entry);
    if (status == ARCHIVE_EOF) break;
    if (status != ARCHIVE_OK && status != ARCHIVE_WARN)
      throw Error(file.string() + ": not a readable .npz (zip of .npy files): " + archive_message(a));
    if (archive_entry_filetype(entry) == AE_IFDIR) continue;
    const char* raw_name = archive_entry_pathname(entry);
    const std::string name = array_name(raw_name ? raw_name : "");
    const std::string where = file.string() + ": array '" + printable_text(name) + "'";
    if (std::find(out.names.begin(), out.names.end(), name) != out.names.end())
      throw Error(where + ": appears twice in the archive");
    out.names.push_back(name);
    if (wanted && !wanted(name)) continue;  // archive_read_next_header skips the unread data
    if (archive_entry_is_encrypted(entry)) throw Error(where + ": the member is encrypted");
    out.arrays.emplace(name, parse_npy(read_member(a, where), where, allow_objects));
  }
  if (out.names.empty()) throw Error(file.string() + ": .npz archive holds no arrays");
  return out;
}

}  // namespace vprbench
