#include "vprbench/io/image_container.h"

#include <climits>
#include <cmath>
#include <cstring>

namespace vprbench {

namespace {

std::uint32_t be16(const unsigned char* p) { return static_cast<std::uint32_t>(p[0]) << 8 | p[1]; }
std::uint32_t be32(const unsigned char* p) { return be16(p) << 16 | be16(p + 2); }
std::uint32_t le16(const unsigned char* p) { return static_cast<std::uint32_t>(p[1]) << 8 | p[0]; }
std::uint32_t le32(const unsigned char* p) { return le16(p + 2) << 16 | le16(p); }

ImageContainer damaged(ImageContainer container, const std::string& why) {
  container.damage = "truncated " + container.format + ": " + why;
  return container;
}

// SOF0..SOF15 carry the frame size, except DHT (C4), JPG (C8) and DAC (CC), which share the range.
bool is_start_of_frame(unsigned char marker) {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

ImageContainer inspect_jpeg(const unsigned char* b, std::size_t n) {
  ImageContainer c{"JPEG", 0, 0, {}};
  std::size_t pos = 2;  // after SOI (FF D8)
  for (;;) {
    // The next marker: stray bytes before it are skipped (libjpeg decodes such files, with a warning),
    // then any FF fill bytes.
    while (pos < n && b[pos] != 0xFF) ++pos;
    while (pos < n && b[pos] == 0xFF) ++pos;
    if (pos >= n) return damaged(c, "ends before the end-of-image marker FF D9");
    const unsigned char marker = b[pos++];
    if (marker == 0xD9) return c;                                                          // EOI: whole
    if (marker == 0x00 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    if (n - pos < 2) return damaged(c, "ends inside a header segment");
    const std::size_t length = be16(b + pos);
    if (length < 2 || n - pos < length) return damaged(c, "ends inside a header segment");
    if (is_start_of_frame(marker) && c.width == 0 && length >= 7) {
      c.height = be16(b + pos + 3);
      c.width = be16(b + pos + 5);
    }
    pos += length;
    if (marker != 0xDA) continue;
    // After SOS, entropy-coded data runs to the next marker; in it FF is followed by a stuffed 00, a
    // restart marker (D0..D7) or more FF fill bytes, so any other FF xx is the next marker.
    for (;;) {
      const auto* ff = static_cast<const unsigned char*>(std::memchr(b + pos, 0xFF, n - pos));
      if (!ff) return damaged(c, "ends inside the image data, before the end-of-image marker FF D9");
      pos = static_cast<std::size_t>(ff - b) + 1;
      if (pos >= n) return damaged(c, "ends inside the image data, before the end-of-image marker FF D9");
      const unsigned char next = b[pos];
      if (next == 0xFF) continue;  // a fill byte: memchr finds this FF next
      if (next == 0x00 || (next >= 0xD0 && next <= 0xD7)) {
        ++pos;
        continue;
      }
      --pos;  // at the marker's FF
      break;
    }
  }
}

ImageContainer inspect_png(const unsigned char* b, std::size_t n) {
  ImageContainer c{"PNG", 0, 0, {}};
  std::size_t pos = 8;  // after the signature
  for (bool first = true;; first = false) {
    // A chunk: length (4, big-endian), type (4), data, CRC (4).
    if (n - pos < 8) return damaged(c, "ends before the IEND chunk");
    const std::size_t length = be32(b + pos);
    const unsigned char* type = b + pos + 4;
    if (first && std::memcmp(type, "IHDR", 4) == 0 && length >= 8 && n - pos >= 16) {
      c.width = be32(b + pos + 8);
      c.height = be32(b + pos + 12);
    }
    if (length > 0x7FFFFFFFu || n - pos - 8 < length + 4) return damaged(c, "ends inside a chunk, before IEND");
    if (std::memcmp(type, "IEND", 4) == 0) return c;
    pos += 12 + length;
  }
}

ImageContainer inspect_bmp(const unsigned char* b, std::size_t n) {
  ImageContainer c{"BMP", 0, 0, {}};
  if (n < 26) return damaged(c, "ends inside the header");
  const std::uint32_t pixel_offset = le32(b + 10), header_size = le32(b + 14);
  std::uint32_t bits = 0, compression = 0, image_bytes = 0;
  if (header_size == 12) {  // OS/2 BITMAPCOREHEADER: 16-bit sizes
    c.width = le16(b + 18);
    c.height = le16(b + 20);
    bits = le16(b + 24);
  } else {
    if (n < 14 + 40) return damaged(c, "ends inside the header");
    const auto width = static_cast<std::int32_t>(le32(b + 18)), height = static_cast<std::int32_t>(le32(b + 22));
    c.width = width > 0 ? static_cast<std::uint64_t>(width) : 0;
    // A negative height is a top-down image of that many rows.
    c.height = height == INT32_MIN ? 0 : static_cast<std::uint64_t>(height < 0 ? -height : height);
    bits = le16(b + 28);
    compression = le32(b + 30);
    image_bytes = le32(b + 34);
  }
  // Uncompressed rows (BI_RGB, BI_BITFIELDS, BI_ALPHABITFIELDS) are padded to 4 bytes; compressed data
  // (RLE) has the size the header gives, when it gives one. In double: a corrupt header cannot overflow.
  const bool uncompressed = compression == 0 || compression == 3 || compression == 6;
  const double stride = std::ceil(static_cast<double>(c.width) * bits / 32.0) * 4.0;
  const double expected = pixel_offset + (uncompressed ? stride * static_cast<double>(c.height) : image_bytes);
  if (static_cast<double>(n) < expected) return damaged(c, "ends inside the pixel data");
  return c;
}

}  // namespace

ImageContainer inspect_image_container(const unsigned char* bytes, std::size_t size) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) return inspect_jpeg(bytes, size);
  if (size >= 8 && std::memcmp(bytes, kPng, 8) == 0) return inspect_png(bytes, size);
  if (size >= 2 && bytes[0] == 'B' && bytes[1] == 'M') return inspect_bmp(bytes, size);
  return {};
}

}  // namespace vprbench
