#pragma once
// OpenCV 4.6's fast atan (core, mathfuncs_core: cv::phase, cv::cartToPolar): a polynomial in odd powers of
// min(|x|, |y|) / max(|x|, |y|), in degrees, computed in float. FastHog (HOG's votes) and CoHOG's gradient rows
// reproduce it bit for bit; these are its constants, as OpenCV rounds them.
#include <cfloat>

namespace vprbench {

inline constexpr double kCvPi = 3.14159265358979323846;
inline constexpr float kCvAtanP1 = 0.9997878412794807f * static_cast<float>(180 / kCvPi);
inline constexpr float kCvAtanP3 = -0.3258083974640975f * static_cast<float>(180 / kCvPi);
inline constexpr float kCvAtanP5 = 0.1555786518463281f * static_cast<float>(180 / kCvPi);
inline constexpr float kCvAtanP7 = -0.04432655554792128f * static_cast<float>(180 / kCvPi);
inline constexpr float kCvAtanEps = static_cast<float>(DBL_EPSILON);  // added to the divisor

}  // namespace vprbench
