#include "vprbench/dataset/variations/illumination.h"
#include "vprbench/dataset/variations/angles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"

namespace vprbench {

namespace {

void need_bgr8(const cv::Mat& bgr, const char* what) {
  if (bgr.type() != CV_8UC3) throw Error(std::string(what) + ": expected an 8-bit BGR image");
}

// A 256-entry table from a function of the encoded value in [0, 1] to [0, 1].
template <typename F>
cv::Mat apply_table(const cv::Mat& bgr, F f) {
  cv::Mat table(1, 256, CV_8U);
  for (int i = 0; i < 256; ++i)
    table.at<uchar>(i) = cv::saturate_cast<uchar>(255.0 * std::clamp(f(i / 255.0), 0.0, 1.0));
  cv::Mat out;
  cv::LUT(bgr, table, out);
  return out;
}

// Encodes linear light to 8 bits: round(255 * linear_to_srgb(x)) for x clipped to [0, 1], without a pow()
// per pixel. `steps_[k - 1]` is the linear value where that rounding steps up to k (the transfer function is
// monotonic); a table over [0, 1] gives a guess that one or two comparisons with the steps make exact.
class LinearTo8Bit {
 public:
  LinearTo8Bit() {
    for (int k = 1; k < 256; ++k) steps_[static_cast<std::size_t>(k - 1)] = srgb_to_linear((k - 0.5) / 255.0);
    for (std::size_t i = 0; i < guess_.size(); ++i) {
      const double x = static_cast<double>(i) / (guess_.size() - 1);
      guess_[i] = static_cast<uchar>(std::upper_bound(steps_.begin(), steps_.end(), x) - steps_.begin());
    }
  }
  uchar operator()(double linear) const {
    const double x = std::clamp(linear, 0.0, 1.0);
    int k = guess_[static_cast<std::size_t>(x * (guess_.size() - 1))];
    while (k < 255 && x >= steps_[static_cast<std::size_t>(k)]) ++k;
    while (k > 0 && x < steps_[static_cast<std::size_t>(k - 1)]) --k;
    return static_cast<uchar>(k);
  }

 private:
  std::array<double, 255> steps_{};
  std::array<uchar, 16384> guess_{};
};

// Multiplies each pixel's linear intensity by gains(x, y) (per channel) and re-encodes.
template <typename G>
cv::Mat scale_linear(const cv::Mat& bgr, G gains) {
  std::array<double, 256> linear{};
  for (int i = 0; i < 256; ++i) linear[static_cast<std::size_t>(i)] = srgb_to_linear(i / 255.0);
  static const LinearTo8Bit encode;
  cv::Mat out(bgr.size(), CV_8UC3);
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b in = bgr.at<cv::Vec3b>(y, x);
      const cv::Vec3d g = gains(x, y);
      cv::Vec3b& o = out.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) o[c] = encode(linear[in[c]] * g[c]);
    }
  return out;
}

// SplitMix64's finaliser: spreads every input bit over the whole word.
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A uniform draw in (0, 1) from the top 53 bits (never 0, so that log() is finite).
double uniform_open(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0; }

}  // namespace

double srgb_to_linear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

double linear_to_srgb(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }

cv::Mat apply_exposure(const cv::Mat& bgr, double ev) {
  need_bgr8(bgr, "exposure");
  if (!std::isfinite(ev) || std::abs(ev) > 20)
    throw Error("exposure: EV must be within -20..20, got " + number_text(ev));
  const double gain = std::exp2(ev);
  return apply_table(bgr, [gain](double v) { return linear_to_srgb(std::min(1.0, srgb_to_linear(v) * gain)); });
}

cv::Mat apply_gamma(const cv::Mat& bgr, double gamma) {
  need_bgr8(bgr, "gamma");
  if (!std::isfinite(gamma) || gamma <= 0 || gamma > 20)
    throw Error("gamma: must be in (0, 20], got " + number_text(gamma));
  return apply_table(bgr, [gamma](double v) { return std::pow(v, gamma); });
}

cv::Mat apply_directional_light(const cv::Mat& bgr, const DirectionalLight& light, const SurfaceModel& surface) {
  need_bgr8(bgr, "directional light");
  if (!(light.elevation_deg >= 0 && light.elevation_deg <= 90) || !std::isfinite(light.azimuth_deg))
    throw Error("directional light: elevation must be within 0..90 degrees, got " + number_text(light.elevation_deg));
  if (!(surface.ambient >= 0 && surface.ambient <= 1) || !std::isfinite(surface.curvature) ||
      !std::isfinite(surface.relief))
    throw Error("directional light: ambient must be within 0..1, curvature and relief finite");
  const double ce = std::cos(radians(light.elevation_deg)), se = std::sin(radians(light.elevation_deg));
  const cv::Vec3d l(ce * std::cos(radians(light.azimuth_deg)), -ce * std::sin(radians(light.azimuth_deg)), se);
  const double cx = (bgr.cols - 1) / 2.0, cy = (bgr.rows - 1) / 2.0, half_width = bgr.cols / 2.0;

  // The relief's slopes per unit of u (pixels per unit = w / 2).
  cv::Mat du, dv;
  if (surface.relief != 0) {
    cv::Mat grey, smooth;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    grey.convertTo(grey, CV_32F, 1.0 / 255.0);
    const double sigma = std::max(1.0, 0.01 * bgr.cols);
    cv::GaussianBlur(grey, smooth, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
    cv::Sobel(smooth, du, CV_32F, 1, 0, 3, surface.relief * half_width / 8.0, 0, cv::BORDER_REPLICATE);
    cv::Sobel(smooth, dv, CV_32F, 0, 1, 3, surface.relief * half_width / 8.0, 0, cv::BORDER_REPLICATE);
  }
  const double a = surface.ambient;
  return scale_linear(bgr, [&](int x, int y) {
    const double u = (x - cx) / half_width, v = (y - cy) / half_width;
    double hu = surface.curvature * u, hv = surface.curvature * v;
    if (surface.relief != 0) {
      hu += du.at<float>(y, x);
      hv += dv.at<float>(y, x);
    }
    const double norm = std::sqrt(hu * hu + hv * hv + 1);
    const double lit = (-hu * l[0] - hv * l[1] + l[2]) / norm;  // n . l
    const double s = (a + (1 - a) * std::max(0.0, lit)) / (a + (1 - a) / norm);
    return cv::Vec3d(s, s, s);
  });
}

cv::Vec2d planckian_chromaticity(double t) {
  if (!(t >= 1667 && t <= 25000))
    throw Error("colour temperature: must be within 1667..25000 K, got " + number_text(t));
  const double t2 = t * t, t3 = t2 * t;
  const double x = t <= 4000 ? -0.2661239e9 / t3 - 0.2343589e6 / t2 + 0.8776956e3 / t + 0.179910
                             : -3.0258469e9 / t3 + 2.1070379e6 / t2 + 0.2226347e3 / t + 0.240390;
  const double x2 = x * x, x3 = x2 * x;
  const double y = t <= 2222   ? -1.1063814 * x3 - 1.34811020 * x2 + 2.18555832 * x - 0.20219683
                   : t <= 4000 ? -0.9549476 * x3 - 1.37418593 * x2 + 2.09137015 * x - 0.16748867
                               : 3.0817580 * x3 - 5.87338670 * x2 + 3.75112997 * x - 0.37001483;
  return {x, y};
}

cv::Vec3d colour_temperature_gains(double kelvin) {
  // Linear sRGB (R, G, B) of the black body's chromaticity at Y = 1 (IEC 61966-2-1 matrix).
  auto rgb = [](double t) {
    const cv::Vec2d xy = planckian_chromaticity(t);
    const double big_x = xy[0] / xy[1], big_y = 1.0, big_z = (1 - xy[0] - xy[1]) / xy[1];
    return cv::Vec3d(3.2406 * big_x - 1.5372 * big_y - 0.4986 * big_z,
                     -0.9689 * big_x + 1.8758 * big_y + 0.0415 * big_z,
                     0.0557 * big_x - 0.2040 * big_y + 1.0570 * big_z);
  };
  const cv::Vec3d at = rgb(kelvin), white = rgb(6500);
  cv::Vec3d g;
  // A black body far from 6500 K can fall outside the sRGB gamut; a channel never goes below 0.
  for (int c = 0; c < 3; ++c) g[c] = std::max(0.0, at[c]) / white[c];
  const double luminance = 0.2126 * g[0] + 0.7152 * g[1] + 0.0722 * g[2];
  return {g[2] / luminance, g[1] / luminance, g[0] / luminance};  // B, G, R
}

cv::Mat apply_colour_temperature(const cv::Mat& bgr, double kelvin) {
  need_bgr8(bgr, "colour temperature");
  const cv::Vec3d gains = colour_temperature_gains(kelvin);
  return scale_linear(bgr, [&](int, int) { return gains; });
}

cv::Mat add_sensor_noise(const cv::Mat& bgr, double snr_db, std::uint64_t seed) {
  need_bgr8(bgr, "noise");
  if (!std::isfinite(snr_db) || snr_db < -20 || snr_db > 120)
    throw Error("noise: SNR must be within -20..120 dB, got " + number_text(snr_db));
  const cv::Mat src = bgr.isContinuous() ? bgr : bgr.clone();
  double power = 0;
  const cv::Mat flat = src.reshape(1, 1);
  for (int i = 0; i < flat.cols; ++i) power += static_cast<double>(flat.at<uchar>(i)) * flat.at<uchar>(i);
  power /= std::max(1, flat.cols);
  const double sigma = std::sqrt(power / std::pow(10.0, snr_db / 10));
  std::mt19937_64 rng(seed);
  cv::Mat out(bgr.size(), CV_8UC3);
  const uchar* in = src.ptr<uchar>(0);
  uchar* o = out.ptr<uchar>(0);
  const std::size_t n = src.total() * 3;
  for (std::size_t i = 0; i < n; i += 2) {
    // Box-Muller: two independent standard normals from two uniforms.
    const double r = std::sqrt(-2 * std::log(uniform_open(rng))), angle = 2 * std::numbers::pi * uniform_open(rng);
    o[i] = cv::saturate_cast<uchar>(in[i] + sigma * r * std::cos(angle));
    if (i + 1 < n) o[i + 1] = cv::saturate_cast<uchar>(in[i + 1] + sigma * r * std::sin(angle));
  }
  return out;
}

std::uint64_t image_noise_seed(std::uint64_t seed, std::string_view image_name) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a over the name
  for (const unsigned char c : image_name) hash = (hash ^ c) * 0x100000001b3ULL;
  return mix64(mix64(seed) ^ hash);
}

}  // namespace vprbench
