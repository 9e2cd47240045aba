#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace vprbench {

// Renders untrusted bytes (a hostile npy header, a pickle global's name) for a one-line error message:
// printable ASCII as is, anything else as \xNN, cut after `max_len` characters with "...".
std::string printable_text(std::string_view text, std::size_t max_len = 60);

}  // namespace vprbench
