#include "vprbench/dataset/ground_truth.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"
#include "vprbench/io/pickle.h"

namespace vprbench {

namespace fs = std::filesystem;

bool GroundTruth::contains(std::size_t q, int ref) const {
  if (q >= refs.size()) return false;
  return std::binary_search(refs[q].begin(), refs[q].end(), ref);
}

std::size_t GroundTruth::num_true_negatives() const {
  return static_cast<std::size_t>(std::count_if(refs.begin(), refs.end(), [](const auto& r) { return r.empty(); }));
}

namespace {

// Turns one query's raw indices into the sorted, unique, in-range list, counting what changed.
// `padding` (-1) entries are VPR-Bench's "no match" marker ([-1]) or the fill of a (Q, K) array: not counted.
class ListCleaner {
 public:
  ListCleaner(std::size_t num_refs, GroundTruthLoadReport& report) : num_refs_(num_refs), report_(report) {}

  std::vector<int> clean(const std::vector<std::int64_t>& raw, bool minus_one_is_padding) {
    const bool all_minus_one =
        !raw.empty() && std::all_of(raw.begin(), raw.end(), [](std::int64_t v) { return v == -1; });
    std::vector<int> kept;
    if (all_minus_one) return kept;  // a true negative
    kept.reserve(raw.size());
    for (const std::int64_t v : raw) {
      if (v == -1 && minus_one_is_padding) continue;
      // num_refs == 0: the map size is unknown, so only negatives can be recognised as wrong.
      const bool in_range = v >= 0 && v <= std::numeric_limits<int>::max() &&
                            (num_refs_ == 0 || static_cast<std::uint64_t>(v) < num_refs_);
      if (!in_range) {
        ++report_.dropped_out_of_range;
        continue;
      }
      kept.push_back(static_cast<int>(v));
    }
    std::vector<int> sorted = kept;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    if (sorted != kept) ++report_.reordered_lists;
    return sorted;
  }

 private:
  std::size_t num_refs_;
  GroundTruthLoadReport& report_;
};

[[noreturn]] void fail(const fs::path& file, const std::string& problem) { throw Error(file.string() + ": " + problem); }

// An integer ref index from a pickled value: int, bool, integral float, or a numpy integer scalar.
std::int64_t index_of(const PyValue& v, const fs::path& file, std::size_t row) {
  const auto where = "row " + std::to_string(row) + ": ";
  switch (v.type) {
    case PyValue::Type::kInt: return v.integer;
    case PyValue::Type::kFloat:
      if (std::isfinite(v.number) && v.number == std::floor(v.number) && std::fabs(v.number) < 9.007199254740992e15)
        return static_cast<std::int64_t>(v.number);
      fail(file, where + "ref index " + std::to_string(v.number) + " is not an integer");
    case PyValue::Type::kArray:
      if (v.array && v.array->shape.empty() && v.array->is_numeric()) {
        try {
          return v.array->as_int64(0);
        } catch (const Error& e) {
          fail(file, where + e.what());
        }
      }
      break;
    default: break;
  }
  fail(file, where + "ground-truth list holds something other than integer ref indices");
}

// The ref indices of one row's second column: a list, tuple, ndarray, or a lone integer.
std::vector<std::int64_t> indices_of(const PyValue& v, const fs::path& file, std::size_t row) {
  std::vector<std::int64_t> out;
  if (v.type == PyValue::Type::kList || v.type == PyValue::Type::kTuple) {
    out.reserve(v.items.size());
    for (const auto& item : v.items) {
      if (!item) fail(file, "row " + std::to_string(row) + ": empty item");
      out.push_back(index_of(*item, file, row));
    }
    return out;
  }
  if (v.type == PyValue::Type::kArray && v.array && !v.array->shape.empty()) {
    const NpyArray& a = *v.array;
    if (a.shape.size() != 1) fail(file, "row " + std::to_string(row) + ": ref index array is not 1-d");
    if (!a.is_numeric()) fail(file, "row " + std::to_string(row) + ": ref index array of dtype '" + a.descr + "' is not numeric");
    for (std::size_t i = 0; i < a.size(); ++i) {
      try {
        out.push_back(a.as_int64(i));
      } catch (const Error& e) {
        fail(file, "row " + std::to_string(row) + ": " + e.what());
      }
    }
    return out;
  }
  out.push_back(index_of(v, file, row));
  return out;
}

GroundTruth from_object_array(const NpyArray& a, const fs::path& file, ListCleaner& cleaner) {
  // VPR-Bench: (Q, 2) rows [query index (unused), refs]. A (Q,) array of ref lists is accepted too.
  std::size_t stride = 0;
  if (a.shape.size() == 2 && a.shape[1] == 2) stride = 2;
  else if (a.shape.size() == 1) stride = 1;
  else fail(file, "object array of shape " + [&] {
         std::string s = "(";
         for (auto d : a.shape) s += std::to_string(d) + ",";
         return s + ")";
       }() + " is not VPR-Bench ground truth (expected (Q, 2) rows [query, refs])");
  GroundTruth gt;
  const std::size_t q = a.shape[0];
  if (a.objects.size() != q * stride) fail(file, "object array holds fewer items than its shape");
  gt.refs.reserve(q);
  for (std::size_t i = 0; i < q; ++i) {
    const auto& value = a.objects[i * stride + stride - 1];
    if (!value) fail(file, "row " + std::to_string(i) + ": missing refs");
    gt.refs.push_back(cleaner.clean(indices_of(*value, file, i), /*minus_one_is_padding=*/false));
  }
  return gt;
}

GroundTruth from_numeric_array(const NpyArray& a, const fs::path& file, ListCleaner& cleaner) {
  if (a.kind == NpyArray::Kind::kBool || !a.is_numeric())
    fail(file, "ground-truth array of dtype '" + a.descr + "' is not integer ref indices");
  if (a.shape.empty() || a.shape.size() > 2)
    fail(file, "ground-truth array must be (Q,) or (Q, K), not " + std::to_string(a.shape.size()) + "-d");
  GroundTruth gt;
  const std::size_t q = a.shape[0];
  const std::size_t k = a.shape.size() == 2 ? a.shape[1] : 1;
  gt.refs.reserve(q);
  std::vector<std::int64_t> row(k);
  for (std::size_t i = 0; i < q; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      try {
        row[j] = a.as_int64(i * k + j);
      } catch (const Error& e) {
        fail(file, "row " + std::to_string(i) + ": " + e.what());
      }
    }
    gt.refs.push_back(cleaner.clean(row, /*minus_one_is_padding=*/true));
  }
  return gt;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::optional<std::int64_t> parse_int(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

GroundTruth from_csv(const fs::path& file, ListCleaner& cleaner) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "cannot open file");
  std::string line;
  std::size_t line_no = 0;
  bool header_seen = false;
  GroundTruth gt;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view text = trim(line);
    if (!header_seen) {
      std::string_view h = text;
      if (h.size() >= 3 && h.substr(0, 3) == "\xEF\xBB\xBF") h.remove_prefix(3);  // a UTF-8 BOM
      if (h != "query,refs") fail(file, "line 1: expected the header 'query,refs'");
      header_seen = true;
      continue;
    }
    if (text.empty()) continue;
    const auto where = "line " + std::to_string(line_no) + ": ";
    const auto comma = text.find(',');
    if (comma == std::string_view::npos) fail(file, where + "expected 'query,refs'");
    const auto query = parse_int(trim(text.substr(0, comma)));
    if (!query) fail(file, where + "query '" + std::string(trim(text.substr(0, comma))) + "' is not an integer");
    if (*query != static_cast<std::int64_t>(gt.refs.size()))
      fail(file, where + "query " + std::to_string(*query) + " out of order (expected " +
                     std::to_string(gt.refs.size()) + "; rows must list queries 0..Q-1 in order)");
    std::string_view refs = trim(text.substr(comma + 1));
    if (refs.size() >= 2 && refs.front() == '"' && refs.back() == '"') refs = trim(refs.substr(1, refs.size() - 2));
    std::vector<std::int64_t> raw;
    while (!refs.empty()) {
      const auto space = refs.find_first_of(" \t");
      const std::string_view token = refs.substr(0, space);
      const auto v = parse_int(token);
      if (!v) fail(file, where + "ref '" + std::string(token) + "' is not an integer");
      raw.push_back(*v);
      refs = space == std::string_view::npos ? std::string_view() : trim(refs.substr(space));
    }
    gt.refs.push_back(cleaner.clean(raw, /*minus_one_is_padding=*/false));
  }
  if (in.bad()) fail(file, "read error");
  if (!header_seen) fail(file, "empty file (expected the header 'query,refs')");
  return gt;
}

}  // namespace

GroundTruth load_ground_truth_file(const fs::path& file, std::size_t num_refs, GroundTruthLoadReport* report) {
  GroundTruthLoadReport local;
  GroundTruthLoadReport& r = report ? *report : local;
  r = GroundTruthLoadReport{};
  r.file = file;
  std::error_code ec;
  if (!fs::exists(file, ec)) fail(file, "ground-truth file does not exist");
  ListCleaner cleaner(num_refs, r);
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  GroundTruth gt;
  if (ext == ".csv") {
    gt = from_csv(file, cleaner);
  } else if (ext == ".npy") {
    const NpyArray a = read_npy(file, /*allow_objects=*/true);
    gt = a.kind == NpyArray::Kind::kObject ? from_object_array(a, file, cleaner) : from_numeric_array(a, file, cleaner);
  } else {
    fail(file, "unknown ground-truth format (expected .npy or .csv)");
  }
  if (gt.refs.empty()) fail(file, "ground truth lists no queries");
  return gt;
}

fs::path find_ground_truth_file(const fs::path& dataset_dir) {
  std::error_code ec;
  for (const char* name : {"ground_truth_new.npy", "ground_truth.csv"}) {
    const fs::path candidate = dataset_dir / name;
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  throw Error(dataset_dir.string() + ": no ground-truth file (ground_truth_new.npy or ground_truth.csv)");
}

}  // namespace vprbench
