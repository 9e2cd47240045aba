#pragma once
// The unpickler's input: a bounded reader over the pickle bytes. Against hostile files, every length is checked
// against the bytes left before anything is allocated, so a length field can never make the reader allocate more
// than the input holds. Errors name the file and the byte of the opcode being read.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>

#include "vprbench/core/error.h"

namespace vprbench::pickle_detail {

class ByteStream {
 public:
  ByteStream(std::span<const std::uint8_t> bytes, const std::string& name) : in_(bytes), name_(name) {}

  const std::string& name() const { return name_; }
  std::size_t size() const { return in_.size(); }
  std::size_t remaining() const { return in_.size() - pos_; }

  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(name_ + ": pickle byte " + std::to_string(op_pos_) + ": " + problem);
  }

  // The next opcode; errors from here on name its byte.
  std::uint8_t next_opcode() {
    if (pos_ >= in_.size()) fail("pickle ends without a STOP opcode (truncated?)");
    op_pos_ = pos_;
    return in_[pos_++];
  }

  std::span<const std::uint8_t> take(std::uint64_t n) {
    if (n > remaining())
      fail("truncated pickle: an argument needs " + std::to_string(n) + " bytes, " + std::to_string(remaining()) +
           " left");
    const auto out = in_.subspan(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return out;
  }

  // An unsigned little-endian integer of n bytes (n <= 8).
  std::uint64_t le(std::size_t n) {
    const auto b = take(n);
    std::uint64_t v = 0;
    for (std::size_t i = n; i-- > 0;) v = (v << 8) | b[i];
    return v;
  }

  // A protocol-0 text argument: the bytes up to the next newline (which is consumed), without a trailing '\r'.
  std::string_view line() {
    const auto* begin = in_.data() + pos_;
    const void* nl = std::memchr(begin, '\n', remaining());
    if (!nl) fail("truncated pickle: a text argument has no end of line");
    const auto len = static_cast<std::size_t>(static_cast<const std::uint8_t*>(nl) - begin);
    pos_ += len + 1;
    std::string_view s(reinterpret_cast<const char*>(begin), len);
    if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
    return s;
  }

 private:
  std::span<const std::uint8_t> in_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t op_pos_ = 0;
};

}  // namespace vprbench::pickle_detail
