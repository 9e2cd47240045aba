#include "vprbench/dataset/variations/render_variation.h"

namespace vprbench {

cv::Mat render_variation(const cv::Mat& photograph, const ImageVariation& variation, const CameraModel& camera,
                         const SurfaceModel& surface, std::uint64_t noise_seed) {
  cv::Mat image = photograph;
  // The light belongs to the scene, so it is applied before the camera moves: a lit wall stays lit as it
  // turns away. Exposure, gamma and noise belong to the camera, so they come last.
  if (variation.light) image = apply_directional_light(image, *variation.light, surface);
  if (variation.kelvin != 6500) image = apply_colour_temperature(image, variation.kelvin);
  if (!variation.pose.is_identity()) image = render_view(image, camera, variation.pose);
  if (variation.ev != 0) image = apply_exposure(image, variation.ev);
  if (variation.gamma != 1) image = apply_gamma(image, variation.gamma);
  if (variation.snr_db) image = add_sensor_noise(image, *variation.snr_db, noise_seed);
  return image.data == photograph.data ? photograph.clone() : image;
}

}  // namespace vprbench
