#include "vprbench/results/sweep_record.h"

namespace vprbench::results {

std::string SweepDocument::value_label(const SweepPoint& point) {
  std::string label;
  for (std::size_t i = 0; i < point.values.size(); ++i) label.append(i ? " / " : "").append(point.values[i]);
  return label;
}

std::string SweepDocument::parameter_label() const {
  std::string label;
  for (std::size_t i = 0; i < parameters.size(); ++i) label.append(i ? " / " : "").append(parameters[i]);
  return label;
}

}  // namespace vprbench::results
