#pragma once
// How the field's layouts find their images (gmberton's VPR-methods-evaluation, frame-aligned traversals),
// where the VPR-Bench template's integer names (list_images_by_index) do not apply.
#include <filesystem>
#include <vector>

namespace vprbench {

// VPR-methods-evaluation's order: `folder + "_images_paths.txt"` (one path a line, relative to `folder`) when
// that file exists, else every .jpg/.jpeg/.png (any case) under `folder`, recursively, sorted by path (byte
// order, as Python's sorted(glob("**", recursive=True)) gives; hidden entries are skipped as glob skips them).
// Throws vprbench::Error naming the folder or list file when it is missing, empty or names a missing image.
std::vector<std::filesystem::path> list_images_like_vpr_methods_evaluation(const std::filesystem::path& folder);

// The images (jpg, jpeg, png, bmp) directly in `folder`, in frame order: by the integer of their names when
// every name is an integer (0.jpg, 2.jpg, 10.jpg), else by name (byte order: zero-padded frame numbers).
std::vector<std::filesystem::path> list_images_in_frame_order(const std::filesystem::path& folder);

// The first image a recursive search of `folder` meets (or the first line of its _images_paths.txt): what a
// detector peeks at. Empty when there is none or the folder cannot be read.
std::filesystem::path first_image_name_in(const std::filesystem::path& folder);

}  // namespace vprbench
