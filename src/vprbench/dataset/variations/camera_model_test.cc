// The camera model against facts of the pinhole camera worked out by hand: f = (w/2) / tan(hfov/2), a yaw
// of t moves what was straight ahead f tan(t) pixels sideways, forward motion scales radii by d / (d - z),
// sideways motion by t moves a plane at depth Z by f t / Z pixels.
#include "vprbench/dataset/variations/camera_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"

namespace vprbench {
namespace {

constexpr double kPi = std::numbers::pi;

cv::Point2d apply(const cv::Matx33d& h, cv::Point2d p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1);
  return {q[0] / q[2], q[1] / q[2]};
}

// The centroid of channel `c`'s excess over the other two channels (0 on greys), so that a pure-colour
// square on a grey ground is found to a fraction of a pixel whatever the interpolation did at its edges.
cv::Point2d centroid_of(const cv::Mat& bgr, int c) {
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      const double w = std::max(0, p[c] - std::max(p[(c + 1) % 3], p[(c + 2) % 3]));
      sx += w * x;
      sy += w * y;
      n += w;
    }
  EXPECT_GT(n, 0) << "no pixels of channel " << c;
  return {sx / n, sy / n};
}

CameraModel black_border_camera() {
  CameraModel camera;
  camera.border = BorderFill::kBlack;
  return camera;
}

TEST(CameraModel, FocalLengthAndPrincipalPointFollowTheFieldOfView) {
  // 60 degrees over 160 px: f = 80 / tan(30 deg) = 138.564 px; c = (79.5, 59.5).
  EXPECT_NEAR(focal_length_px(160, 60), 138.5641, 1e-4);
  EXPECT_EQ(principal_point(cv::Size(160, 120)), cv::Point2d(79.5, 59.5));
  // 90 degrees: f = w / 2.
  EXPECT_NEAR(focal_length_px(200, 90), 100, 1e-9);
}

TEST(CameraModel, ZeroPoseIsTheIdentity) {
  const cv::Matx33d h = rotation_homography(cv::Size(160, 120), 60, 0, 0);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(h.val[i], i % 4 == 0 ? 1 : 0, 1e-12);
  cv::Mat image(30, 40, CV_8UC3);
  cv::randu(image, 0, 255);
  const cv::Mat out = render_view(image, CameraModel{}, CameraPose{});
  EXPECT_EQ(cv::norm(out, image, cv::NORM_INF), 0);
}

TEST(CameraModel, YawMovesWhatWasAheadByFocalTimesTangent) {
  const cv::Size size(161, 121);  // odd sizes put the principal point on a pixel centre: (80, 60)
  const double f = 80.5 / std::tan(30 * kPi / 180);
  for (const double yaw : {5.0, 10.0, -20.0}) {
    const cv::Point2d p = apply(rotation_homography(size, 60, yaw, 0), {80, 60});
    // Turning right (positive yaw) moves the scene left.
    EXPECT_NEAR(p.x, 80 - f * std::tan(yaw * kPi / 180), 1e-9) << yaw;
    EXPECT_NEAR(p.y, 60, 1e-9) << yaw;
  }
  // The same on pixels: a white dot at the centre lands f tan(10 deg) = 24.585 px to the left.
  cv::Mat image = cv::Mat::zeros(size, CV_8UC3);
  cv::rectangle(image, cv::Rect(79, 59, 3, 3), cv::Scalar(0, 255, 0), cv::FILLED);
  CameraPose pose;
  pose.yaw_deg = 10;
  const cv::Point2d dot = centroid_of(render_view(image, black_border_camera(), pose), 1);
  EXPECT_NEAR(dot.x, 80 - 24.585, 0.3);
  EXPECT_NEAR(dot.y, 60, 0.3);
}

TEST(CameraModel, PitchUpMovesWhatWasAheadDown) {
  const cv::Size size(161, 121);
  const double f = 80.5 / std::tan(30 * kPi / 180);
  const cv::Point2d p = apply(rotation_homography(size, 60, 0, 12), {80, 60});
  EXPECT_NEAR(p.x, 80, 1e-9);
  EXPECT_NEAR(p.y, 60 + f * std::tan(12 * kPi / 180), 1e-9);
}

TEST(CameraModel, ForwardMotionZoomsAboutThePrincipalPoint) {
  EXPECT_NEAR(forward_zoom(20, 5), 4.0 / 3.0, 1e-12);  // 20 / (20 - 5)
  EXPECT_NEAR(forward_zoom(20, -20), 0.5, 1e-12);      // twice as far: half the size
  EXPECT_THROW(forward_zoom(20, 20), Error);
  const cv::Size size(161, 121);
  CameraModel camera;
  CameraPose pose;
  pose.forward_m = 5;
  const cv::Matx33d h = layer_homography(size, camera, pose, camera.scene_depth_m);
  for (const cv::Point2d offset : {cv::Point2d(30, 0), cv::Point2d(0, -21), cv::Point2d(-12, 9)}) {
    const cv::Point2d p = apply(h, cv::Point2d(80, 60) + offset);
    EXPECT_NEAR(p.x - 80, offset.x * 4 / 3, 1e-9);
    EXPECT_NEAR(p.y - 60, offset.y * 4 / 3, 1e-9);
  }
  // A centred white square 21 px wide becomes 28 px wide.
  cv::Mat image = cv::Mat::zeros(size, CV_8UC3);
  cv::rectangle(image, cv::Rect(70, 50, 21, 21), cv::Scalar(255, 255, 255), cv::FILLED);
  const cv::Mat out = render_view(image, black_border_camera(), pose);
  int bright = 0;
  for (int x = 0; x < out.cols; ++x) bright += out.at<cv::Vec3b>(60, x)[0] > 127;
  EXPECT_NEAR(bright, 28, 1);
}

TEST(CameraModel, LateralMotionShiftsEachPlaneByFocalTimesBaselineOverDepth) {
  // f = 100 px exactly (hfov = 2 atan(80 / 100)); d = 20 m, Zf = 5 m, t = 1 m: the background moves 5 px
  // left and the foreground 20 px left.
  CameraModel camera = black_border_camera();
  camera.hfov_deg = 2 * std::atan(0.8) * 180 / kPi;
  camera.scene_depth_m = 20;
  camera.foreground_depth_m = 5;
  camera.foreground = cv::Rect2d(0.3, 0.5, 0.4, 0.5);  // x 48..111, y 60..119 of 160 x 120
  cv::Mat image(120, 160, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::rectangle(image, cv::Rect(70, 80, 10, 10), cv::Scalar(0, 0, 255), cv::FILLED);  // red, in the foreground
  cv::rectangle(image, cv::Rect(20, 20, 10, 10), cv::Scalar(0, 255, 0), cv::FILLED);  // green, background
  CameraPose pose;
  pose.lateral_m = 1;
  const cv::Mat out = render_view(image, camera, pose);
  const cv::Point2d red = centroid_of(out, 2), green = centroid_of(out, 1);
  EXPECT_NEAR(red.x, 74.5 - 20, 0.05);
  EXPECT_NEAR(red.y, 84.5, 0.05);
  EXPECT_NEAR(green.x, 24.5 - 5, 0.05);
  EXPECT_NEAR(green.y, 24.5, 0.05);
  // The red square left no copy of itself behind: the background behind the foreground is filled from
  // the grey on either side of it.
  int red_pixels = 0;
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) red_pixels += out.at<cv::Vec3b>(y, x)[2] > 128;
  EXPECT_EQ(red_pixels, 100);
  // Moving the other way moves both the other way.
  pose.lateral_m = -1;
  EXPECT_NEAR(centroid_of(render_view(image, camera, pose), 2).x, 74.5 + 20, 0.05);
}

TEST(CameraModel, AnOrbitKeepsLookingAtTheSceneCentre) {
  const CameraPose keyframe = orbit_pose(20, 20, 0);
  EXPECT_TRUE(keyframe.is_identity());
  const cv::Size size(161, 121);
  CameraModel camera;
  for (const double angle : {10.0, 25.0, 40.0}) {
    const CameraPose pose = orbit_pose(20, 26, angle);
    EXPECT_NEAR(pose.yaw_deg, angle, 1e-12);
    // The camera is 26 m from the scene point (0, 0, 20) and left of the keyframe's axis.
    EXPECT_NEAR(std::hypot(pose.lateral_m, 20 - pose.forward_m), 26, 1e-9);
    EXPECT_LT(pose.lateral_m, 0);
    const cv::Point2d centre = apply(layer_homography(size, camera, pose, camera.scene_depth_m), {80, 60});
    EXPECT_NEAR(centre.x, 80, 1e-9) << angle;
    EXPECT_NEAR(centre.y, 60, 1e-9) << angle;
  }
}

TEST(CameraModel, RefusesAPoseThatLooksPastTheScene) {
  cv::Mat image = cv::Mat::zeros(40, 40, CV_8UC3);
  CameraPose pose;
  pose.yaw_deg = 80;  // the right edge's ray is 110 degrees from the plane's normal
  EXPECT_THROW(render_view(image, CameraModel{}, pose), Error);
}

TEST(CameraModel, CheckRefusesBadParameters) {
  CameraModel camera;
  EXPECT_NO_THROW(camera.check());
  camera.foreground_depth_m = camera.scene_depth_m;
  EXPECT_THROW(camera.check(), Error);
  camera = CameraModel{};
  camera.foreground = cv::Rect2d(0, 0.5, 1, 0.5);  // no column left of or right of it to fill behind it
  EXPECT_THROW(camera.check(), Error);
  camera = CameraModel{};
  camera.hfov_deg = 180;
  EXPECT_THROW(camera.check(), Error);
}

}  // namespace
}  // namespace vprbench
