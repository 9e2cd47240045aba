#include "vprbench/technique/cnn/protobuf_wire.h"

#include <cstring>

#include "vprbench/core/error.h"

namespace vprbench::cnn::pb {

void Writer::varint(std::uint64_t value) {
  while (value >= 0x80) {
    bytes_.push_back(static_cast<std::uint8_t>(value | 0x80));
    value >>= 7;
  }
  bytes_.push_back(static_cast<std::uint8_t>(value));
}

void Writer::tag(int field, int wire_type) { varint((static_cast<std::uint64_t>(field) << 3) | wire_type); }

void Writer::varint_field(int field, std::uint64_t value) {
  tag(field, 0);
  varint(value);
}

void Writer::bytes_field(int field, std::span<const std::uint8_t> bytes) {
  tag(field, 2);
  varint(bytes.size());
  bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
}

void Writer::string_field(int field, const std::string& text) {
  bytes_field(field, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

void Writer::fixed32_field(int field, std::uint32_t value) {
  tag(field, 5);
  for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

void Writer::float_field(int field, float value) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, 4);
  fixed32_field(field, bits);
}

void Writer::packed_floats(int field, std::span<const float> values) {
  tag(field, 2);
  varint(values.size() * 4);
  for (float v : values) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, 4);
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
  }
}

void Writer::packed_varints(int field, std::span<const std::int64_t> values) {
  Writer inner;
  for (auto v : values) inner.varint(static_cast<std::uint64_t>(v));
  bytes_field(field, inner.bytes());
}

namespace {
std::uint64_t read_varint(std::span<const std::uint8_t> data, std::size_t& pos, const std::string& name) {
  std::uint64_t value = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    if (pos >= data.size()) throw Error(name + ": malformed protobuf (truncated varint)");
    const std::uint8_t byte = data[pos++];
    value |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
    if (!(byte & 0x80)) return value;
  }
  throw Error(name + ": malformed protobuf (varint too long)");
}
}  // namespace

std::vector<Field> parse_fields(std::span<const std::uint8_t> message, const std::string& name) {
  std::vector<Field> fields;
  std::size_t pos = 0;
  while (pos < message.size()) {
    const std::uint64_t key = read_varint(message, pos, name);
    Field field;
    field.number = static_cast<int>(key >> 3);
    field.wire_type = static_cast<int>(key & 7);
    switch (field.wire_type) {
      case 0:
        field.number_value = read_varint(message, pos, name);
        break;
      case 1:
      case 5: {
        const std::size_t width = field.wire_type == 1 ? 8 : 4;
        if (message.size() - pos < width) throw Error(name + ": malformed protobuf (truncated fixed value)");
        for (std::size_t i = 0; i < width; ++i)
          field.number_value |= static_cast<std::uint64_t>(message[pos + i]) << (8 * i);
        pos += width;
        break;
      }
      case 2: {
        const std::uint64_t size = read_varint(message, pos, name);
        if (size > message.size() - pos) throw Error(name + ": malformed protobuf (field longer than its message)");
        field.payload = message.subspan(pos, size);
        pos += size;
        break;
      }
      default:
        throw Error(name + ": malformed protobuf (wire type " + std::to_string(field.wire_type) + ")");
    }
    fields.push_back(field);
  }
  return fields;
}

void append_floats(const Field& field, std::vector<float>& out, const std::string& name) {
  auto push = [&](std::uint32_t bits) {
    float v = 0;
    std::memcpy(&v, &bits, 4);
    out.push_back(v);
  };
  if (field.wire_type == 5) {
    push(static_cast<std::uint32_t>(field.number_value));
  } else if (field.wire_type == 2) {
    if (field.payload.size() % 4) throw Error(name + ": malformed protobuf (packed floats not a multiple of 4 bytes)");
    for (std::size_t i = 0; i < field.payload.size(); i += 4) {
      std::uint32_t bits = 0;
      for (int b = 0; b < 4; ++b) bits |= static_cast<std::uint32_t>(field.payload[i + b]) << (8 * b);
      push(bits);
    }
  } else {
    throw Error(name + ": malformed protobuf (float field " + std::to_string(field.number) + " has wire type " +
                std::to_string(field.wire_type) + ")");
  }
}

void append_varints(const Field& field, std::vector<std::int64_t>& out, const std::string& name) {
  if (field.wire_type == 0) {
    out.push_back(static_cast<std::int64_t>(field.number_value));
  } else if (field.wire_type == 2) {
    std::size_t pos = 0;
    while (pos < field.payload.size()) out.push_back(static_cast<std::int64_t>(read_varint(field.payload, pos, name)));
  } else {
    throw Error(name + ": malformed protobuf (integer field " + std::to_string(field.number) + ")");
  }
}

}  // namespace vprbench::cnn::pb
