#include "vprbench/testing/blank_png.h"

#include <array>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace vprbench::testing {

namespace {

// Deflate packs bits from the least significant end; Huffman codes go in from their most significant bit.
class BitWriter {
 public:
  void bits(std::uint32_t value, int count) {
    for (int i = 0; i < count; ++i) put((value >> i) & 1u);
  }
  void code(std::uint32_t value, int length) {
    for (int i = length - 1; i >= 0; --i) put((value >> i) & 1u);
  }
  std::vector<unsigned char> take() { return std::move(bytes_); }

 private:
  void put(std::uint32_t bit) {
    if (used_ == 0) bytes_.push_back(0);
    bytes_.back() = static_cast<unsigned char>(bytes_.back() | bit << used_);
    used_ = (used_ + 1) % 8;
  }
  std::vector<unsigned char> bytes_;
  int used_ = 0;
};

// zlib stream of `count` zero bytes.
std::vector<unsigned char> zlib_zeros(std::uint64_t count) {
  BitWriter out;
  out.bits(1, 1);  // BFINAL
  out.bits(1, 2);  // BTYPE 01: fixed Huffman codes
  std::uint64_t left = count;
  auto literal_zero = [&] {
    out.code(0x30, 8);  // literals 0..143: 8-bit codes from 0x30
    --left;
  };
  if (left) literal_zero();
  for (; left >= 258; left -= 258) {
    out.code(0xC0 + (285 - 280), 8);  // length 258: symbol 285 (8-bit codes from 0xC0 for 280..287)
    out.code(0, 5);                   // distance 1: distance code 0
  }
  while (left) literal_zero();
  out.code(0, 7);                                 // end of block: symbol 256 (7-bit codes from 0 for 256..279)
  std::vector<unsigned char> stream{0x78, 0x01};  // deflate, 32 KB window, no dictionary
  const auto data = out.take();
  stream.insert(stream.end(), data.begin(), data.end());
  // Adler-32 of zeros: a stays 1, b grows by 1 per byte.
  const std::uint32_t adler = static_cast<std::uint32_t>(count % 65521) << 16 | 1u;
  for (int shift = 24; shift >= 0; shift -= 8) stream.push_back(static_cast<unsigned char>(adler >> shift));
  return stream;
}

std::uint32_t crc32(const unsigned char* data, std::size_t size, std::uint32_t crc = 0xFFFFFFFFu) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
  return crc;
}

void put_be32(std::vector<unsigned char>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<unsigned char>(value >> shift));
}

void put_chunk(std::vector<unsigned char>& out, const char* type, const std::vector<unsigned char>& data) {
  put_be32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  put_be32(out, crc32(out.data() + start, out.size() - start) ^ 0xFFFFFFFFu);
}

}  // namespace

void write_blank_png(const std::filesystem::path& file, std::uint32_t width, std::uint32_t height) {
  std::vector<unsigned char> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<unsigned char> header;
  put_be32(header, width);
  put_be32(header, height);
  header.insert(header.end(), {1, 0, 0, 0, 0});  // 1 bit, greyscale, deflate, adaptive filters, no interlace
  put_chunk(png, "IHDR", header);
  // Each row: filter byte 0, then ceil(width / 8) bytes of black pixels: zeros throughout.
  const std::uint64_t raw = static_cast<std::uint64_t>(height) * (1 + (static_cast<std::uint64_t>(width) + 7) / 8);
  put_chunk(png, "IDAT", zlib_zeros(raw));
  put_chunk(png, "IEND", {});
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  if (!out) throw std::runtime_error(file.string() + ": cannot write the test PNG");
}

}  // namespace vprbench::testing
