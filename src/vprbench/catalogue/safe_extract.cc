#include "vprbench/catalogue/safe_extract.h"

#include <archive.h>
#include <archive_entry.h>
#include <sys/stat.h>

#include <memory>
#include <string>

#include "vprbench/core/error.h"

namespace vprbench::catalogue {

namespace fs = std::filesystem;

namespace {

// A relative path whose components never climb: "a/b", "./a"; not "", "/a", "a/../b".
bool archive_path_stays_inside(const std::string& path) {
  if (path.empty() || path.front() == '/' || path.front() == '\\') return false;
  for (const auto& part : fs::path(path))
    if (part == "..") return false;
  return true;
}

// Whether a symlink at `entry_path` pointing at `target` resolves (lexically) inside the folder.
bool symlink_target_stays_inside(const std::string& entry_path, const std::string& target) {
  if (target.empty() || target.front() == '/') return false;
  const fs::path resolved = (fs::path(entry_path).parent_path() / target).lexically_normal();
  if (resolved.empty()) return true;
  const auto first = *resolved.begin();
  return first != ".." && !resolved.is_absolute();
}

std::string archive_refusal(const fs::path& archive, const std::string& entry, const std::string& problem) {
  std::string message = archive.string();
  message.append(": refused entry \"").append(entry).append("\": ").append(problem);
  message.append("; nothing was extracted");
  return message;
}

std::string archive_damage(const fs::path& archive, struct archive* reader) {
  std::string message = archive.string();
  const char* reason = archive_error_string(reader);
  message.append(": truncated or damaged archive (").append(reason ? reason : "unknown error");
  message.append("); nothing was extracted");
  return message;
}

void extract_entries(const fs::path& archive, const fs::path& dest, ExtractResult& result) {
  std::unique_ptr<struct archive, decltype(&archive_read_free)> reader(archive_read_new(), &archive_read_free);
  std::unique_ptr<struct archive, decltype(&archive_write_free)> writer(archive_write_disk_new(), &archive_write_free);
  if (!reader || !writer) throw Error(archive.string() + ": libarchive could not start");
  archive_read_support_filter_all(reader.get());
  archive_read_support_format_all(reader.get());
  // libarchive's own guards as a second line behind the checks below (not SECURE_NOABSOLUTEPATHS: every path
  // written is dest/<entry>, absolute by construction, after the entry's own path was checked to be relative).
  archive_write_disk_set_options(
      writer.get(), ARCHIVE_EXTRACT_TIME | ARCHIVE_EXTRACT_SECURE_SYMLINKS | ARCHIVE_EXTRACT_SECURE_NODOTDOT);
  if (archive_read_open_filename(reader.get(), archive.c_str(), 1 << 16) != ARCHIVE_OK) {
    std::string message = archive.string();
    const char* reason = archive_error_string(reader.get());
    message.append(": not an archive vprbench can read (").append(reason ? reason : "unknown error").append(")");
    throw Error(message);
  }
  for (;;) {
    archive_entry* entry = nullptr;
    const int status = archive_read_next_header(reader.get(), &entry);
    if (status == ARCHIVE_EOF) break;
    if (status < ARCHIVE_WARN) throw Error(archive_damage(archive, reader.get()));
    const char* raw_name = archive_entry_pathname(entry);
    const std::string name = raw_name ? raw_name : "";
    if (!archive_path_stays_inside(name))
      throw Error(archive_refusal(archive, name, "an absolute path or one that climbs out with \"..\""));
    const auto type = archive_entry_filetype(entry);
    // A hardlink's file type is whatever the archive says (often none): its target is what matters.
    const char* hardlink = archive_entry_hardlink(entry);
    if (hardlink) {
      if (!archive_path_stays_inside(hardlink))
        throw Error(archive_refusal(archive, name, std::string("a hardlink out of the folder (to ") + hardlink + ")"));
      archive_entry_set_hardlink(entry, (dest / hardlink).c_str());
    } else if (type == AE_IFLNK) {
      const char* target = archive_entry_symlink(entry);
      if (!symlink_target_stays_inside(name, target ? target : ""))
        throw Error(archive_refusal(
            archive, name, std::string("a symlink out of the folder (to ") + (target ? target : "nothing") + ")"));
    } else if (type != AE_IFREG && type != AE_IFDIR) {
      throw Error(archive_refusal(archive, name, "not a file, folder or link (a device or fifo)"));
    }
    archive_entry_set_pathname(entry, (dest / name).c_str());
    // Owner permissions only from the archive; never set-id bits.
    archive_entry_set_perm(entry, (archive_entry_perm(entry) & 0755) | (type == AE_IFDIR ? 0700 : 0600));
    if (archive_write_header(writer.get(), entry) < ARCHIVE_WARN) {
      std::string problem = "cannot be written (";
      const char* reason = archive_error_string(writer.get());
      problem.append(reason ? reason : "unknown error").append(")");
      throw Error(archive_refusal(archive, name, problem));
    }
    if (archive_entry_size(entry) > 0 && !hardlink) {
      const void* block = nullptr;
      size_t size = 0;
      la_int64_t offset = 0;
      for (;;) {
        const int read = archive_read_data_block(reader.get(), &block, &size, &offset);
        if (read == ARCHIVE_EOF) break;
        if (read < ARCHIVE_WARN) throw Error(archive_damage(archive, reader.get()));
        if (archive_write_data_block(writer.get(), block, size, offset) < ARCHIVE_WARN) {
          std::string problem = "write failed (";
          const char* reason = archive_error_string(writer.get());
          problem.append(reason ? reason : "unknown error").append(")");
          throw Error(archive_refusal(archive, name, problem));
        }
      }
    }
    if (archive_write_finish_entry(writer.get()) < ARCHIVE_WARN) throw Error(archive_damage(archive, writer.get()));
    ++result.entries;
  }
  if (archive_write_close(writer.get()) != ARCHIVE_OK) throw Error(archive_damage(archive, writer.get()));
  if (result.entries == 0) throw Error(archive.string() + ": the archive holds no entries; nothing was extracted");
}

}  // namespace

ExtractResult extract_archive_safely(const fs::path& archive, const fs::path& dest) {
  std::error_code ec;
  if (fs::exists(dest, ec)) throw Error(dest.string() + ": already exists; extraction needs a new folder");
  if (!fs::create_directories(dest, ec) || ec)
    throw Error(dest.string() + ": cannot create the extraction folder (" + ec.message() + ")");
  ExtractResult result;
  try {
    // The real path: libarchive's symlink guard would refuse a --to that lies under a symlinked folder.
    extract_entries(archive, fs::canonical(dest), result);
  } catch (...) {
    fs::remove_all(dest, ec);
    throw;
  }
  return result;
}

}  // namespace vprbench::catalogue
