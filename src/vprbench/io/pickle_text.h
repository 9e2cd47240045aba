#pragma once
// Text as the unpickler meets it: UTF-8 checked and built code point by code point (Python's surrogatepass, so
// lone surrogates survive a round trip), and the decoding of protocol-0 text arguments, which are Python reprs.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vprbench/io/pickle_byte_stream.h"

namespace vprbench::pickle_detail {

void append_utf8(std::string& out, std::uint32_t cp);

// Decodes UTF-8 (surrogates allowed) into code points, appended to `out` when not null; false on malformed input.
bool decode_utf8(std::string_view s, std::vector<std::uint32_t>* out);

// A decimal integer argument (INT, LONG, memo indices); errors name it as `what` and point at the opcode in `in`.
std::int64_t parse_text_int(const ByteStream& in, std::string_view s, const char* what);

// Python's escape decoding of a STRING argument (the repr of a str).
std::vector<std::uint8_t> unescape_string(const ByteStream& in, std::string_view s);

// Python's raw-unicode-escape decoding of a UNICODE argument, into UTF-8.
std::string raw_unicode_escape(const ByteStream& in, std::string_view s);

}  // namespace vprbench::pickle_detail
