#pragma once
// Text helpers for writing HTML by hand: escaping, base64 data URIs and inline figures.
#include <filesystem>
#include <string>
#include <string_view>

namespace vprbench::report {

// Escapes & < > " ' so the text is safe in element content and in quoted attribute values.
std::string html_escape(std::string_view text);
// Standard base64 (RFC 4648, with padding).
std::string base64_encode(std::string_view bytes);
// A <figure> holding the PNG file inline (a base64 data URI) and its caption (already HTML); `alt` is escaped.
// Throws vprbench::Error naming the file when it cannot be read.
std::string inline_png_figure_html(const std::filesystem::path& png, const std::string& alt,
                                   const std::string& caption_html);

}  // namespace vprbench::report
