#pragma once
// A technique written in Python, run by the engine exactly like a built-in image technique (ImageTechnique: the
// same decoding, t_e per query image on one thread, t_m per pair, results.json, report, resume). The object needs
// encode(image) -> array, where image is an (H, W, 3) uint8 RGB array; optionally match(query, refs) -> (R,)
// scores (higher = more similar; refs is the (R, D) stack of the map's descriptors), name, params (a dict) and
// encode_batch(images) -> (N, D) with batch_size (default 16). Without match, descriptors are compared by cosine
// similarity in float64, in C++, on all threads.
//
// The GIL is taken around every call into the object, so its encoding runs on ONE thread (several threads would
// only queue for the GIL and spoil the single-thread t_e). With encode_batch, the encode stage hands it lists of up
// to batch_size images instead of calling encode (encode_stage.h), and t_e is each batch's time divided by its size
// (docs/python.md). A descriptor with NaN or infinite values, from either, is an error naming the technique.
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "vprbench/technique/image_technique.h"

namespace vprbench::python {

namespace py = pybind11;

class PythonTechnique : public ImageTechnique {
 public:
  // Reads name/params/match from `object` (call with the GIL held). Throws vprbench::Error when it has no
  // callable encode.
  explicit PythonTechnique(py::object object);
  ~PythonTechnique() override;

  std::string name() const override { return name_; }
  // "python:NAME" or "python:NAME:key=value,..." (params sorted by key), so that --resume can compare it.
  std::string spec() const override;
  Descriptor encode(const cv::Mat& bgr) const override;
  // The object's batch_size (16 when it has none) when it has encode_batch, else 1.
  std::size_t encode_batch_size() const override;
  // The object's encode_batch on the images as (H, W, 3) uint8 RGB arrays; its (N, D) result, one row per image.
  std::vector<Descriptor> encode_batch(const std::vector<cv::Mat>& bgr) const override;
  void match_one(const Descriptor& query, const std::vector<Descriptor>& refs, double* out_row,
                 Protocol protocol) const override;
  void match_all(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& refs, ScoreMatrix& out,
                 int threads, Protocol protocol, Progress* progress) const override;
  // The pipeline's entry (evaluate() goes through it too): encodes on one thread, matches through the scorer.
  TechniqueOutput evaluate(const Dataset& dataset, const RunContext& context) override;

 private:
  py::object object_;
  std::string name_;
  std::vector<std::pair<std::string, std::string>> params_;
  bool has_match_ = false;
  bool has_encode_batch_ = false;
  std::size_t batch_size_ = 16;
  int match_threads_ = 0;
  // The refs stacked as one (R, D) array for the object's match, built once per map.
  mutable std::mutex refs_mutex_;
  // The descriptors' pixel buffers that stacked_refs_ was made from, in order: the streamed search hands over
  // blocks and selections of the map in short-lived vectors, so a vector's address says nothing.
  mutable std::vector<const void*> stacked_from_;
  mutable py::object stacked_refs_;
};

}  // namespace vprbench::python
