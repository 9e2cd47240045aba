#include "vprbench/dataset/gmberton_names.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "vprbench/core/error.h"
#include "vprbench/io/text_fields.h"

namespace vprbench {

PlanarPoint utm_of_gmberton_name(const std::filesystem::path& image) {
  const std::string name = image.filename().string();
  const auto fail = [&](const std::string& what) -> PlanarPoint {
    throw Error(image.string() + ": image name is not gmberton's @utm_east@utm_north@...: " + what);
  };
  if (name.empty() || name[0] != '@') return fail("it does not start with '@'");
  const auto fields = split_fields(name, '@');  // fields[0] is the empty text before the leading '@'
  // A name with two fields must still close them: "@east@north@.jpg" has fields "", east, north, ".jpg".
  if (fields.size() < 4) return fail("it has fewer than two @-separated fields before the extension");
  PlanarPoint p;
  const char* labels[2] = {"utm_east", "utm_north"};
  double* values[2] = {&p.east, &p.north};
  for (int i = 0; i < 2; ++i) {
    const std::string& text = fields[static_cast<std::size_t>(i) + 1];
    const auto v = parse_number(text);
    if (!v || !std::isfinite(*v))
      return fail(std::string(labels[i]) + " field \"" + text + "\" is not a finite number of metres");
    *values[i] = *v;
  }
  return p;
}

ImagePosition position_of_gmberton_name(const std::filesystem::path& image) {
  const PlanarPoint utm = utm_of_gmberton_name(image);
  ImagePosition p;
  p.utm_east = utm.east;
  p.utm_north = utm.north;
  const auto fields = split_fields(image.filename().string(), '@');
  // The last field is the extension; a field counts only when it comes before it.
  const auto field = [&](std::size_t i) -> std::string {
    return i + 1 < fields.size() ? std::string(trim_field(fields[i])) : std::string();
  };
  const auto number = [&](std::size_t i, double lo, double hi) -> std::optional<double> {
    const std::string text = field(i);
    if (text.empty()) return std::nullopt;
    const auto v = parse_number(text);
    if (!v || !std::isfinite(*v) || *v < lo || *v > hi) return std::nullopt;
    return v;
  };
  if (const auto zone = number(3, 0, 60); zone && *zone == std::floor(*zone)) p.utm_zone = static_cast<int>(*zone);
  if (const std::string letter = field(4); letter.size() == 1 && std::isalpha(static_cast<unsigned char>(letter[0])))
    p.utm_letter = std::string(1, static_cast<char>(std::toupper(static_cast<unsigned char>(letter[0]))));
  p.lat_deg = number(5, -90, 90);
  p.lon_deg = number(6, -180, 180);
  p.heading_deg = number(9, -360, 360);
  return p;
}

namespace {

// gmberton's format_coord: the sign, the integer part zero-padded to `left` digits, then `right` decimals.
std::string gmberton_coordinate_text(double value, int left, int right) {
  char digits[64];
  std::snprintf(digits, sizeof digits, "%.*f", right, std::fabs(value));
  std::string text = digits;
  const std::size_t dot = text.find('.');
  const std::size_t integer_digits = dot == std::string::npos ? text.size() : dot;
  if (integer_digits < static_cast<std::size_t>(left))
    text.insert(0, static_cast<std::size_t>(left) - integer_digits, '0');
  // A value that rounds to zero is written without a sign, as Python prints 0.0.
  const bool negative = value < 0 && text.find_first_not_of("0.") != std::string::npos;
  if (negative) text.insert(0, 1, '-');
  return text;
}

}  // namespace

std::string gmberton_image_name(const ImagePosition& p, const std::string& extension, const std::string& note) {
  std::string name = "@";
  name.append(gmberton_coordinate_text(p.utm_east, 7, 2)).append("@");
  name.append(gmberton_coordinate_text(p.utm_north, 7, 2)).append("@");
  if (p.utm_zone) {
    char zone[16];
    std::snprintf(zone, sizeof zone, "%02d", *p.utm_zone);
    name.append(zone);
  }
  name.append("@").append(p.utm_letter).append("@");
  if (p.lat_deg) name.append(gmberton_coordinate_text(*p.lat_deg, 3, 5));
  name.append("@");
  if (p.lon_deg) name.append(gmberton_coordinate_text(*p.lon_deg, 4, 5));
  name.append("@@@");  // pano_id, tile_num
  if (p.heading_deg) {
    long heading = std::lround(std::fmod(std::fmod(*p.heading_deg, 360.0) + 360.0, 360.0)) % 360;
    char text[16];
    std::snprintf(text, sizeof text, "%03ld", heading);
    name.append(text);
  }
  name.append("@@@@@").append(note).append("@").append(extension);  // pitch, roll, height, timestamp, note
  return name;
}

}  // namespace vprbench
