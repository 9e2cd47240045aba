#include "vprbench/io/pickle_text.h"

#include <charconv>

#include "vprbench/io/printable_text.h"

namespace vprbench::pickle_detail {

namespace {

int pickle_hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out.push_back(static_cast<char>(cp));
  } else if (cp < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {  // lone surrogates are kept as Python's surrogatepass does
    out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  }
}

bool decode_utf8(std::string_view s, std::vector<std::uint32_t>* out) {
  for (std::size_t i = 0; i < s.size();) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    std::uint32_t cp;
    std::size_t n;
    if (b0 < 0x80) {
      cp = b0;
      n = 1;
    } else if ((b0 & 0xE0) == 0xC0) {
      cp = b0 & 0x1F;
      n = 2;
    } else if ((b0 & 0xF0) == 0xE0) {
      cp = b0 & 0x0F;
      n = 3;
    } else if ((b0 & 0xF8) == 0xF0) {
      cp = b0 & 0x07;
      n = 4;
    } else
      return false;
    if (i + n > s.size()) return false;
    for (std::size_t k = 1; k < n; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if ((b & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (b & 0x3F);
    }
    static constexpr std::uint32_t kMin[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10FFFF) return false;
    if (out) out->push_back(cp);
    i += n;
  }
  return true;
}

std::int64_t parse_text_int(const ByteStream& in, std::string_view s, const char* what) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec == std::errc::result_out_of_range)
    in.fail(std::string(what) + " '" + printable_text(s) + "' is not an integer vprbench can hold (int64)");
  if (ec != std::errc() || end != s.data() + s.size())
    in.fail(std::string(what) + " '" + printable_text(s) + "' is not an integer");
  return v;
}

std::vector<std::uint8_t> unescape_string(const ByteStream& in, std::string_view s) {
  if (s.size() < 2 || s.front() != s.back() || (s.front() != '\'' && s.front() != '"'))
    in.fail("the STRING opcode argument must be quoted");
  s = s.substr(1, s.size() - 2);
  std::vector<std::uint8_t> out;
  // The one-character escapes, and what each stands for; a backslash before a newline joins lines.
  static constexpr std::string_view kEscaped = "\\'\"abfnrtv", kMeaning = "\\'\"\a\b\f\n\r\t\v";
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\') {
      out.push_back(static_cast<std::uint8_t>(s[i]));
      continue;
    }
    if (++i >= s.size()) in.fail("STRING argument ends with a backslash");
    const char c = s[i];
    if (c == '\n') continue;
    if (const auto e = kEscaped.find(c); e != std::string_view::npos) {
      out.push_back(static_cast<std::uint8_t>(kMeaning[e]));
    } else if (c == 'x') {
      const int h = i + 1 < s.size() ? pickle_hex_digit(s[i + 1]) : -1;
      const int l = i + 2 < s.size() ? pickle_hex_digit(s[i + 2]) : -1;
      if (h < 0 || l < 0) in.fail("STRING argument has an invalid \\x escape");
      out.push_back(static_cast<std::uint8_t>(h * 16 + l));
      i += 2;
    } else if (c >= '0' && c <= '7') {
      int v = c - '0';
      for (int k = 0; k < 2 && i + 1 < s.size() && s[i + 1] >= '0' && s[i + 1] <= '7'; ++k) v = v * 8 + (s[++i] - '0');
      out.push_back(static_cast<std::uint8_t>(v & 0xFF));
    } else {  // unknown escapes stay as written
      out.push_back('\\');
      out.push_back(static_cast<std::uint8_t>(c));
    }
  }
  return out;
}

std::string raw_unicode_escape(const ByteStream& in, std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] != '\\') {
      append_utf8(out, static_cast<unsigned char>(s[i++]));
      continue;
    }
    // \u escapes count only after an odd number of backslashes.
    std::size_t run = 0;
    while (i < s.size() && s[i] == '\\') {
      ++run;
      ++i;
    }
    if (run % 2 == 0 || i >= s.size() || (s[i] != 'u' && s[i] != 'U')) {
      out.append(run, '\\');
      continue;
    }
    out.append(run - 1, '\\');
    const std::size_t digits = s[i] == 'u' ? 4 : 8;
    ++i;
    if (i + digits > s.size()) in.fail("UNICODE argument has a truncated \\u escape");
    std::uint32_t cp = 0;
    for (std::size_t k = 0; k < digits; ++k) {
      const int h = pickle_hex_digit(s[i + k]);
      if (h < 0) in.fail("UNICODE argument has an invalid \\u escape");
      cp = (cp << 4) | static_cast<std::uint32_t>(h);
    }
    if (cp > 0x10FFFF) in.fail("UNICODE argument has a code point beyond U+10FFFF");
    append_utf8(out, cp);
    i += digits;
  }
  return out;
}

}  // namespace vprbench::pickle_detail
