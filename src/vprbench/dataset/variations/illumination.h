#pragma once
// Illumination changes of the variation generator (docs/invariance.md, "Making a variation-quantified set"), each on an
// 8-bit BGR image and each with one stated parameter. Exposure, directional light and colour temperature act in linear
// light (the sRGB transfer function undone and redone); gamma acts on the encoded values; noise on the 8-bit values.
#include <cstdint>
#include <string_view>

#include <opencv2/core.hpp>

namespace vprbench {

// The sRGB transfer function (IEC 61966-2-1) on [0, 1].
double srgb_to_linear(double encoded);
double linear_to_srgb(double linear);

// Global exposure: linear * 2^ev, clipped to [0, 1].
cv::Mat apply_exposure(const cv::Mat& bgr, double ev);

// out = 255 * (in / 255)^gamma on the encoded values (gamma > 1 darkens the mid-tones; 1 is the identity).
cv::Mat apply_gamma(const cv::Mat& bgr, double gamma);

// A directional light. Azimuth in the image plane, counter-clockwise from the image's +x (right) axis
// towards its top: 0 = from the right, 90 = from above, 180 = from the left. Elevation above the image
// plane: 90 = along the optical axis, from the camera.
struct DirectionalLight {
  double azimuth_deg = 0;
  double elevation_deg = 90;
};

// The surface the light falls on: a height field towards the camera over normalised image coordinates
// u = (x - cx) / (w / 2), v = (y - cy) / (w / 2):
//   h(u, v) = curvature / 2 * (u^2 + v^2) + relief * G(L)(u, v),
// a "tunnel" whose edges come towards the camera (like the walls, floor and ceiling of a corridor or a
// street), plus, with relief > 0, bumps fitted from the image's own grey level L in [0, 1] blurred by a
// Gaussian of sigma = 1% of the width (bright = raised). Normal n = normalise(-dh/du, -dh/dv, 1).
struct SurfaceModel {
  double curvature = 1.0;  // at the left and right edges the surface leans 45 degrees
  double relief = 0.0;     // 0 = the smooth tunnel alone
  double ambient = 0.2;    // the part of the light that ignores the surface's orientation
};

// Lambertian relighting: the photograph is taken to be lit by a light from the camera (elevation 90), and
// each pixel's linear intensity is multiplied by
//   s = (ambient + (1 - ambient) max(0, n . l)) / (ambient + (1 - ambient) max(0, n . l0)),
// l the light's unit direction (cos e cos a, -cos e sin a, sin e) in (x right, y down, z towards the
// camera), l0 = (0, 0, 1). So a light from the camera changes nothing, and a light from the left brightens
// what faces left (the right-hand side of the tunnel). Clipped to [0, 1].
cv::Mat apply_directional_light(const cv::Mat& bgr, const DirectionalLight& light, const SurfaceModel& surface);

// The chromaticity (CIE 1931 x, y) of a black body at `kelvin` (1667..25000 K), from the cubic spline fit
// of the Planckian locus by Kim et al. (2002; US patent 7024034).
cv::Vec2d planckian_chromaticity(double kelvin);

// Linear-light channel gains (B, G, R order, as OpenCV stores pixels) of a scene lit by a black body at
// `kelvin` and seen by a camera balanced for 6500 K: rgb(T) / rgb(6500 K), rgb from the chromaticity at
// luminance Y = 1 through the XYZ -> linear sRGB matrix, then scaled so that a grey keeps its luminance
// (0.2126 R + 0.7152 G + 0.0722 B = 1). 6500 K gives (1, 1, 1). Throws outside 1667..25000 K.
cv::Vec3d colour_temperature_gains(double kelvin);
cv::Mat apply_colour_temperature(const cv::Mat& bgr, double kelvin);

// Additive Gaussian noise on the 8-bit values at a signal-to-noise ratio of `snr_db`:
//   sigma = sqrt(P / 10^(snr_db / 10)), P = the mean of the squared values of this image (every channel),
// rounded and clipped to 0..255. The normal draws come from std::mt19937_64 (fixed by the standard) through
// Box-Muller, so one seed gives the same pixels with any compiler and library.
cv::Mat add_sensor_noise(const cv::Mat& bgr, double snr_db, std::uint64_t seed);

// The noise seed of one image: a mix of the run's seed and the image's name (its path in the set), so that
// every image has its own noise and none depends on the order the images are written in.
std::uint64_t image_noise_seed(std::uint64_t seed, std::string_view image_name);

}  // namespace vprbench
