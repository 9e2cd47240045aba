#pragma once
// Text helpers for writing HTML by hand: escaping and base64 data URIs.
#include <string>
#include <string_view>

namespace vprbench::report {

// Escapes & < > " ' so the text is safe in element content and in quoted attribute values.
std::string html_escape(std::string_view text);
// Standard base64 (RFC 4648, with padding).
std::string base64_encode(std::string_view bytes);

}  // namespace vprbench::report
