#include "vprbench/report/value_text.h"

#include <cstdio>

#include "vprbench/core/number_text.h"

namespace vprbench::report {

namespace {

// Seconds shown as milliseconds with three significant digits (whole milliseconds from 100 up).
std::string ms_text(double seconds) {
  const double ms = seconds * 1e3;
  char buf[32];
  std::snprintf(buf, sizeof buf, ms >= 100 ? "%.0f" : "%#.3g", ms);
  return buf;
}

std::string bytes_text(double bytes) {
  if (bytes < 1024) return fixed_text(bytes, 0) + " B";
  if (bytes < 1024.0 * 1024) return fixed_text(bytes / 1024, 1) + " KiB";
  return fixed_text(bytes / (1024.0 * 1024), 2) + " MiB";
}

}  // namespace

std::string value_text(double v, results::Unit unit) {
  switch (unit) {
    case results::Unit::kSeconds:
      return ms_text(v);
    case results::Unit::kBytes:
      return bytes_text(v);
    case results::Unit::kScore:
      break;
  }
  return fixed_text(v, 3);
}

std::string value_text(const MetricValue& v, results::Unit unit) { return v.value ? value_text(*v.value, unit) : "—"; }

}  // namespace vprbench::report
