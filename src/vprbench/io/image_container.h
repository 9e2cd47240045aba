#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace vprbench {

// What the container of an encoded JPEG, PNG or BMP says, read from its bytes without decoding a pixel:
// its size (JPEG's SOFn marker, PNG's IHDR chunk, BMP's header) and whether the file is whole. Decoders
// fill what a truncated file lacks with grey and say so only on stderr (libjpeg's "Premature end of JPEG
// file", no file name), and allocate the whole image before reading a row, so both checks come first.
struct ImageContainer {
  std::string format;                   // "JPEG", "PNG" or "BMP"; empty when the bytes are none of them
  std::uint64_t width = 0, height = 0;  // 0 when the header does not give them (cut before it, or corrupt)
  std::string damage;                   // why the file is not whole ("truncated JPEG: ..."); empty when whole
};

// Walks the container's structure: a JPEG's marker segments and entropy-coded data up to its EOI marker
// (FF D9; bytes after it are ignored, as libjpeg ignores them), a PNG's chunks up to IEND, a BMP's header
// and the pixel bytes it promises. Never throws; never reads past `size`.
ImageContainer inspect_image_container(const unsigned char* bytes, std::size_t size);

}  // namespace vprbench
