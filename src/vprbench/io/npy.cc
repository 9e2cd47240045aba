#include "vprbench/io/npy.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/pickle.h"

namespace vprbench {

namespace {

[[noreturn]] void fail(const std::string& name, const std::string& problem) { throw Error(name + ": " + problem); }

// The header is a Python dict literal: {'descr': '<f8', 'fortran_order': False, 'shape': (3, 4), }
struct Header {
  std::string descr;
  bool fortran_order = false;
  std::vector<std::size_t> shape;
};

std::string dict_value(const std::string& header, const std::string& key, const std::string& name) {
  const std::string quoted1 = "'" + key + "'", quoted2 = "\"" + key + "\"";
  auto pos = header.find(quoted1);
  if (pos == std::string::npos) pos = header.find(quoted2);
  if (pos == std::string::npos) fail(name, "malformed npy header: no '" + key + "' entry");
  pos = header.find(':', pos);
  if (pos == std::string::npos) fail(name, "malformed npy header: no value for '" + key + "'");
  ++pos;
  while (pos < header.size() && header[pos] == ' ') ++pos;
  if (pos >= header.size()) fail(name, "malformed npy header: no value for '" + key + "'");
  const char open = header[pos];
  if (open == '\'' || open == '"') {
    const auto close = header.find(open, pos + 1);
    if (close == std::string::npos) fail(name, "malformed npy header: unterminated string for '" + key + "'");
    return header.substr(pos + 1, close - pos - 1);
  }
  if (open == '(') {
    const auto close = header.find(')', pos);
    if (close == std::string::npos) fail(name, "malformed npy header: unterminated shape tuple");
    return header.substr(pos + 1, close - pos - 1);
  }
  auto end = header.find_first_of(",}", pos);
  if (end == std::string::npos) fail(name, "malformed npy header: unterminated value for '" + key + "'");
  std::string value = header.substr(pos, end - pos);
  while (!value.empty() && value.back() == ' ') value.pop_back();
  return value;
}

Header parse_header(const std::string& text, const std::string& name) {
  Header header;
  header.descr = dict_value(text, "descr", name);
  const std::string fortran = dict_value(text, "fortran_order", name);
  if (fortran == "True") header.fortran_order = true;
  else if (fortran != "False") fail(name, "malformed npy header: fortran_order is '" + fortran + "'");
  std::stringstream dims(dict_value(text, "shape", name));
  std::string dim;
  while (std::getline(dims, dim, ',')) {
    const auto first = dim.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    dim = dim.substr(first, dim.find_last_not_of(' ') - first + 1);
    if (dim.empty() || dim.find_first_not_of("0123456789") != std::string::npos || dim.size() > 15)
      fail(name, "malformed npy header: bad shape entry '" + dim + "'");
    header.shape.push_back(std::stoull(dim));
  }
  return header;
}

void set_dtype(NpyArray& array, const std::string& descr, const std::string& name) {
  if (descr.size() < 2) fail(name, "unsupported dtype '" + descr + "'");
  const char order = descr[0];
  const char code = descr[1];
  const std::string size_text = descr.substr(2);
  array.descr = descr;
  if (code == 'O') {
    array.kind = NpyArray::Kind::kObject;
    array.item_size = 8;
    return;
  }
  if (size_text.empty() || size_text.find_first_not_of("0123456789") != std::string::npos || size_text.size() > 3)
    fail(name, "unsupported dtype '" + descr + "'");
  array.item_size = std::stoul(size_text);
  switch (code) {
    case 'b': array.kind = NpyArray::Kind::kBool; break;
    case 'i': array.kind = NpyArray::Kind::kInt; break;
    case 'u': array.kind = NpyArray::Kind::kUInt; break;
    case 'f': array.kind = NpyArray::Kind::kFloat; break;
    default: fail(name, "unsupported dtype '" + descr + "' (only bool, integer, float and object arrays)");
  }
  const bool valid_size = array.kind == NpyArray::Kind::kFloat
                              ? (array.item_size == 4 || array.item_size == 8)
                              : (array.item_size == 1 || array.item_size == 2 || array.item_size == 4 ||
                                 array.item_size == 8);
  if (!valid_size || (array.kind == NpyArray::Kind::kBool && array.item_size != 1))
    fail(name, "unsupported dtype '" + descr + "'");
  const bool big_endian = order == '>';
  if (order != '<' && order != '>' && order != '|' && order != '=')
    fail(name, "unsupported dtype '" + descr + "' (unknown byte order)");
  if (big_endian != (std::endian::native == std::endian::big) && array.item_size > 1) array.descr[0] = '!';
}

void swap_bytes(std::vector<std::uint8_t>& data, std::size_t item_size) {
  for (std::size_t i = 0; i + item_size <= data.size(); i += item_size)
    std::reverse(data.begin() + static_cast<std::ptrdiff_t>(i), data.begin() + static_cast<std::ptrdiff_t>(i + item_size));
}

// Fortran order -> C order, for any number of dimensions.
std::vector<std::uint8_t> to_c_order(const std::vector<std::uint8_t>& data, const std::vector<std::size_t>& shape,
                                     std::size_t item_size) {
  const std::size_t n = data.size() / item_size;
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

}  // namespace

std::size_t NpyArray::size() const {
  std::size_t n = 1;
  for (auto d : shape) n *= d;
  return n;
}

double NpyArray::as_double(std::size_t i) const {
  if (!is_numeric()) throw Error("array of dtype '" + descr + "' is not numeric");
  const std::uint8_t* p = data.data() + i * item_size;
  switch (kind) {
    case Kind::kBool: return *p ? 1.0 : 0.0;
    case Kind::kFloat:
      if (item_size == 4) { float v; std::memcpy(&v, p, 4); return v; }
      else { double v; std::memcpy(&v, p, 8); return v; }
    case Kind::kInt:
      switch (item_size) {
        case 1: { std::int8_t v; std::memcpy(&v, p, 1); return v; }
        case 2: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
        case 4: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
        default: { std::int64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
      }
    case Kind::kUInt:
      switch (item_size) {
        case 1: return *p;
        case 2: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
        case 4: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
        default: { std::uint64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
      }
    default: break;
  }
  throw Error("array of dtype '" + descr + "' is not numeric");
}

std::int64_t NpyArray::as_int64(std::size_t i) const {
  if (kind == Kind::kInt && item_size == 8) {
    std::int64_t v;
    std::memcpy(&v, data.data() + i * 8, 8);
    return v;
  }
  if (kind == Kind::kUInt && item_size == 8) {
    std::uint64_t v;
    std::memcpy(&v, data.data() + i * 8, 8);
    if (v > static_cast<std::uint64_t>(INT64_MAX)) throw Error("integer value too large");
    return static_cast<std::int64_t>(v);
  }
  const double v = as_double(i);
  if (!std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 9.007199254740992e15)
    throw Error("array value " + std::to_string(v) + " is not an integer");
  return static_cast<std::int64_t>(v);
}

std::vector<double> NpyArray::to_doubles() const {
  std::vector<double> out(size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = as_double(i);
  return out;
}

std::vector<float> NpyArray::to_floats() const {
  std::vector<float> out(size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(as_double(i));
  return out;
}

NpyArray parse_npy(std::span<const std::uint8_t> bytes, const std::string& name, bool allow_objects) {
  static const std::uint8_t kMagic[6] = {0x93, 'N', 'U', 'M', 'P', 'Y'};
  if (bytes.size() < 10 || std::memcmp(bytes.data(), kMagic, 6) != 0) fail(name, "not an npy file (bad magic)");
  const int major = bytes[6];
  std::size_t header_len = 0, offset = 0;
  if (major == 1) {
    header_len = bytes[8] | (bytes[9] << 8);
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) fail(name, "truncated npy header");
    header_len = static_cast<std::size_t>(bytes[8]) | (static_cast<std::size_t>(bytes[9]) << 8) |
                 (static_cast<std::size_t>(bytes[10]) << 16) | (static_cast<std::size_t>(bytes[11]) << 24);
    offset = 12;
  } else {
    fail(name, "unsupported npy version " + std::to_string(major));
  }
  if (bytes.size() - offset < header_len) fail(name, "truncated npy header");
  const std::string header_text(reinterpret_cast<const char*>(bytes.data() + offset), header_len);
  const Header header = parse_header(header_text, name);
  offset += header_len;

  NpyArray array;
  set_dtype(array, header.descr, name);
  array.shape = header.shape;
  array.fortran_order = header.fortran_order;
  const auto payload = bytes.subspan(offset);

  if (array.kind == NpyArray::Kind::kObject) {
    if (!allow_objects) fail(name, "object array (pickled) where a plain numeric array was expected");
    const auto value = unpickle(payload, name);
    // numpy pickles an object array's elements as one list in C order (or Fortran order when flagged).
    if (!value || value->type != PyValue::Type::kList) fail(name, "object array payload is not a list");
    if (value->items.size() != array.size())
      fail(name, "object array holds " + std::to_string(value->items.size()) + " items, shape says " +
                     std::to_string(array.size()));
    array.objects = value->items;
    if (array.fortran_order && array.shape.size() > 1) {
      std::vector<std::shared_ptr<PyValue>> c_order(array.objects.size());
      std::vector<std::size_t> index(array.shape.size(), 0);
      for (std::size_t c = 0; c < c_order.size(); ++c) {
        std::size_t f = 0, stride = 1;
        for (std::size_t d = 0; d < array.shape.size(); ++d) {
          f += index[d] * stride;
          stride *= array.shape[d];
        }
        c_order[c] = array.objects[f];
        for (std::size_t d = array.shape.size(); d-- > 0;) {
          if (++index[d] < array.shape[d]) break;
          index[d] = 0;
        }
      }
      array.objects = std::move(c_order);
    }
    return array;
  }

  // Guard the multiplication against absurd shapes in a hostile header.
  std::size_t count = 1;
  for (auto d : array.shape) {
    if (d != 0 && count > (SIZE_MAX / 16) / d) fail(name, "npy shape is too large");
    count *= d;
  }
  const std::size_t needed = count * array.item_size;
  if (payload.size() < needed)
    fail(name, "truncated npy data: " + std::to_string(payload.size()) + " bytes, shape needs " +
                   std::to_string(needed));
  array.data.assign(payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(needed));
  if (array.descr[0] == '!') {
    swap_bytes(array.data, array.item_size);
    array.descr[0] = std::endian::native == std::endian::little ? '<' : '>';
  }
  if (array.fortran_order && array.shape.size() > 1) {
    array.data = to_c_order(array.data, array.shape, array.item_size);
    array.fortran_order = false;
  }
  return array;
}

NpyArray read_npy(const std::filesystem::path& file, bool allow_objects) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file.string(), std::filesystem::exists(file) ? "cannot open file" : "file does not exist");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_npy(bytes, file.string(), allow_objects);
}

namespace {

template <typename T>
void write_npy_impl(const std::filesystem::path& file, const T* data, const std::vector<std::size_t>& shape,
                    const char* descr) {
  std::string shape_text;
  std::size_t count = 1;
  for (auto d : shape) {
    shape_text += std::to_string(d) + ", ";
    count *= d;
  }
  if (shape.size() > 1) shape_text.resize(shape_text.size() - 2);  // (3,) keeps its comma for 1-d
  std::string header = std::string("{'descr': '") + descr + "', 'fortran_order': False, 'shape': (" + shape_text + "), }";
  // Pad so that magic + version + length + header is a multiple of 64, ending in '\n'.
  const std::size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header.push_back('\n');
  std::string bytes("\x93NUMPY\x01\x00", 8);
  bytes.push_back(static_cast<char>(header.size() & 0xff));
  bytes.push_back(static_cast<char>(header.size() >> 8));
  bytes += header;
  bytes.append(reinterpret_cast<const char*>(data), count * sizeof(T));
  write_file_atomically(file, bytes);
}

}  // namespace

void write_npy(const std::filesystem::path& file, const float* data, const std::vector<std::size_t>& shape) {
  write_npy_impl(file, data, shape, "<f4");
}
void write_npy(const std::filesystem::path& file, const double* data, const std::vector<std::size_t>& shape) {
  write_npy_impl(file, data, shape, "<f8");
}

}  // namespace vprbench
