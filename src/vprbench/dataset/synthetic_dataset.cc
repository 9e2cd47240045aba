#include "vprbench/dataset/synthetic_dataset.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/image_codecs.h"

namespace vprbench {

namespace fs = std::filesystem;

void SyntheticDatasetOptions::check() const {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw Error("synthetic dataset: " + what);
  };
  need(frames >= 2 && frames <= 100000, "frames must be in 2..100000, got " + std::to_string(frames));
  need(width >= 16 && height >= 16 && width <= 4096 && height <= 4096,
       "frame size must be within 16..4096 px, got " + std::to_string(width) + "x" + std::to_string(height));
  need(stride >= 1, "stride must be >= 1 px, got " + std::to_string(stride));
  need(lateral_shift_x >= 0 && 2 * lateral_shift_x < stride,
       "lateral_shift_x must be in 0..stride/2 (so a query stays nearest its own place), got " +
           std::to_string(lateral_shift_x));
  need(lateral_shift_y >= 0 && lateral_shift_y < height / 2, "lateral_shift_y must be in 0..height/2");
  need(gain > 0 && gamma > 0 && noise_sigma >= 0, "gain and gamma must be > 0, noise_sigma >= 0");
  need(tolerance >= 0, "tolerance must be >= 0");
}

namespace {

// Integer draws from mt19937's raw output: std::uniform_int_distribution is implementation-defined,
// and the dataset must have the same bytes with any standard library.
class Draw {
 public:
  explicit Draw(std::uint32_t seed) : rng_(seed) {}
  int in(int lo, int hi) { return lo + static_cast<int>(rng_() % static_cast<std::uint32_t>(hi - lo + 1)); }
  cv::Scalar colour(int lo = 0, int hi = 255) { return cv::Scalar(in(lo, hi), in(lo, hi), in(lo, hi)); }
  std::uint32_t raw() { return rng_(); }

 private:
  std::mt19937 rng_;
};

// The route: a sky-to-ground gradient, then blocks of "buildings" with windows, discs, poles and
// stripes, so that every stretch of the panorama looks different from the others.
cv::Mat render_panorama(const SyntheticDatasetOptions& o, int width, int height) {
  Draw draw(o.seed);
  cv::Mat pano(height, width, CV_8UC3);
  const int horizon = height * 3 / 5;
  for (int y = 0; y < height; ++y) {
    const int sky = 150 + 80 * y / std::max(1, horizon);
    const cv::Scalar c = y < horizon ? cv::Scalar(230, std::min(255, sky), 160) : cv::Scalar(70, 90, 100);
    pano.row(y).setTo(c);
  }
  for (int x = 0; x < width;) {
    const int w = draw.in(height / 6, height / 2);
    const int top = draw.in(height / 10, horizon - height / 8);
    const cv::Scalar wall = draw.colour(30, 220);
    cv::rectangle(pano, {x, top}, {x + w, horizon}, wall, cv::FILLED);
    // Windows: a grid with a per-building size and pitch.
    const int ww = draw.in(4, 12), wh = draw.in(5, 14), pitch_x = ww + draw.in(4, 12), pitch_y = wh + draw.in(4, 12);
    const cv::Scalar glass = draw.colour(0, 255);
    for (int wy = top + 6; wy + wh < horizon - 4; wy += pitch_y)
      for (int wx = x + 5; wx + ww < x + w - 3; wx += pitch_x)
        if (draw.in(0, 5) > 0) cv::rectangle(pano, {wx, wy}, {wx + ww, wy + wh}, glass, cv::FILLED);
    // Street furniture in front: discs (trees, signs) and poles.
    for (int k = draw.in(1, 3); k > 0; --k) {
      const cv::Point c(x + draw.in(0, w), draw.in(horizon - height / 6, horizon + height / 6));
      cv::circle(pano, c, draw.in(height / 30 + 2, height / 8), draw.colour(0, 200), cv::FILLED, cv::LINE_AA);
    }
    if (draw.in(0, 1)) {
      const int px = x + draw.in(0, w);
      cv::line(pano, {px, draw.in(height / 5, horizon)}, {px, height - 1}, draw.colour(0, 120), draw.in(2, 5));
    }
    // Ground markings: stripes of varying width.
    for (int sx = x; sx < x + w; sx += draw.in(8, 30))
      cv::line(pano, {sx, horizon + draw.in(height / 10, height / 4)}, {sx + draw.in(5, 20), height - 1},
               draw.colour(60, 200), draw.in(1, 4), cv::LINE_AA);
    x += w + draw.in(0, height / 12);
  }
  // Surface texture baked into the route (the same in both traversals): a smooth random field, so that
  // no region is flat. Real scenes are textured everywhere; on flat regions sensor noise alone would
  // decide gradient-based descriptors. (Pixel-level grain would do the same harm: it decorrelates as
  // soon as the view shifts by a pixel.)
  cv::Mat coarse(height / 12 + 2, width / 12 + 2, CV_32F);
  for (int y = 0; y < coarse.rows; ++y)
    for (int x = 0; x < coarse.cols; ++x) coarse.at<float>(y, x) = static_cast<float>(draw.in(-25, 25));
  cv::Mat field;
  cv::resize(coarse, field, cv::Size(width, height), 0, 0, cv::INTER_CUBIC);
  cv::Mat textured;
  pano.convertTo(textured, CV_32FC3);
  cv::Mat field3;
  cv::merge(std::vector<cv::Mat>{field, field, field}, field3);
  textured += field3;
  textured.convertTo(pano, CV_8UC3);  // saturating
  return pano;
}

// The query's lighting: gain and gamma, a left-to-right brightness ramp, and Gaussian sensor noise
// drawn with Box-Muller from our own integer draws (cv::RNG is deterministic too, but this keeps the
// generator independent of OpenCV's RNG).
cv::Mat change_illumination(const cv::Mat& frame, const SyntheticDatasetOptions& o, Draw& draw) {
  cv::Mat out(frame.size(), frame.type());
  for (int y = 0; y < frame.rows; ++y) {
    const cv::Vec3b* in = frame.ptr<cv::Vec3b>(y);
    cv::Vec3b* dst = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < frame.cols; ++x) {
      const double ramp = o.ramp * (static_cast<double>(x) / std::max(1, frame.cols - 1) * 1.5 - 0.5);
      for (int c = 0; c < 3; ++c) {
        const double u1 = (draw.raw() + 1.0) / 4294967297.0, u2 = draw.raw() / 4294967296.0;
        const double noise = o.noise_sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
        const double v = 255.0 * o.gain * std::pow(in[x][c] / 255.0, o.gamma) + ramp + noise;
        dst[x][c] = static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
  }
  return out;
}

}  // namespace

SyntheticTraversals render_synthetic_traversals(const SyntheticDatasetOptions& options) {
  options.check();
  const int margin = options.lateral_shift_y;
  const int pano_width = (options.frames - 1) * options.stride + options.lateral_shift_x + options.width;
  const cv::Mat pano = render_panorama(options, pano_width, options.height + margin);
  SyntheticTraversals t;
  Draw noise(options.seed ^ 0x9E3779B9u);
  for (int i = 0; i < options.frames; ++i) {
    const int x = i * options.stride;
    t.ref.push_back(pano(cv::Rect(x, margin, options.width, options.height)).clone());
    const cv::Mat seen = pano(cv::Rect(x + options.lateral_shift_x, 0, options.width, options.height));
    t.query.push_back(change_illumination(seen, options, noise));
  }
  return t;
}

std::string synthetic_ground_truth_csv(const SyntheticDatasetOptions& options) {
  options.check();
  std::ostringstream csv;
  csv << "query,refs\n";
  for (int q = 0; q < options.frames; ++q) {
    csv << q << ',';
    const int lo = std::max(0, q - options.tolerance), hi = std::min(options.frames - 1, q + options.tolerance);
    for (int r = lo; r <= hi; ++r) csv << (r > lo ? " " : "") << r;
    csv << '\n';
  }
  return csv.str();
}

void write_synthetic_dataset(const fs::path& dir, const SyntheticDatasetOptions& options) {
  const SyntheticTraversals t = render_synthetic_traversals(options);
  for (const char* part : {"query", "ref"})
    if (fs::exists(dir / part)) throw Error((dir / part).string() + ": already exists; give an empty or new folder");
  for (const char* part : {"query", "ref"}) {
    std::error_code ec;
    fs::create_directories(dir / part, ec);
    if (ec) throw Error((dir / part).string() + ": cannot create folder: " + ec.message());
    const auto& frames = part[0] == 'q' ? t.query : t.ref;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const std::vector<unsigned char> bytes = encode_png(frames[i], 6);
      write_file_atomically(dir / part / (std::to_string(i) + ".png"),
                            std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    }
  }
  write_file_atomically(dir / "ground_truth.csv", synthetic_ground_truth_csv(options));
}

}  // namespace vprbench
