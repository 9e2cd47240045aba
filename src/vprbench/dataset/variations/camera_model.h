#pragma once
// The pinhole camera of the variation generator (docs/invariance.md, "Making a variation-quantified set"): a keyframe
// photograph is treated as the view of a scene made of two planes facing the camera, and a new pose is rendered by
// mapping each plane through its homography. Rotations are exact for any scene; translations are exact for the
// background plane and use the stated depths for the parallax of the foreground plane.
//
// Image coordinates: x right, y down, pixel centres at integers, principal point c = ((w-1)/2, (h-1)/2),
// focal length f = (w / 2) / tan(hfov / 2) pixels, square pixels. Camera axes: x right, y down, z forward.
#include <opencv2/core.hpp>

namespace vprbench {

// What fills the pixels a new pose sees outside the photograph.
enum class BorderFill {
  kReplicate,  // the nearest edge pixel of the photograph (cv::BORDER_REPLICATE)
  kBlack,      // 0 (cv::BORDER_CONSTANT)
};

struct CameraModel {
  double hfov_deg = 60.0;                     // horizontal field of view
  double scene_depth_m = 20.0;                // d: the background plane, and the plane forward motion zooms
  double foreground_depth_m = 10.0;           // Zf: the foreground plane (0 = no foreground layer)
  cv::Rect2d foreground{0.3, 0.5, 0.4, 0.5};  // the foreground region, in fractions of width and height
  // The foreground's edges inside the image fade in over this fraction of the width, so that the cut is not
  // a hard rectangle (edges on the image's border do not fade: the plane goes on beyond the frame).
  double foreground_feather = 0.05;
  BorderFill border = BorderFill::kReplicate;

  // Throws vprbench::Error naming the bad value (depths > 0, Zf < d, a region inside the image that
  // leaves a column on its left or right, feather in 0..0.5, 1 < hfov < 170).
  void check() const;
};

// A pose relative to the keyframe's camera. Translations are in the keyframe camera's axes.
struct CameraPose {
  double yaw_deg = 0;    // turn right (positive): the scene moves left in the image
  double pitch_deg = 0;  // tilt up (positive): the scene moves down
  double forward_m = 0;  // towards the scene (positive): zoom in
  double lateral_m = 0;  // to the right (positive): the scene moves left, near things more

  bool is_identity() const { return yaw_deg == 0 && pitch_deg == 0 && forward_m == 0 && lateral_m == 0; }
};

double focal_length_px(int width, double hfov_deg);
cv::Point2d principal_point(cv::Size size);
cv::Matx33d intrinsics(cv::Size size, double hfov_deg);  // K

// The camera's rotation R = R_y(yaw) R_x(pitch) (its axes in the keyframe camera's frame).
cv::Matx33d camera_rotation(double yaw_deg, double pitch_deg);
// K R^T K^-1: where a keyframe pixel appears after the camera rotates (exact for any scene).
cv::Matx33d rotation_homography(cv::Size size, double hfov_deg, double yaw_deg, double pitch_deg);

// Forward motion by `forward_m` towards a plane at `depth_m`: zoom = d / (d - forward) (> 1 forward, < 1
// backward). Throws when forward >= d (the camera would reach the plane).
double forward_zoom(double depth_m, double forward_m);

// The homography from keyframe pixels to pose pixels for the plane at `layer_depth_m`:
//   H = K R^T K^-1 * S(zoom) * T(-f * lateral / layer_depth, 0),
// S scaling about the principal point with zoom = d / (d - forward) (d = scene_depth_m for every layer).
// For the background (layer_depth = d) this is the exact plane-induced homography K R^T (I - C n^T / d) K^-1
// with C = (lateral, 0, forward) and n = (0, 0, 1).
cv::Matx33d layer_homography(cv::Size size, const CameraModel& camera, const CameraPose& pose, double layer_depth_m);

// The pose of a camera on a circle of radius `radius_m` about the scene point straight ahead of the keyframe
// camera (0, 0, d), turned by `angle_deg` so that it keeps looking at that point; the keyframe is
// angle 0 at radius d. Positive angles move the camera left and turn it right:
//   yaw = angle, lateral = -radius sin(angle), forward = d - radius cos(angle).
CameraPose orbit_pose(double scene_depth_m, double radius_m, double angle_deg);

// Renders the keyframe photograph (8-bit BGR) from `pose`: the background plane (the whole photograph,
// with the foreground region filled by a horizontal linear blend of the pixels just left and right of it)
// through layer_homography(d), then, when the camera translates sideways and a foreground plane is set, the
// foreground region through layer_homography(Zf), pasted over it with the warped region's coverage, which
// fades in over `foreground_feather` at the region's edges inside the image. Bilinear sampling. The identity pose
// returns a copy. Throws when the pose sees past a plane (a corner's ray misses it).
cv::Mat render_view(const cv::Mat& bgr, const CameraModel& camera, const CameraPose& pose);

}  // namespace vprbench
