#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

// The protobuf wire format, just enough to read a Caffe mean BlobProto and to write small Caffe and ONNX
// model files (the test models with random weights). No schema, no reflection: callers name field numbers.
namespace vprbench::cnn::pb {

class Writer {
 public:
  void varint_field(int field, std::uint64_t value);
  void bytes_field(int field, std::span<const std::uint8_t> bytes);
  void string_field(int field, const std::string& text);
  void message_field(int field, const Writer& message) { bytes_field(field, message.bytes()); }
  void fixed32_field(int field, std::uint32_t value);
  void float_field(int field, float value);
  void packed_floats(int field, std::span<const float> values);
  void packed_varints(int field, std::span<const std::int64_t> values);
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void tag(int field, int wire_type);
  void varint(std::uint64_t value);
  std::vector<std::uint8_t> bytes_;
};

// One field as read: varints and fixed values in `number`, length-delimited payloads in `payload`.
struct Field {
  int number = 0;
  int wire_type = 0;
  std::uint64_t number_value = 0;
  std::span<const std::uint8_t> payload;
};

// Splits a message into its fields. Throws vprbench::Error "<name>: malformed protobuf ..." on bad input.
std::vector<Field> parse_fields(std::span<const std::uint8_t> message, const std::string& name);
// Floats of a field that may be packed (wire type 2) or one fixed32 value (wire type 5).
void append_floats(const Field& field, std::vector<float>& out, const std::string& name);
// Integers of a field that may be packed or one varint.
void append_varints(const Field& field, std::vector<std::int64_t>& out, const std::string& name);

}  // namespace vprbench::cnn::pb
