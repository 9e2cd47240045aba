#include "vprbench/results/statistics_record.h"

namespace vprbench::results {

std::optional<PairedMetricTest> DatasetStatistics::find(const std::string& a, const std::string& b,
                                                        const std::string& metric) const {
  for (const auto& test : paired) {
    if (test.metric != metric) continue;
    if (test.a == a && test.b == b) return test;
    if (test.a == b && test.b == a) {
      PairedMetricTest flipped = test;
      flipped.a = a;
      flipped.b = b;
      flipped.difference = -test.difference;
      flipped.lower = -test.upper;
      flipped.upper = -test.lower;
      return flipped;
    }
  }
  return std::nullopt;
}

const DatasetStatistics* StatisticsRecord::find(const std::string& dataset) const {
  for (const auto& d : datasets)
    if (d.dataset == dataset) return &d;
  return nullptr;
}

}  // namespace vprbench::results
