#include "vprbench/io/npy.h"

#include <sys/mman.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/pickle.h"
#include "vprbench/io/printable_text.h"

namespace vprbench {

namespace {

[[noreturn]] void fail(const std::string& name, const std::string& problem) { throw Error(name + ": " + problem); }

// madvise(MADV_HUGEPAGE) on the whole 2 MiB pages inside [data, data + bytes); a hint, so failure is ignored.
void advise_huge_pages(void* data, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

// A vector of n zeroed elements whose memory was offered for huge pages before anything touched it: arrays of
// hundreds of MB are otherwise ~250 page faults per MB, each a VM exit, more than the work done on them.
template <typename T>
std::vector<T> huge_page_vector(std::size_t n) {
  std::vector<T> v;
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
  v.resize(n);
  return v;
}

// The header is a Python dict literal, e.g. {'descr': '<f8', 'fortran_order': False, 'shape': (3, 4), }.
// numpy reads it with ast.literal_eval; this is a strict parser of the subset numpy writes (Python 2 numpy
// wrote shape entries as longs, "3L").
struct Header {
  std::string descr;
  bool fortran_order = false;
  std::vector<std::size_t> shape;
};

class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  Header parse() {
    Header header;
    bool seen_descr = false, seen_fortran = false, seen_shape = false;
    expect('{');
    while (true) {
      skip_space();
      if (peek() == '}') break;
      const std::string key = string_literal();
      expect(':');
      skip_space();
      if (key == "descr") {
        if (peek() != '\'' && peek() != '"') bad("'descr' is not a string (structured dtypes are not supported)");
        header.descr = string_literal();
        seen_descr = true;
      } else if (key == "fortran_order") {
        header.fortran_order = boolean();
        seen_fortran = true;
      } else if (key == "shape") {
        header.shape = shape();
        seen_shape = true;
      } else {
        bad("unexpected key '" + printable_text(key) + "'");
      }
      skip_space();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() != '}') bad("expected ',' or '}'");
    }
    ++pos_;
    skip_space();
    if (pos_ != text_.size()) bad("text after the closing '}'");
    if (!seen_descr || !seen_fortran || !seen_shape)
      bad(std::string("missing '") + (!seen_descr ? "descr" : !seen_fortran ? "fortran_order" : "shape") + "'");
    return header;
  }

 private:
  [[noreturn]] void bad(const std::string& problem) const {
    fail(name_, "malformed npy header: " + problem + " (header: " + printable_text(text_) + ")");
  }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void skip_space() {
    while (pos_ < text_.size() &&
           (text_[pos_] == ' ' || text_[pos_] == '\n' || text_[pos_] == '\t' || text_[pos_] == '\r'))
      ++pos_;
  }
  void expect(char c) {
    skip_space();
    if (peek() != c) bad(std::string("expected '") + c + "'");
    ++pos_;
  }
  std::string string_literal() {
    skip_space();
    const char quote = peek();
    if (quote != '\'' && quote != '"') bad("expected a quoted string");
    const auto close = text_.find(quote, pos_ + 1);
    if (close == std::string_view::npos) bad("unterminated string");
    std::string value(text_.substr(pos_ + 1, close - pos_ - 1));
    if (value.find('\\') != std::string::npos) bad("escapes in strings are not supported");
    pos_ = close + 1;
    return value;
  }
  bool boolean() {
    if (text_.substr(pos_, 4) == "True") {
      pos_ += 4;
      return true;
    }
    if (text_.substr(pos_, 5) == "False") {
      pos_ += 5;
      return false;
    }
    bad("fortran_order is neither True nor False");
  }
  std::vector<std::size_t> shape() {
    if (peek() != '(') bad("shape is not a tuple");
    ++pos_;
    std::vector<std::size_t> dims;
    bool trailing_comma = false;
    while (true) {
      skip_space();
      if (peek() == ')') break;
      std::size_t value = 0;
      const std::size_t start = pos_;
      while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') {
        if (value > (std::numeric_limits<std::size_t>::max() - 9) / 10) bad("shape entry is too large");
        value = value * 10 + static_cast<std::size_t>(text_[pos_] - '0');
        ++pos_;
      }
      if (pos_ == start) bad("shape entry is not a non-negative integer");
      if (peek() == 'L') ++pos_;
      dims.push_back(value);
      skip_space();
      trailing_comma = peek() == ',';
      if (trailing_comma) {
        ++pos_;
        continue;
      }
      if (peek() != ')') bad("expected ',' or ')' in shape");
    }
    ++pos_;
    // "(3)" is not a tuple in Python; numpy always writes "(3,)".
    if (dims.size() == 1 && !trailing_comma) bad("shape '(n)' is not a tuple");
    return dims;
  }

  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
};

void swap_bytes(std::vector<std::uint8_t>& data, std::size_t unit) {
  for (std::size_t i = 0; i + unit <= data.size(); i += unit)
    std::reverse(data.begin() + static_cast<std::ptrdiff_t>(i), data.begin() + static_cast<std::ptrdiff_t>(i + unit));
}

// Fortran order -> C order, for any number of dimensions.
std::vector<std::uint8_t> to_c_order(const std::vector<std::uint8_t>& data, const std::vector<std::size_t>& shape,
                                     std::size_t item_size) {
  const std::size_t n = item_size == 0 ? 0 : data.size() / item_size;
  std::vector<std::uint8_t> out(data.size());
  std::vector<std::size_t> index(shape.size(), 0);
  for (std::size_t c = 0; c < n; ++c) {
    // c walks C order; compute the Fortran offset of the same index.
    std::size_t f = 0, stride = 1;
    for (std::size_t d = 0; d < shape.size(); ++d) {
      f += index[d] * stride;
      stride *= shape[d];
    }
    std::memcpy(out.data() + c * item_size, data.data() + f * item_size, item_size);
    for (std::size_t d = shape.size(); d-- > 0;) {
      if (++index[d] < shape[d]) break;
      index[d] = 0;
    }
  }
  return out;
}

// Number of elements, refusing shapes whose byte size would overflow.
std::size_t checked_count(const std::vector<std::size_t>& shape, std::size_t item_size, const std::string& name) {
  std::size_t count = 1;
  for (auto d : shape) {
    if (d != 0 && count > std::numeric_limits<std::size_t>::max() / 16 / d) fail(name, "npy shape is too large");
    count *= d;
  }
  if (item_size != 0 && count > std::numeric_limits<std::size_t>::max() / 16 / item_size)
    fail(name, "npy shape is too large");
  return count;
}

// IEEE 754 binary16 -> binary32, exactly (every half is a float): the bits are moved, not computed, so
// subnormals, signed zeros, infinities and NaN payloads all survive. Halves arrive as PyTorch `.half()`.
float half_to_float(std::uint16_t h) {
  const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
  const std::uint32_t exponent = (h >> 10) & 0x1fu;
  std::uint32_t mantissa = h & 0x3ffu;
  std::uint32_t bits = 0;
  if (exponent == 0x1f) {
    bits = sign | 0x7f800000u | (mantissa << 13);  // inf, or NaN with its payload
  } else if (exponent != 0) {
    bits = sign | ((exponent + 127 - 15) << 23) | (mantissa << 13);  // rebias the exponent
  } else if (mantissa == 0) {
    bits = sign;  // +-0
  } else {
    // Subnormal half (mantissa * 2^-24): normalise it, since binary32 represents it as a normal number.
    int shift = 0;
    while ((mantissa & 0x400u) == 0) {
      mantissa <<= 1;
      ++shift;
    }
    bits = sign | (static_cast<std::uint32_t>(127 - 14 - shift) << 23) | ((mantissa & 0x3ffu) << 13);
  }
  return std::bit_cast<float>(bits);
}

std::size_t parse_size(std::string_view text) {
  if (text.empty() || text.size() > 6 || text.find_first_not_of("0123456789") != std::string_view::npos) return 0;
  std::size_t v = 0;
  for (char c : text) v = v * 10 + static_cast<std::size_t>(c - '0');
  return v;
}

}  // namespace

NpyArray npy_array_of_dtype(const std::string& descr, const std::string& name) {
  NpyArray array;
  const auto unsupported = [&](const std::string& why) {
    fail(name, "unsupported dtype '" + printable_text(descr) + "'" + (why.empty() ? "" : " (" + why + ")"));
  };
  if (descr.size() < 2) unsupported("");
  const char order = descr[0];
  if (order != '<' && order != '>' && order != '|' && order != '=') unsupported("unknown byte order");
  const char code = descr[1];
  const std::string_view size_text = std::string_view(descr).substr(2);
  array.descr = descr;
  if (code == 'O') {
    if (!size_text.empty() && size_text != "8" && size_text != "4") unsupported("");  // O4: 32-bit Python 2
    array.kind = NpyArray::Kind::kObject;
    array.item_size = 8;
    array.descr = "|O";
    return array;
  }
  const std::size_t size = parse_size(size_text);
  std::size_t swap_unit = size;  // the unit whose bytes a foreign byte order reverses
  switch (code) {
    case 'b':
      array.kind = NpyArray::Kind::kBool;
      if (size != 1) unsupported("");
      break;
    case 'i':
    case 'u':
      array.kind = code == 'i' ? NpyArray::Kind::kInt : NpyArray::Kind::kUInt;
      if (size != 1 && size != 2 && size != 4 && size != 8) unsupported("");
      break;
    case 'f':
      array.kind = NpyArray::Kind::kFloat;
      if (size != 2 && size != 4 && size != 8) unsupported("only float16, float32 and float64");
      break;
    case 'c':
      array.kind = NpyArray::Kind::kComplex;
      if (size != 8 && size != 16) unsupported("only complex64 and complex128");
      swap_unit = size / 2;
      break;
    case 'S':
      array.kind = NpyArray::Kind::kString;
      if (size == 0) unsupported("");
      swap_unit = 1;
      break;
    case 'U':
      // numpy counts characters (UCS-4) in the descr, bytes in the item size.
      array.kind = NpyArray::Kind::kString;
      if (size == 0) unsupported("");
      array.item_size = size * 4;
      swap_unit = 4;
      break;
    default:
      unsupported("only bool, integer, float, complex, string and object arrays");
  }
  if (code != 'U') array.item_size = size;
  // Normalise the byte order to what set_npy_payload leaves in memory (host order).
  const char host = std::endian::native == std::endian::little ? '<' : '>';
  if (swap_unit == 1)
    array.descr[0] = '|';
  else if (order == '|')
    unsupported("byte order '|' on a multi-byte type");
  else if (order == '=')
    array.descr[0] = host;
  // A foreign order is remembered by the caller through descr until set_npy_payload swaps.
  return array;
}

void set_npy_payload(NpyArray& array, std::vector<std::size_t> shape, bool fortran_order, std::vector<std::uint8_t> raw,
                     const std::string& name) {
  if (array.kind == NpyArray::Kind::kObject) fail(name, "object array given raw bytes");
  const std::size_t count = checked_count(shape, array.item_size, name);
  const std::size_t needed = count * array.item_size;
  if (raw.size() < needed)
    fail(name, "truncated npy data: " + std::to_string(raw.size()) + " bytes, shape needs " + std::to_string(needed));
  raw.resize(needed);
  const char host = std::endian::native == std::endian::little ? '<' : '>';
  if ((array.descr[0] == '<' || array.descr[0] == '>') && array.descr[0] != host) {
    const std::size_t unit = array.kind == NpyArray::Kind::kComplex  ? array.item_size / 2
                             : array.kind == NpyArray::Kind::kString ? 4
                                                                     : array.item_size;
    swap_bytes(raw, unit);
    array.descr[0] = host;
  }
  if (fortran_order && shape.size() > 1) raw = to_c_order(raw, shape, array.item_size);
  array.shape = std::move(shape);
  array.fortran_order = false;  // `data` is always C order
  array.data = std::move(raw);
}

std::size_t NpyArray::size() const {
  std::size_t n = 1;
  for (auto d : shape) n *= d;
  return n;
}

double NpyArray::as_double(std::size_t i) const {
  if (!is_numeric()) throw Error("array of dtype '" + descr + "' is not numeric");
  if (i >= size() || (i + 1) * item_size > data.size())
    throw Error("array index " + std::to_string(i) + " is out of range (" + std::to_string(size()) + " elements)");
  const std::uint8_t* p = data.data() + i * item_size;
  switch (kind) {
    case Kind::kBool:
      return *p ? 1.0 : 0.0;
    case Kind::kFloat:
      if (item_size == 2) {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return half_to_float(v);
      }
      if (item_size == 4) {
        float v;
        std::memcpy(&v, p, 4);
        return v;
      } else {
        double v;
        std::memcpy(&v, p, 8);
        return v;
      }
    case Kind::kInt:
      switch (item_size) {
        case 1: {
          std::int8_t v;
          std::memcpy(&v, p, 1);
          return v;
        }
        case 2: {
          std::int16_t v;
          std::memcpy(&v, p, 2);
          return v;
        }
        case 4: {
          std::int32_t v;
          std::memcpy(&v, p, 4);
          return v;
        }
        default: {
          std::int64_t v;
          std::memcpy(&v, p, 8);
          return static_cast<double>(v);
        }
      }
    case Kind::kUInt:
      switch (item_size) {
        case 1:
          return *p;
        case 2: {
          std::uint16_t v;
          std::memcpy(&v, p, 2);
          return v;
        }
        case 4: {
          std::uint32_t v;
          std::memcpy(&v, p, 4);
          return v;
        }
        default: {
          std::uint64_t v;
          std::memcpy(&v, p, 8);
          return static_cast<double>(v);
        }
      }
    default:
      break;
  }
  throw Error("array of dtype '" + descr + "' is not numeric");
}

std::int64_t NpyArray::as_int64(std::size_t i) const {
  if ((kind == Kind::kInt || kind == Kind::kUInt) && item_size == 8) {
    if (i >= size() || (i + 1) * 8 > data.size())
      throw Error("array index " + std::to_string(i) + " is out of range (" + std::to_string(size()) + " elements)");
    if (kind == Kind::kInt) {
      std::int64_t v;
      std::memcpy(&v, data.data() + i * 8, 8);
      return v;
    }
    std::uint64_t v;
    std::memcpy(&v, data.data() + i * 8, 8);
    if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
      throw Error("integer value " + std::to_string(v) + " is too large");
    return static_cast<std::int64_t>(v);
  }
  const double v = as_double(i);
  // Exact only up to 2^53: VPR-Bench's float64 index arrays are far below that.
  if (!std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 9.007199254740992e15)
    throw Error("array value " + std::to_string(v) + " is not an integer");
  return static_cast<std::int64_t>(v);
}

std::vector<double> NpyArray::to_doubles() const {
  std::vector<double> out = huge_page_vector<double>(size());
  if (kind == Kind::kFloat && (item_size == 4 || item_size == 8)) {  // host order already: no per-element dispatch
    if (item_size == 8) {
      std::memcpy(out.data(), data.data(), out.size() * sizeof(double));
    } else {
      const float* in = reinterpret_cast<const float*>(data.data());
      for (std::size_t i = 0; i < out.size(); ++i) out[i] = in[i];
    }
    return out;
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = as_double(i);
  return out;
}

std::vector<float> NpyArray::to_floats() const {
  if (kind == Kind::kFloat && item_size == 4) {  // already float32 in host order: one copy
    std::vector<float> out = huge_page_vector<float>(size());
    std::memcpy(out.data(), data.data(), out.size() * sizeof(float));
    return out;
  }
  std::vector<float> out = huge_page_vector<float>(size());
  if (kind == Kind::kFloat && item_size == 8) {
    const double* in = reinterpret_cast<const double*>(data.data());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(in[i]);
    return out;
  }
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(as_double(i));
  return out;
}

namespace {

// The header of an npy file whose first bytes are `bytes` (the whole file, or at least its header), and
// where the payload starts.
struct ParsedHeader {
  Header header;
  std::size_t payload_offset = 0;
};

ParsedHeader parse_npy_header(std::span<const std::uint8_t> bytes, const std::string& name) {
  static const std::uint8_t kMagic[6] = {0x93, 'N', 'U', 'M', 'P', 'Y'};
  if (bytes.size() < 6 || std::memcmp(bytes.data(), kMagic, 6) != 0) fail(name, "not an npy file (bad magic)");
  if (bytes.size() < 10) fail(name, "truncated npy header");
  const int major = bytes[6];
  std::size_t header_len = 0, offset = 0;
  if (major == 1) {
    header_len = static_cast<std::size_t>(bytes[8]) | (static_cast<std::size_t>(bytes[9]) << 8);
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) fail(name, "truncated npy header");
    header_len = static_cast<std::size_t>(bytes[8]) | (static_cast<std::size_t>(bytes[9]) << 8) |
                 (static_cast<std::size_t>(bytes[10]) << 16) | (static_cast<std::size_t>(bytes[11]) << 24);
    offset = 12;
  } else {
    fail(name, "unsupported npy format version " + std::to_string(major) + "." + std::to_string(bytes[7]));
  }
  if (bytes.size() - offset < header_len)
    fail(name, "truncated npy header: it claims " + std::to_string(header_len) + " bytes, the file has " +
                   std::to_string(bytes.size() - offset));
  const std::string_view header_text(reinterpret_cast<const char*>(bytes.data() + offset), header_len);
  return {HeaderParser(header_text, name).parse(), offset + header_len};
}

}  // namespace

NpyArray parse_npy(std::span<const std::uint8_t> bytes, const std::string& name, bool allow_objects) {
  const ParsedHeader parsed = parse_npy_header(bytes, name);
  const Header& header = parsed.header;
  const std::size_t offset = parsed.payload_offset;

  NpyArray array = npy_array_of_dtype(header.descr, name);
  const auto payload = bytes.subspan(offset);

  if (array.kind == NpyArray::Kind::kObject) {
    if (!allow_objects) fail(name, "object array (pickled) where a plain numeric array was expected");
    // numpy pickles the whole ndarray (numpy.core.multiarray._reconstruct + BUILD); its state lists the
    // elements in C order whatever the memory layout, so the header's fortran_order changes nothing here.
    const auto value = unpickle(payload, name);
    if (!value || value->type != PyValue::Type::kArray || !value->array)
      fail(name, "object array payload does not unpickle to a numpy array");
    if (value->array->kind != NpyArray::Kind::kObject)
      fail(name, "header says dtype object but the pickled array has dtype '" + value->array->descr + "'");
    if (value->array->shape != header.shape) fail(name, "pickled array's shape differs from the header's");
    array.shape = header.shape;
    array.objects = value->array->objects;
    return array;
  }

  const std::size_t count = checked_count(header.shape, array.item_size, name);
  const std::size_t needed = count * array.item_size;
  if (payload.size() < needed)
    fail(name,
         "truncated npy data: " + std::to_string(payload.size()) + " bytes, shape needs " + std::to_string(needed));
  std::vector<std::uint8_t> raw = huge_page_vector<std::uint8_t>(needed);
  std::copy(payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(needed), raw.begin());
  set_npy_payload(array, header.shape, header.fortran_order, std::move(raw), name);
  return array;
}

namespace {

// `file` opened for reading at its start, and its size; one line naming the file when it cannot be.
std::ifstream open_npy_file(const std::filesystem::path& file, std::streamoff& size) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) fail(file.string(), "file does not exist");
  if (std::filesystem::is_directory(file, ec)) fail(file.string(), "is a folder, not an npy file");
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) fail(file.string(), "cannot open file");
  size = in.tellg();
  if (size < 0) fail(file.string(), "cannot determine the file size");
  in.seekg(0);
  return in;
}

}  // namespace

NpyArray read_npy(const std::filesystem::path& file, bool allow_objects) {
  std::streamoff size = 0;
  std::ifstream in = open_npy_file(file, size);
  std::vector<std::uint8_t> bytes = huge_page_vector<std::uint8_t>(static_cast<std::size_t>(size));
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size)) fail(file.string(), "read error");
  return parse_npy(bytes, file.string(), allow_objects);
}

NpyFloatMatrix float_matrix_of(const NpyArray& array) {
  NpyFloatMatrix out;
  out.descr = array.descr;
  out.item_size = array.item_size;
  out.is_float = array.kind == NpyArray::Kind::kFloat;
  out.shape = array.shape;
  if (out.is_float && array.shape.size() == 2) out.values = array.to_floats();
  return out;
}

NpyFloatMatrix read_npy_float_matrix(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::streamoff file_size = 0;
  std::ifstream in = open_npy_file(file, file_size);
  // The header is at most 12 + 2^32 bytes in theory, a few hundred in practice: read up to 1 MiB of it.
  std::vector<std::uint8_t> head(static_cast<std::size_t>(std::min<std::streamoff>(file_size, 1 << 20)));
  if (!in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size())))
    fail(name, "read error");
  const ParsedHeader parsed = parse_npy_header(head, name);
  const Header& header = parsed.header;
  const NpyArray dtype = npy_array_of_dtype(header.descr, name);
  const char host = std::endian::native == std::endian::little ? '<' : '>';
  const bool direct = dtype.kind == NpyArray::Kind::kFloat && dtype.item_size == 4 && !header.fortran_order &&
                      header.shape.size() == 2 && dtype.descr[0] == host;
  if (!direct) {
    // Other float widths, byte orders and layouts are rare for descriptors: take the general path.
    head.clear();
    in.close();
    return float_matrix_of(read_npy(file, /*allow_objects=*/false));
  }
  const std::size_t count = checked_count(header.shape, 4, name);
  const std::size_t available = static_cast<std::size_t>(file_size) - parsed.payload_offset;
  if (available < count * 4)
    fail(name, "truncated npy data: " + std::to_string(available) + " bytes, shape needs " + std::to_string(count * 4));
  NpyFloatMatrix out;
  out.descr = dtype.descr;
  out.item_size = 4;
  out.is_float = true;
  out.shape = header.shape;
  // One read straight into the result: no byte buffer, no per-element conversion. The buffer is reserved first
  // and offered to the kernel for huge pages before anything touches it: a map of 27,592 x 4096 floats is
  // otherwise 110,000 page faults, about a second in a VM, more than the read itself.
  out.values = huge_page_vector<float>(count);
  in.seekg(static_cast<std::streamoff>(parsed.payload_offset));
  if (count > 0 && !in.read(reinterpret_cast<char*>(out.values.data()), static_cast<std::streamsize>(count * 4)))
    fail(name, "read error");
  return out;
}

namespace {

template <typename T>
void write_npy_impl(const std::filesystem::path& file, const T* data, const std::vector<std::size_t>& shape,
                    const char* descr) {
  std::size_t count = 1;
  for (auto d : shape) count *= d;
  std::string bytes = npy_v1_header(descr, shape, file.string());
  // NPY stores little-endian data here ('<' in descr).
  static_assert(std::endian::native == std::endian::little, "write_npy assumes a little-endian host");
  bytes.append(reinterpret_cast<const char*>(data), count * sizeof(T));
  write_file_atomically(file, bytes);
}

}  // namespace

std::string npy_v1_header(const std::string& descr, const std::vector<std::size_t>& shape, const std::string& name) {
  std::string shape_text;
  for (auto d : shape) shape_text.append(std::to_string(d)).append(", ");
  if (shape.size() > 1)
    shape_text.resize(shape_text.size() - 2);  // (3,) keeps its comma for 1-d
  else if (shape.size() == 1)
    shape_text.resize(shape_text.size() - 1);
  std::string header = "{'descr': '";
  header.append(descr).append("', 'fortran_order': False, 'shape': (").append(shape_text).append("), }");
  // Pad so that magic + version + length + header is a multiple of 64, ending in '\n'.
  const std::size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header.push_back('\n');
  if (header.size() > 0xffff) throw Error(name + ": npy header too long for format 1.0");
  std::string bytes("\x93NUMPY\x01\x00", 8);
  bytes.push_back(static_cast<char>(header.size() & 0xff));
  bytes.push_back(static_cast<char>(header.size() >> 8));
  bytes += header;
  return bytes;
}

void write_npy(const std::filesystem::path& file, const float* data, const std::vector<std::size_t>& shape) {
  write_npy_impl(file, data, shape, "<f4");
}
void write_npy(const std::filesystem::path& file, const double* data, const std::vector<std::size_t>& shape) {
  write_npy_impl(file, data, shape, "<f8");
}

}  // namespace vprbench
