#pragma once
#include <string>
#include <system_error>

namespace vprbench {

// The cause of a failed file operation in words for an error line: "permission denied", "symbolic link
// loop (too many levels of symbolic links)", or the system's message. One wording for image reading and
// dataset listing alike.
std::string describe_file_error(const std::error_code& error);

}  // namespace vprbench
