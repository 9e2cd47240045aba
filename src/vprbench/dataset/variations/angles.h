#pragma once
// Degrees to radians, for the camera model and the lights (both take their angles in degrees).
#include <numbers>

namespace vprbench {

constexpr double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace vprbench
