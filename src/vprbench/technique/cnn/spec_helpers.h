#pragma once
#include <string>

#include <opencv2/core.hpp>

#include "vprbench/technique/spec.h"

namespace vprbench::cnn {

// "640x480" -> (640, 480). Throws vprbench::Error naming the technique and key.
cv::Size parse_size(const std::string& text, const std::string& key, const std::string& technique);
// "1/255", "0.5" -> number. Throws vprbench::Error.
double parse_fraction(const std::string& text, const std::string& key, const std::string& technique);
// Reads a (K, C) float array of NetVLAD centroids, and optional (K, C + 1) assignment weights | bias;
// without them the assignment is NetVLAD's initialisation from the centroids (alpha = `alpha`).
void read_netvlad_clusters(const std::string& centroids_file, const std::string& assign_file, double alpha,
                           cv::Mat& centroids, cv::Mat& weights, cv::Mat& bias);

}  // namespace vprbench::cnn
