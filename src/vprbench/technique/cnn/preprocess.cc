#include "vprbench/technique/cnn/preprocess.h"

#include <fstream>
#include <iterator>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/cnn/protobuf_wire.h"

namespace vprbench::cnn {

cv::Mat Preprocess::blob(const cv::Mat& bgr) const {
  CV_Assert(bgr.type() == CV_8UC3);
  cv::Mat image = bgr;
  if (equalize_y) {
    cv::Mat yuv;
    cv::cvtColor(image, yuv, cv::COLOR_BGR2YUV);
    std::vector<cv::Mat> planes;
    cv::split(yuv, planes);
    cv::equalizeHist(planes[0], planes[0]);
    cv::merge(planes, yuv);
    cv::Mat equalized;  // a new buffer: `image` still shares the caller's pixels
    cv::cvtColor(yuv, equalized, cv::COLOR_YUV2BGR);
    image = equalized;
  }
  if (gray) {
    cv::Mat g;
    cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
    image = g;
  }
  cv::Mat values;
  if (resize_float) {
    image.convertTo(values, CV_32F);
    if (values.size() != size) cv::resize(values, values, size, 0, 0, interpolation);
  } else {
    cv::Mat resized = image;
    if (image.size() != size) cv::resize(image, resized, size, 0, 0, interpolation);
    resized.convertTo(values, CV_32F);
  }
  std::vector<cv::Mat> planes;
  cv::split(values, planes);
  if (rgb && planes.size() == 3) std::swap(planes[0], planes[2]);
  const int c_count = static_cast<int>(planes.size());
  const int dims[] = {1, c_count, size.height, size.width};
  cv::Mat out(4, dims, CV_32F);
  // (the technique checks at construction that the mean image has c_count channels)
  for (int c = 0; c < c_count; ++c) {
    cv::Mat plane(size, CV_32F, out.ptr<float>(0, c));
    planes[c].convertTo(plane, CV_32F, scale / std[c], -mean[c] / std[c]);
    if (!mean_image.empty()) {
      const int mh = mean_image.size[1], mw = mean_image.size[2];
      cv::Mat m(mh, mw, CV_32F, const_cast<float*>(mean_image.ptr<float>(c)));
      cv::Mat mr;
      if (mh == 1 && mw == 1) {
        plane -= m.at<float>(0, 0);
        continue;
      }
      // Caffe's Transformer resizes a mean of another size bilinearly to the input.
      if (m.size() != size)
        cv::resize(m, mr, size, 0, 0, cv::INTER_LINEAR);
      else
        mr = m;
      plane -= mr;
    }
  }
  return out;
}

int parse_interpolation(const std::string& name, const std::string& technique) {
  if (name == "linear" || name == "bilinear") return cv::INTER_LINEAR;
  if (name == "cubic" || name == "bicubic") return cv::INTER_CUBIC;
  if (name == "area") return cv::INTER_AREA;
  if (name == "nearest") return cv::INTER_NEAREST;
  throw Error(technique + ": parameter 'interp' must be linear, cubic, area or nearest, got '" + name + "'");
}

cv::Scalar parse_triple(const std::string& text, const std::string& key, const std::string& technique) {
  // Values are separated by '/' or ';' or ' ' because ',' separates spec parameters.
  std::string spaced = text;
  for (char& c : spaced)
    if (c == '/' || c == ';' || c == ':') c = ' ';
  std::istringstream in(spaced);
  std::vector<double> values;
  double v = 0;
  while (in >> v) values.push_back(v);
  if (!in.eof() || (values.size() != 1 && values.size() != 3))
    throw Error(technique + ": parameter '" + key + "' must be one number or three separated by '/', got '" + text +
                "'");
  if (values.size() == 1) return cv::Scalar(values[0], values[0], values[0], values[0]);
  return cv::Scalar(values[0], values[1], values[2], 0);
}

namespace {
cv::Mat read_binaryproto_mean(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file + ": mean file not found");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::int64_t> legacy(4, 0), shape;
  bool has_legacy = false;
  std::vector<float> data;
  for (const auto& field : pb::parse_fields(bytes, file)) {
    if (field.number >= 1 && field.number <= 4 && field.wire_type == 0) {
      legacy[field.number - 1] = static_cast<std::int64_t>(field.number_value);
      has_legacy = true;
    } else if (field.number == 5) {
      pb::append_floats(field, data, file);
    } else if (field.number == 7 && field.wire_type == 2) {
      for (const auto& dim : pb::parse_fields(field.payload, file))
        if (dim.number == 1) pb::append_varints(dim, shape, file);
    }
  }
  if (shape.empty() && has_legacy) shape = legacy;
  // A mean blob is N x C x H x W with N = 1 (or C x H x W).
  if (shape.size() == 4 && shape[0] == 1) shape.erase(shape.begin());
  if (shape.size() != 3) throw Error(file + ": mean BlobProto must have shape (1, C, H, W)");
  const std::int64_t count = shape[0] * shape[1] * shape[2];
  if (count <= 0 || static_cast<std::int64_t>(data.size()) != count)
    throw Error(file + ": mean BlobProto holds " + std::to_string(data.size()) + " values, its shape says " +
                std::to_string(count));
  const int dims[] = {static_cast<int>(shape[0]), static_cast<int>(shape[1]), static_cast<int>(shape[2])};
  cv::Mat mean(3, dims, CV_32F);
  std::copy(data.begin(), data.end(), mean.ptr<float>());
  return mean;
}
}  // namespace

cv::Mat read_mean_file(const std::string& file) {
  if (file.size() > 12 && file.substr(file.size() - 12) == ".binaryproto") return read_binaryproto_mean(file);
  const NpyArray array = read_npy(file, false);
  if (!array.is_numeric()) throw Error(file + ": mean must be a numeric array");
  std::vector<std::size_t> shape = array.shape;
  if (shape.size() == 1) shape = {shape[0], 1, 1};
  if (shape.size() != 3) throw Error(file + ": mean must have shape (C, H, W) or (C,)");
  const int dims[] = {static_cast<int>(shape[0]), static_cast<int>(shape[1]), static_cast<int>(shape[2])};
  cv::Mat mean(3, dims, CV_32F);
  const auto values = array.to_floats();
  std::copy(values.begin(), values.end(), mean.ptr<float>());
  return mean;
}

}  // namespace vprbench::cnn
