#pragma once
// Renders one planned image from its place's photograph (docs/invariance.md, "Making a variation-quantified set").
#include <cstdint>

#include <opencv2/core.hpp>

#include "vprbench/dataset/variations/camera_model.h"
#include "vprbench/dataset/variations/illumination.h"
#include "vprbench/dataset/variations/variation_plan.h"

namespace vprbench {

// The photograph (8-bit BGR) with `variation` applied in its stated order: the scene's directional light and
// colour temperature, the camera's pose (camera model), exposure, gamma, then noise seeded by `noise_seed`.
// Steps that change nothing are skipped, so the identity variation returns the photograph's own pixels.
cv::Mat render_variation(const cv::Mat& photograph, const ImageVariation& variation, const CameraModel& camera,
                         const SurfaceModel& surface, std::uint64_t noise_seed);

}  // namespace vprbench
