#include "vprbench/metrics/statistics/kendall_tau.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "vprbench/core/error.h"

namespace vprbench::stats {

namespace {

int kendall_sign(double a, double b) { return (a > b) - (a < b); }

}  // namespace

double kendall_tau_b(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) {
    std::string message = "kendall tau: the two score vectors differ in length (";
    message.append(std::to_string(x.size())).append(" vs ").append(std::to_string(y.size())).append(")");
    throw Error(message);
  }
  if (x.size() < 2)
    throw Error(std::string("kendall tau: needs at least 2 items, got ").append(std::to_string(x.size())));
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::isnan(x[i]) || std::isnan(y[i]))
      throw Error(std::string("kendall tau: NaN score at item ").append(std::to_string(i)));
  }
  // Pair counts fit int64 for any n this is meant for; doubles only for the final ratio.
  std::int64_t concordant = 0, discordant = 0, tied_x = 0, tied_y = 0;
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const int sx = kendall_sign(x[i], x[j]);
      const int sy = kendall_sign(y[i], y[j]);
      if (sx == 0) ++tied_x;
      if (sy == 0) ++tied_y;
      if (sx * sy > 0) ++concordant;
      if (sx * sy < 0) ++discordant;
    }
  }
  const auto pairs = static_cast<std::int64_t>(n) * static_cast<std::int64_t>(n - 1) / 2;
  const double denominator = std::sqrt(static_cast<double>(pairs - tied_x) * static_cast<double>(pairs - tied_y));
  if (denominator == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(concordant - discordant) / denominator;
}

}  // namespace vprbench::stats
