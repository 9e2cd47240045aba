#include "vprbench/technique/densevlad/vocabulary_file.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "vprbench/core/error.h"
#include "vprbench/io/atomic_file.h"

namespace vprbench::densevlad {

static_assert(std::endian::native == std::endian::little, "the vocabulary file reader assumes a little-endian host");

namespace {

constexpr std::uint32_t kDescriptorDims = 128;
constexpr std::uint32_t kMaxWords = 1u << 16;
constexpr std::uint32_t kMaxSizes = 16;
constexpr std::uint32_t kMaxProvenance = 1u << 20;

// FNV-1a, 64 bit: enough to tell a damaged file from a good one (not a security measure).
std::uint64_t fnv1a(const char* data, std::size_t size) {
  std::uint64_t hash = 1469598103934665603ull;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 1099511628211ull;
  }
  return hash;
}

class Writer {
 public:
  template <typename T>
  void put(T value) {
    out_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void put_floats(const cv::Mat& m) {
    CV_Assert(m.type() == CV_32F);
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    out_.append(reinterpret_cast<const char*>(c.ptr<float>()), c.total() * sizeof(float));
  }
  void put_bytes(const std::string& s) { out_ += s; }
  std::string& str() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  cv::Mat get_floats(int rows, int cols, const char* what) {
    const std::size_t count = static_cast<std::size_t>(rows) * cols;
    need(count * sizeof(float), what);
    cv::Mat m(rows, cols, CV_32F);
    std::memcpy(m.ptr<float>(), bytes_.data() + pos_, count * sizeof(float));
    pos_ += count * sizeof(float);
    if (!cv::checkRange(m)) fail(std::string(what) + " holds NaN or infinite values");
    return m;
  }
  std::string get_bytes(std::size_t count, const char* what) {
    need(count, what);
    std::string s = bytes_.substr(pos_, count);
    pos_ += count;
    return s;
  }
  std::size_t pos() const { return pos_; }
  [[noreturn]] void fail(const std::string& problem) const { throw Error(file_ + ": " + problem); }

 private:
  void need(std::size_t count, const char* what) const {
    if (bytes_.size() - pos_ < count)
      fail(std::string("truncated vocabulary file (ends inside ") + what + ", " + std::to_string(bytes_.size()) +
           " bytes)");
  }
  const std::string& bytes_;
  std::string file_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string model_bytes(const DenseVladModel& model) {
  CV_Assert(model.centroids.type() == CV_32F && model.centroids.cols == static_cast<int>(kDescriptorDims));
  Writer w;
  w.put_bytes(std::string(kVocabularyMagic, sizeof kVocabularyMagic));
  w.put<std::uint32_t>(kVocabularyVersion);
  w.put<std::uint32_t>(kDescriptorDims);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(model.words()));
  w.put<std::uint32_t>(static_cast<std::uint32_t>(model.whitening.output_dims()));
  const DenseSiftOptions& s = model.sift;
  w.put<std::uint32_t>(static_cast<std::uint32_t>(s.image_width));
  w.put<std::uint32_t>(static_cast<std::uint32_t>(s.image_height));
  w.put<std::uint32_t>(static_cast<std::uint32_t>(s.step));
  w.put<std::uint32_t>(static_cast<std::uint32_t>(s.bin_sizes.size()));
  for (const int size : s.bin_sizes) w.put<std::uint32_t>(static_cast<std::uint32_t>(size));
  w.put<float>(static_cast<float>(s.magnif));
  w.put<float>(static_cast<float>(s.window_size));
  w.put<float>(s.contrast_threshold);
  w.put<std::uint32_t>(s.root_sift ? 1 : 0);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(model.provenance.size()));
  w.put_bytes(model.provenance);
  w.put_floats(model.centroids);
  if (!model.whitening.empty()) {
    CV_Assert(model.whitening.input_dims() == model.vlad_dims());
    w.put_floats(model.whitening.mean);
    w.put_floats(
        cv::Mat(1, model.whitening.output_dims(), CV_32F, const_cast<float*>(model.whitening.eigenvalues.data())));
    w.put_floats(model.whitening.components);
  }
  const std::uint64_t hash = fnv1a(w.str().data(), w.str().size());
  w.put<std::uint64_t>(hash);
  return std::move(w.str());
}

void write_vocabulary(const std::filesystem::path& file, const DenseVladModel& model) {
  write_file_atomically(file, model_bytes(model));
}

DenseVladModel parse_vocabulary(const std::string& bytes, const std::string& file_name) {
  Reader r(bytes, file_name);
  if (bytes.size() < sizeof kVocabularyMagic ||
      std::memcmp(bytes.data(), kVocabularyMagic, sizeof kVocabularyMagic) != 0)
    r.fail("not a DenseVLAD vocabulary file (bad magic; make one with `vprbench train-vocabulary`)");
  r.get_bytes(sizeof kVocabularyMagic, "magic");
  const auto version = r.get<std::uint32_t>("version");
  if (version != kVocabularyVersion)
    r.fail("vocabulary format version " + std::to_string(version) + " is not supported (this build reads version " +
           std::to_string(kVocabularyVersion) + ")");
  const auto dims = r.get<std::uint32_t>("header");
  const auto words = r.get<std::uint32_t>("header");
  const auto pca_dims = r.get<std::uint32_t>("header");
  if (dims != kDescriptorDims) r.fail("descriptor size " + std::to_string(dims) + " is not 128 (SIFT)");
  if (words < 1 || words > kMaxWords) r.fail("word count " + std::to_string(words) + " is outside 1..65536");
  if (pca_dims > words * dims)
    r.fail("PCA dims " + std::to_string(pca_dims) + " exceed the VLAD size " + std::to_string(words * dims));

  DenseVladModel model;
  DenseSiftOptions& s = model.sift;
  s.image_width = static_cast<int>(r.get<std::uint32_t>("header"));
  s.image_height = static_cast<int>(r.get<std::uint32_t>("header"));
  s.step = static_cast<int>(r.get<std::uint32_t>("header"));
  const auto num_sizes = r.get<std::uint32_t>("header");
  if (num_sizes < 1 || num_sizes > kMaxSizes)
    r.fail("SIFT scale count " + std::to_string(num_sizes) + " is outside 1..16");
  s.bin_sizes.clear();
  for (std::uint32_t i = 0; i < num_sizes; ++i) s.bin_sizes.push_back(static_cast<int>(r.get<std::uint32_t>("header")));
  s.magnif = r.get<float>("header");
  s.window_size = r.get<float>("header");
  s.contrast_threshold = r.get<float>("header");
  const auto root = r.get<std::uint32_t>("header");
  if (root > 1) r.fail("bad RootSIFT flag " + std::to_string(root));
  s.root_sift = root == 1;
  if (!(s.magnif > 0 && s.magnif < 1e3) || !(s.window_size > 0 && s.window_size < 1e3) ||
      !(s.contrast_threshold >= 0 && s.contrast_threshold < 1e3))
    r.fail("bad dense SIFT settings in the header");
  try {
    s.check("dense SIFT settings");
  } catch (const Error& e) {
    r.fail(e.what());
  }
  const auto provenance_size = r.get<std::uint32_t>("header");
  if (provenance_size > kMaxProvenance)
    r.fail("provenance block of " + std::to_string(provenance_size) + " bytes is too large");

  // Check the length before reading the (possibly large) arrays, so a damaged size field is reported
  // as such instead of as an allocation failure.
  const std::size_t vlad = static_cast<std::size_t>(words) * dims;
  const std::size_t expected = r.pos() + provenance_size +
                               sizeof(float) * (vlad + (pca_dims ? vlad + pca_dims + pca_dims * vlad : 0)) +
                               sizeof(std::uint64_t);
  if (bytes.size() < expected)
    r.fail("truncated vocabulary file: " + std::to_string(bytes.size()) + " bytes, the header promises " +
           std::to_string(expected));
  if (bytes.size() > expected)
    r.fail("vocabulary file has " + std::to_string(bytes.size() - expected) + " unexpected trailing bytes");
  const std::uint64_t stored = [&] {
    std::uint64_t h;
    std::memcpy(&h, bytes.data() + expected - sizeof h, sizeof h);
    return h;
  }();
  if (fnv1a(bytes.data(), expected - sizeof(std::uint64_t)) != stored)
    r.fail("vocabulary file is corrupt (checksum mismatch)");

  model.provenance = r.get_bytes(provenance_size, "provenance");
  model.centroids = r.get_floats(static_cast<int>(words), static_cast<int>(dims), "visual words");
  if (pca_dims > 0) {
    model.whitening.mean = r.get_floats(1, static_cast<int>(vlad), "PCA mean");
    const cv::Mat eig = r.get_floats(1, static_cast<int>(pca_dims), "PCA eigenvalues");
    model.whitening.eigenvalues.assign(eig.ptr<float>(), eig.ptr<float>() + pca_dims);
    for (const float e : model.whitening.eigenvalues)
      if (!(e > 0)) r.fail("PCA eigenvalue " + std::to_string(e) + " is not positive");
    model.whitening.components = r.get_floats(static_cast<int>(pca_dims), static_cast<int>(vlad), "PCA components");
  }
  return model;
}

DenseVladModel read_vocabulary(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw Error(file.string() + ": cannot open the DenseVLAD vocabulary file" +
                (std::filesystem::exists(file)
                     ? std::string()
                     : std::string(" (it does not exist; make one with `vprbench train-vocabulary`)")));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw Error(file.string() + ": read error");
  return parse_vocabulary(buffer.str(), file.string());
}

}  // namespace vprbench::densevlad
