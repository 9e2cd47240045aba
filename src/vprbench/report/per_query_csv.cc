#include "vprbench/report/per_query_csv.h"

#include <cmath>
#include <sstream>

#include "vprbench/io/atomic_file.h"

namespace vprbench {

void write_per_query_csv(const std::filesystem::path& file, const std::vector<QueryRanking>& rankings,
                         const GroundTruth& gt) {
  std::ostringstream out;
  out.precision(17);
  out << "query,top1_ref,score,correct,ground_truth\n";
  for (std::size_t q = 0; q < rankings.size(); ++q) {
    const auto& r = rankings[q];
    const bool correct = r.top1_ref >= 0 && gt.contains(q, r.top1_ref);
    out << q << ',' << r.top1_ref << ',';
    if (std::isfinite(r.top1_score)) out << r.top1_score;
    else out << "nan";
    out << ',' << (correct ? 1 : 0) << ',';
    for (std::size_t i = 0; i < gt.refs[q].size(); ++i) out << (i ? " " : "") << gt.refs[q][i];
    out << '\n';
  }
  write_file_atomically(file, out.str());
}

}  // namespace vprbench
