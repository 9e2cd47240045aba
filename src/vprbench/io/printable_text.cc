#include "vprbench/io/printable_text.h"

namespace vprbench {

std::string printable_text(std::string_view text, std::size_t max_len) {
  static const char* kHex = "0123456789abcdef";
  std::string out;
  for (const char c : text.substr(0, max_len)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out.push_back(c);
    } else {
      out += "\\x";
      out.push_back(kHex[u >> 4]);
      out.push_back(kHex[u & 15]);
    }
  }
  if (text.size() > max_len) out += "...";
  return out;
}

}  // namespace vprbench
