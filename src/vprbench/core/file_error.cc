#include "vprbench/core/file_error.h"

namespace vprbench {

std::string describe_file_error(const std::error_code& error) {
  if (error == std::errc::permission_denied) return "permission denied";
  if (error == std::errc::too_many_symbolic_link_levels)
    return "symbolic link loop (too many levels of symbolic links)";
  if (error == std::errc::no_such_file_or_directory) return "does not exist";
  return error.message();
}

}  // namespace vprbench
