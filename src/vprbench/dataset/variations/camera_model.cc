#include "vprbench/dataset/variations/camera_model.h"
#include "vprbench/dataset/variations/angles.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/core/number_text.h"

namespace vprbench {

namespace {

// The foreground region in whole pixels [x0, x1) x [y0, y1).
cv::Rect foreground_pixels(const CameraModel& camera, cv::Size size) {
  const auto& r = camera.foreground;
  const int x0 = static_cast<int>(std::lround(r.x * size.width));
  const int x1 = static_cast<int>(std::lround((r.x + r.width) * size.width));
  const int y0 = static_cast<int>(std::lround(r.y * size.height));
  const int y1 = static_cast<int>(std::lround((r.y + r.height) * size.height));
  return {x0, y0, x1 - x0, y1 - y0};
}

// The background as it would look without the foreground plane: inside the region, each row blends
// linearly from the pixels just left of it to those just right of it (one side alone at an image edge), each
// side's colour the mean of 5 rows about that row, so that the fill does not streak with the texture.
cv::Mat fill_behind_foreground(const cv::Mat& bgr, const cv::Rect& region) {
  cv::Mat filled = bgr.clone();
  const bool has_left = region.x > 0, has_right = region.x + region.width < bgr.cols;
  const int left_x = has_left ? region.x - 1 : region.x + region.width;
  const int right_x = has_right ? region.x + region.width : region.x - 1;
  auto side = [&](int x, int y) {
    cv::Vec3d sum(0, 0, 0);
    int n = 0;
    for (int yy = std::max(0, y - 2); yy <= std::min(bgr.rows - 1, y + 2); ++yy, ++n)
      sum += cv::Vec3d(bgr.at<cv::Vec3b>(yy, x));
    return sum / n;
  };
  for (int y = region.y; y < region.y + region.height; ++y) {
    const cv::Vec3d left = side(left_x, y), right = side(right_x, y);
    for (int x = region.x; x < region.x + region.width; ++x) {
      const double t = static_cast<double>(x - region.x + 1) / (region.width + 1);
      cv::Vec3b& out = filled.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) out[c] = cv::saturate_cast<uchar>(left[c] + t * (right[c] - left[c]));
    }
  }
  return filled;
}

// 1 inside the foreground region, fading linearly to 0 over `feather_px` towards each of its edges that lies
// inside the image; 0 outside.
cv::Mat foreground_mask(cv::Size size, const cv::Rect& region, double feather_px) {
  cv::Mat mask = cv::Mat::zeros(size, CV_32F);
  auto fade = [feather_px](double distance) { return feather_px <= 0 ? 1.0 : std::min(1.0, distance / feather_px); };
  for (int y = region.y; y < region.y + region.height; ++y)
    for (int x = region.x; x < region.x + region.width; ++x) {
      double w = 1.0;
      if (region.x > 0) w = std::min(w, fade(x - region.x + 0.5));
      if (region.x + region.width < size.width) w = std::min(w, fade(region.x + region.width - x - 0.5));
      if (region.y > 0) w = std::min(w, fade(y - region.y + 0.5));
      if (region.y + region.height < size.height) w = std::min(w, fade(region.y + region.height - y - 0.5));
      mask.at<float>(y, x) = static_cast<float>(w);
    }
  return mask;
}

// Every ray of the new view through a corner must meet the plane in front of the camera: then the inverse
// homography gives those corners a positive third coordinate, and, as it is linear, every pixel between.
void check_sees_plane(const cv::Matx33d& h, cv::Size size, const CameraPose& pose, const char* plane) {
  const cv::Matx33d inverse = h.inv();
  for (const double x : {-0.5, size.width - 0.5})
    for (const double y : {-0.5, size.height - 0.5}) {
      const cv::Vec3d p = inverse * cv::Vec3d(x, y, 1.0);
      if (!(p[2] > 1e-9))
        throw Error("camera pose yaw " + number_text(pose.yaw_deg) + " deg, pitch " + number_text(pose.pitch_deg) +
                    " deg, forward " + number_text(pose.forward_m) + " m, lateral " + number_text(pose.lateral_m) +
                    " m looks past the " + plane + " plane; use a smaller angle or a wider --hfov-deg");
    }
}

int border_mode(BorderFill border) { return border == BorderFill::kBlack ? cv::BORDER_CONSTANT : cv::BORDER_REPLICATE; }

}  // namespace

void CameraModel::check() const {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw Error("camera model: " + what);
  };
  need(std::isfinite(hfov_deg) && hfov_deg > 1 && hfov_deg < 170,
       "--hfov-deg must be within 1..170 degrees, got " + number_text(hfov_deg));
  need(std::isfinite(scene_depth_m) && scene_depth_m > 0,
       "--scene-depth-m must be > 0 metres, got " + number_text(scene_depth_m));
  need(std::isfinite(foreground_depth_m) && foreground_depth_m >= 0 && foreground_depth_m < scene_depth_m,
       "--foreground-depth-m must be in 0..scene depth (0 = no foreground plane), got " +
           number_text(foreground_depth_m));
  if (foreground_depth_m > 0) {
    const auto& r = foreground;
    need(r.x >= 0 && r.y >= 0 && r.width > 0 && r.height > 0 && r.x + r.width <= 1 && r.y + r.height <= 1,
         "--foreground-region must be X0,Y0,X1,Y1 fractions with 0 <= X0 < X1 <= 1 and 0 <= Y0 < Y1 <= 1");
    need(r.x > 0 || r.x + r.width < 1, "--foreground-region must leave the image's left or right edge uncovered");
    need(foreground_feather >= 0 && foreground_feather <= 0.5,
         "the foreground's feather must be within 0..0.5 of the width, got " + number_text(foreground_feather));
  }
}

double focal_length_px(int width, double hfov_deg) { return 0.5 * width / std::tan(radians(hfov_deg) / 2); }

cv::Point2d principal_point(cv::Size size) { return {(size.width - 1) / 2.0, (size.height - 1) / 2.0}; }

cv::Matx33d intrinsics(cv::Size size, double hfov_deg) {
  const double f = focal_length_px(size.width, hfov_deg);
  const cv::Point2d c = principal_point(size);
  return {f, 0, c.x, 0, f, c.y, 0, 0, 1};
}

cv::Matx33d camera_rotation(double yaw_deg, double pitch_deg) {
  const double cy = std::cos(radians(yaw_deg)), sy = std::sin(radians(yaw_deg));
  const double cp = std::cos(radians(pitch_deg)), sp = std::sin(radians(pitch_deg));
  // Turning right brings the forward axis towards +x; tilting up brings it towards -y (y points down).
  const cv::Matx33d yaw(cy, 0, sy, 0, 1, 0, -sy, 0, cy);
  const cv::Matx33d pitch(1, 0, 0, 0, cp, -sp, 0, sp, cp);
  return yaw * pitch;
}

cv::Matx33d rotation_homography(cv::Size size, double hfov_deg, double yaw_deg, double pitch_deg) {
  const cv::Matx33d k = intrinsics(size, hfov_deg);
  return k * camera_rotation(yaw_deg, pitch_deg).t() * k.inv();
}

double forward_zoom(double depth_m, double forward_m) {
  if (!(forward_m < depth_m))
    throw Error("forward motion " + number_text(forward_m) + " m reaches the scene plane at " + number_text(depth_m) +
                " m; keep it below the scene depth (--scene-depth-m)");
  return depth_m / (depth_m - forward_m);
}

cv::Matx33d layer_homography(cv::Size size, const CameraModel& camera, const CameraPose& pose, double layer_depth_m) {
  const double f = focal_length_px(size.width, camera.hfov_deg);
  const cv::Point2d c = principal_point(size);
  const double zoom = forward_zoom(camera.scene_depth_m, pose.forward_m);
  const cv::Matx33d shift(1, 0, -f * pose.lateral_m / layer_depth_m, 0, 1, 0, 0, 0, 1);
  const cv::Matx33d scale(zoom, 0, c.x * (1 - zoom), 0, zoom, c.y * (1 - zoom), 0, 0, 1);
  return rotation_homography(size, camera.hfov_deg, pose.yaw_deg, pose.pitch_deg) * scale * shift;
}

CameraPose orbit_pose(double scene_depth_m, double radius_m, double angle_deg) {
  CameraPose pose;
  pose.yaw_deg = angle_deg;
  pose.lateral_m = -radius_m * std::sin(radians(angle_deg));
  pose.forward_m = scene_depth_m - radius_m * std::cos(radians(angle_deg));
  return pose;
}

cv::Mat render_view(const cv::Mat& bgr, const CameraModel& camera, const CameraPose& pose) {
  if (bgr.type() != CV_8UC3) throw Error("render_view: expected an 8-bit BGR image");
  if (pose.is_identity()) return bgr.clone();
  const cv::Size size = bgr.size();
  const cv::Matx33d background_h = layer_homography(size, camera, pose, camera.scene_depth_m);
  check_sees_plane(background_h, size, pose, "background");
  // Without sideways motion both planes map alike, so the photograph is warped whole (no fill shows).
  const bool layered = camera.foreground_depth_m > 0 && pose.lateral_m != 0;
  if (!layered) {
    cv::Mat out;
    cv::warpPerspective(bgr, out, cv::Mat(background_h), size, cv::INTER_LINEAR, border_mode(camera.border));
    return out;
  }
  const cv::Rect region = foreground_pixels(camera, size);
  const cv::Matx33d foreground_h = layer_homography(size, camera, pose, camera.foreground_depth_m);
  check_sees_plane(foreground_h, size, pose, "foreground");

  cv::Mat background, foreground, coverage;
  cv::warpPerspective(fill_behind_foreground(bgr, region), background, cv::Mat(background_h), size, cv::INTER_LINEAR,
                      border_mode(camera.border));
  cv::warpPerspective(bgr, foreground, cv::Mat(foreground_h), size, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  const cv::Mat mask = foreground_mask(size, region, camera.foreground_feather * size.width);
  cv::warpPerspective(mask, coverage, cv::Mat(foreground_h), size, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);

  cv::Mat out(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      const float a = coverage.at<float>(y, x);
      const cv::Vec3b b = background.at<cv::Vec3b>(y, x), f = foreground.at<cv::Vec3b>(y, x);
      cv::Vec3b& o = out.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) o[c] = cv::saturate_cast<uchar>(b[c] + a * (f[c] - b[c]));
    }
  return out;
}

}  // namespace vprbench
