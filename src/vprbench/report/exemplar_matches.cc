#include "vprbench/report/exemplar_matches.h"

#include <algorithm>
#include <fstream>
#include <map>

#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/image_codecs.h"
#include "vprbench/io/image_io.h"
#include "vprbench/io/text_fields.h"
#include "vprbench/results/per_query_csv.h"

namespace vprbench::report {

namespace {

// A run's per-query outcomes by query index.
std::map<int, results::PerQueryRow> outcomes_by_query(const std::filesystem::path& file) {
  std::map<int, results::PerQueryRow> out;
  for (auto& row : results::read_per_query_csv(file)) out[static_cast<int>(row.query)] = std::move(row);
  return out;
}

// Images of a dataset folder by their integer name (0.jpg, 0000012.png, ...).
std::map<int, std::filesystem::path> index_images(const std::filesystem::path& folder) {
  std::map<int, std::filesystem::path> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file()) continue;
    const auto index = parse_integer(entry.path().stem().string());
    if (index && *index >= 0 && *index <= INT32_MAX) out.emplace(static_cast<int>(*index), entry.path());
  }
  return out;
}

const cv::Scalar kWhite(255, 255, 255), kInk(40, 40, 40), kGreen(40, 170, 40), kRed(40, 40, 220),
    kNeutral(150, 150, 150);
// Text is sized for the grid being shown shrunk to the report's width (12 columns of ~180 px in ~1200 px).
constexpr int kPad = 8, kFrame = 5, kHeader = 34, kCaption = 26;
constexpr double kFontScale = 0.62;

// The image, or an empty one when it cannot be read: a missing or broken image should cost one tile of the
// figure, not the report (a truncated one is drawn as decoded, as cv::imread drew it).
cv::Mat exemplar_image_or_empty(const std::filesystem::path& file) {
  try {
    ImageReadOptions options;
    options.allow_damaged = true;
    return read_image(file, options).bgr;
  } catch (const Error&) {
    return {};
  }
}

// An image fitted to the tile, or a grey tile saying why there is none.
cv::Mat tile_for(const std::map<int, std::filesystem::path>& images, int index, cv::Size size) {
  cv::Mat tile;
  if (const auto it = images.find(index); it != images.end()) {
    const cv::Mat img = exemplar_image_or_empty(it->second);
    if (!img.empty()) cv::resize(img, tile, size, 0, 0, cv::INTER_AREA);
  }
  if (tile.empty()) {
    tile = cv::Mat(size, CV_8UC3, cv::Scalar(225, 225, 225));
    cv::putText(tile, index < 0 ? "no match" : "missing", {6, size.height / 2}, cv::FONT_HERSHEY_SIMPLEX, kFontScale,
                kInk, 1, cv::LINE_AA);
  }
  return tile;
}

void put_centred(cv::Mat& canvas, std::string text, int cx, int baseline_y, int max_width) {
  int base = 0;
  cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, kFontScale, 1, &base);
  while (size.width > max_width && text.size() > 2) {
    text.pop_back();
    size = cv::getTextSize(text + ".", cv::FONT_HERSHEY_SIMPLEX, kFontScale, 1, &base);
    if (size.width <= max_width) text += ".";
  }
  cv::putText(canvas, text, {cx - size.width / 2, baseline_y}, cv::FONT_HERSHEY_SIMPLEX, kFontScale, kInk, 1,
              cv::LINE_AA);
}

}  // namespace

ExemplarResult write_exemplar_grid(const results::ResultsDocument& data, const std::string& dataset,
                                   const std::filesystem::path& outdir, const std::filesystem::path& png,
                                   const ExemplarOptions& options) {
  ExemplarResult result;
  const auto runs = data.runs_of(dataset);
  if (runs.empty()) {
    result.note = "no runs of this dataset";
    return result;
  }
  // Per technique: its per-query outcomes (when its CSV exists).
  std::vector<std::pair<const results::RunRecord*, std::map<int, results::PerQueryRow>>> columns;
  for (const results::RunRecord* run : runs) {
    if (run->per_query_csv.empty()) continue;
    const auto file = outdir / run->per_query_csv;
    if (!std::filesystem::exists(file)) continue;
    columns.emplace_back(run, outcomes_by_query(file));
  }
  if (columns.empty()) {
    result.note = "per-query CSVs not found";
    return result;
  }
  const std::filesystem::path root = runs.front()->dataset.path;
  const auto query_images = index_images(root / "query");
  const auto ref_images = index_images(root / "ref");
  if (query_images.empty() || ref_images.empty()) {
    result.note = "dataset images not found under " + (root.empty() ? std::string("(no path)") : root.string());
    return result;
  }

  std::size_t num_queries = runs.front()->dataset.queries;
  if (num_queries == 0) num_queries = columns.front().second.empty() ? 0 : columns.front().second.rbegin()->first + 1;
  if (options.queries.empty()) {
    const int count = std::max(1, std::min<int>(options.count, static_cast<int>(num_queries)));
    for (int i = 0; i < count; ++i)
      result.queries.push_back(static_cast<int>((i + 0.5) * static_cast<double>(num_queries) / count));
  } else {
    for (const int q : options.queries) {
      if (q >= 0 && static_cast<std::size_t>(q) < num_queries)
        result.queries.push_back(q);
      else
        result.note += (result.note.empty() ? "" : "; ") + std::string("query ") + std::to_string(q) +
                       " is out of range (dataset has " + std::to_string(num_queries) + ")";
    }
  }
  if (result.queries.empty()) return result;

  // Tile size from the first query image's aspect ratio, bounded so odd images do not wreck the layout.
  const int th = std::max(16, options.tile_height);
  int tw = th * 4 / 3;
  if (const cv::Mat first = exemplar_image_or_empty(query_images.begin()->second); !first.empty())
    tw = std::clamp(th * first.cols / std::max(1, first.rows), th / 2, th * 3);
  const cv::Size tile(tw, th);
  const int cell_w = tw + 2 * kFrame + kPad, cell_h = th + 2 * kFrame + kCaption + kPad;
  const int ncols = static_cast<int>(columns.size()) + 2;
  const int nrows = static_cast<int>(result.queries.size());
  cv::Mat canvas(kHeader + nrows * cell_h + kPad, ncols * cell_w + kPad, CV_8UC3, kWhite);

  std::vector<std::string> headers{"Query"};
  for (const auto& [run, outcomes] : columns) headers.push_back(run->technique.name);
  headers.push_back("Ground truth");
  for (int c = 0; c < ncols; ++c)
    put_centred(canvas, headers[static_cast<std::size_t>(c)], kPad + c * cell_w + (cell_w - kPad) / 2, kHeader - 11,
                cell_w - kPad);

  const auto place = [&](int row, int col, const cv::Mat& img, const cv::Scalar& frame, const std::string& caption) {
    const int x = kPad + col * cell_w, y = kHeader + row * cell_h;
    cv::rectangle(canvas, cv::Rect(x, y, tw + 2 * kFrame, th + 2 * kFrame), frame, cv::FILLED);
    img.copyTo(canvas(cv::Rect(x + kFrame, y + kFrame, tw, th)));
    put_centred(canvas, caption, x + (tw + 2 * kFrame) / 2, y + th + 2 * kFrame + kCaption - 7, tw + 2 * kFrame);
  };
  for (int r = 0; r < nrows; ++r) {
    const int q = result.queries[static_cast<std::size_t>(r)];
    place(r, 0, tile_for(query_images, q, tile), kWhite, "query " + std::to_string(q));
    std::vector<int> gt;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto& outcomes = columns[c].second;
      const auto it = outcomes.find(q);
      if (it == outcomes.end()) {
        place(r, static_cast<int>(c) + 1, tile_for(ref_images, -1, tile), kNeutral, "not in CSV");
        continue;
      }
      if (gt.empty()) gt = it->second.ground_truth;
      place(r, static_cast<int>(c) + 1, tile_for(ref_images, it->second.top1_ref, tile),
            it->second.correct ? kGreen : kRed,
            "ref " + std::to_string(it->second.top1_ref) + (it->second.correct ? " correct" : " wrong"));
    }
    // The ground-truth reference closest to the query's own index (the usual ±k-frame truth is centred there).
    if (gt.empty()) {
      place(r, ncols - 1, tile_for(ref_images, -1, tile), kWhite, "new place");
    } else {
      const int g =
          *std::min_element(gt.begin(), gt.end(), [q](int a, int b) { return std::abs(a - q) < std::abs(b - q); });
      place(r, ncols - 1, tile_for(ref_images, g, tile), kWhite, "ref " + std::to_string(g));
    }
  }
  std::vector<unsigned char> bytes;
  try {
    bytes = encode_png(canvas, 1, PngRowFilter::kUp);  // photographs: 25% smaller than -1's Sub + RLE, as fast
  } catch (const Error& e) {
    throw Error(png.string() + ": cannot encode the exemplar grid as PNG (" + e.what() + ")");
  }
  write_file_atomically(png, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  result.png = png;
  return result;
}

}  // namespace vprbench::report
