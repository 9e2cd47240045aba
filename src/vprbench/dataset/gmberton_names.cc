#include "vprbench/dataset/gmberton_names.h"

#include <cmath>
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

}  // namespace vprbench
