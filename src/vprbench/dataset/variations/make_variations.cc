#include "vprbench/dataset/variations/make_variations.h"

#include <charconv>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>  // the IMWRITE_* parameter ids only
#include <opencv2/imgproc.hpp>

#include "vprbench/core/error.h"
#include "vprbench/core/parallel.h"
#include "vprbench/core/progress.h"
#include "vprbench/core/version.h"
#include "vprbench/dataset/dataset.h"
#include "vprbench/dataset/variations/render_variation.h"
#include "vprbench/io/atomic_file.h"
#include "vprbench/io/image_codecs.h"
#include "vprbench/io/image_io.h"
#include "vprbench/io/partial_folder.h"

namespace vprbench {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// Full precision, shortest form that reads back the same ("0.6", "-3.2776...").
std::string exact(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v + 0.0);
  return std::string(buffer, result.ptr);
}

std::size_t place_index(long long given, std::size_t fallback, std::size_t refs, const char* option) {
  if (given < 0) return fallback;
  if (static_cast<std::size_t>(given) >= refs)
    throw Error(std::string(option) + " " + std::to_string(given) + ": the source has reference images 0.." +
                std::to_string(refs - 1));
  return static_cast<std::size_t>(given);
}

cv::Mat resized(const cv::Mat& image, cv::Size size) {
  if (image.size() == size) return image;
  cv::Mat out;
  const bool shrinking = size.width < image.cols && size.height < image.rows;
  cv::resize(image, out, size, 0, 0, shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

std::string csv_header() {
  return "place,file,axis,value,label,yaw_deg,pitch_deg,forward_m,lateral_m,zoom,ev,gamma,light_azimuth_deg,"
         "light_elevation_deg,kelvin,snr_db,noise_seed\n";
}

std::string csv_row(const PlannedImage& image, const CameraModel& camera, std::uint64_t seed) {
  const ImageVariation& v = image.variation;
  std::string row = image.place + "," + image.file + "," + image.axis + "," + exact(image.value) + "," + image.label;
  for (const double x : {v.pose.yaw_deg, v.pose.pitch_deg, v.pose.forward_m, v.pose.lateral_m,
                         forward_zoom(camera.scene_depth_m, v.pose.forward_m), v.ev, v.gamma})
    row.append(",").append(exact(x));
  row.append(",").append(v.light ? exact(v.light->azimuth_deg) : "");
  row.append(",").append(v.light ? exact(v.light->elevation_deg) : "");
  row.append(",").append(exact(v.kelvin));
  row.append(",").append(v.snr_db ? exact(*v.snr_db) : "");
  row.append(",").append(v.snr_db ? std::to_string(image_noise_seed(seed, image.file)) : "");
  return row + "\n";
}

const char* border_name(BorderFill border) { return border == BorderFill::kBlack ? "black" : "replicate"; }

Json provenance(const MakeVariationsOptions& options, const Dataset& source, const MakeVariationsSummary& summary,
                std::size_t images) {
  const CameraModel& c = options.camera;
  Json camera = {
      {"hfov_deg", c.hfov_deg},
      {"focal_px", focal_length_px(summary.width, c.hfov_deg)},
      {"scene_depth_m", c.scene_depth_m},
      {"foreground_depth_m", c.foreground_depth_m},
      {"foreground_feather", c.foreground_feather},
      {"foreground_region",
       {c.foreground.x, c.foreground.y, c.foreground.x + c.foreground.width, c.foreground.y + c.foreground.height}},
      {"border", border_name(c.border)}};
  Json surface = {{"curvature", options.surface.curvature},
                  {"relief", options.surface.relief},
                  {"ambient", options.surface.ambient}};
  Json plan = {{"naming", variation_naming_name(options.plan.naming)}};
  if (options.plan.naming == VariationNaming::kLayoutJson) plan["light_azimuth_deg"] = options.plan.light_azimuth_deg;
  if (options.plan.naming == VariationNaming::kPointFeatures) plan["full_grid"] = options.plan.full_grid;
  if (options.plan.naming == VariationNaming::kQutMultilane) {
    plan["lane_step_m"] = options.plan.lane_step_m;
    plan["forward_step_m"] = options.plan.qut_forward_step_m;
  }
  return {{"generator", "vprbench make-dataset variations"},
          {"vprbench_version", kVersion},
          {"dataset", options.from.string()},
          {"dataset_name", source.name},
          {"refs", source.ref_images.size()},
          {"place_a", {{"ref", summary.place_a}, {"image", summary.image_a.string()}}},
          {"place_b", {{"ref", summary.place_b}, {"image", summary.image_b.string()}}},
          {"size", {summary.width, summary.height}},
          {"seed", options.seed},
          {"images", images},
          {"plan", plan},
          {"camera", camera},
          {"surface", surface},
          {"parameters", "variations.csv"}};
}

Json layout_json(const VariationPlan& plan, const std::string& name, Json source) {
  Json axes = Json::array();
  for (const auto& axis : plan.axes) {
    Json steps = Json::array();
    for (const auto& step : axis.steps)
      steps.push_back({{"value", step.value},
                       {"label", step.label},
                       {"same", step.same_image},
                       {"different", step.different_image}});
    axes.push_back({{"name", axis.name}, {"unit", axis.unit}, {"steps", steps}});
  }
  return {{"format", "vprbench-variations"}, {"version", 1}, {"name", name},
          {"keyframe", plan.keyframe},       {"axes", axes}, {"source", std::move(source)}};
}

void write_bytes(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) throw Error(file.string() + ": cannot write (disk full?)");
}

}  // namespace

std::string encode_variation_image(const cv::Mat& bgr, const std::string& file) {
  const std::string ext = fs::path(file).extension().string();
  // Every format through encode_image (OpenCV's imencode in the plugin), so the files stay OpenCV's bytes; the
  // header gives only the parameter ids, nothing of imgcodecs is linked.
  std::vector<int> params;
  if (ext == ".png") params = {cv::IMWRITE_PNG_COMPRESSION, 3};
  if (ext == ".jpg") params = {cv::IMWRITE_JPEG_QUALITY, 95};
  if (!(ext == ".png" || ext == ".jpg" || ext == ".bmp")) throw Error(file + ": cannot encode the image as " + ext);
  std::vector<unsigned char> bytes;
  try {
    bytes = encode_image(ext, bgr, params);
  } catch (const Error& e) {
    throw Error(file + ": " + e.what());
  }
  return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

MakeVariationsSummary make_variations(const MakeVariationsOptions& options) {
  const fs::path out = folder_without_trailing_slash(options.out);
  if (out.empty()) throw Error("--out: give the folder to write the set into");
  check_replaceable_out(out, options.force, "variations.csv",
                        "--out already exists and is not empty; give a new folder, or --force to replace a set "
                        "make-dataset wrote there",
                        "--force replaces only a set that make-dataset wrote (it holds variations.csv), and this "
                        "folder has none; remove it yourself or give another --out");
  options.camera.check();
  VariationPlanOptions plan_options = options.plan;
  plan_options.scene_depth_m = options.camera.scene_depth_m;
  const VariationPlan plan = plan_variations(plan_options);
  MakeVariationsOptions effective = options;  // what the images are rendered with, and the provenance says
  if (plan.single_plane) effective.camera.foreground_depth_m = 0;
  const CameraModel& camera = effective.camera;

  const Dataset source = load_dataset(options.from);
  const std::size_t refs = source.ref_images.size();
  if (refs < 2)
    throw Error(options.from.string() + ": the dataset needs at least 2 reference images (places A and B), it has " +
                std::to_string(refs));
  MakeVariationsSummary summary;
  summary.out = out;
  summary.name = options.name.empty() ? source.name + "-variations" : options.name;
  summary.place_a = place_index(options.place_a, refs / 4, refs, "--place-a");
  summary.place_b = place_index(options.place_b, 3 * refs / 4, refs, "--place-b");
  if (summary.place_a == summary.place_b)
    throw Error("--place-a and --place-b are both reference " + std::to_string(summary.place_a) +
                "; the different place must be another image");
  summary.image_a = source.ref_images[summary.place_a];
  summary.image_b = source.ref_images[summary.place_b];
  cv::Mat photo_a = read_image_bgr(summary.image_a), photo_b = read_image_bgr(summary.image_b);
  if ((options.width > 0) != (options.height > 0) || options.width < 0 || options.height < 0 || options.width > 8192 ||
      options.height > 8192)
    throw Error("--size: expected WIDTHxHEIGHT within 1..8192 px");
  const cv::Size size = options.width > 0 ? cv::Size(options.width, options.height) : photo_a.size();
  if (size.width < 8 || size.height < 8)
    throw Error(summary.image_a.string() + ": " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                " is too small; give --size of at least 8x8");
  photo_a = resized(photo_a, size);
  photo_b = resized(photo_b, size);
  summary.width = size.width;
  summary.height = size.height;

  PartialFolder partial(out, "set");
  for (const auto& image : plan.images) {
    std::error_code ec;
    fs::create_directories((partial.path() / image.file).parent_path(), ec);
    if (ec) throw Error((partial.path() / image.file).parent_path().string() + ": cannot create folder");
  }
  {
    // Each image is rendered from its place's photograph alone, with noise seeded by its own name: the
    // bytes do not depend on the number of threads or the order they finish in.
    const int threads = resolve_threads(options.threads);
    ScopedLibraryThreads one_thread_each(threads > 1 ? 1 : cv::getNumThreads(), 1);
    Progress progress("make-dataset: rendering", "images", plan.images.size(),
                      ProgressStyle::for_stderr(options.show_progress));
    parallel_for_index(plan.images.size(), threads, [&](std::size_t i) {
      const PlannedImage& image = plan.images[i];
      const cv::Mat rendered = render_variation(image.place == "A" ? photo_a : photo_b, image.variation, camera,
                                                options.surface, image_noise_seed(options.seed, image.file));
      write_bytes(partial.path() / image.file, encode_variation_image(rendered, image.file));
      progress.advance();
    });
    progress.finish();
  }
  std::string csv = csv_header();
  for (const auto& image : plan.images) csv += csv_row(image, camera, options.seed);
  write_file_atomically(partial.path() / "variations.csv", csv);
  Json source_json = provenance(effective, source, summary, plan.images.size());
  if (options.plan.naming == VariationNaming::kLayoutJson) {
    write_file_atomically(partial.path() / "layout.json",
                          layout_json(plan, summary.name, std::move(source_json)).dump(1) + "\n");
  } else {
    const Json about = {{"format", "vprbench-variations-provenance"},
                        {"version", 1},
                        {"name", summary.name},
                        {"naming", variation_naming_name(options.plan.naming)},
                        {"keyframe", plan.keyframe},
                        {"source", std::move(source_json)}};
    write_file_atomically(partial.path() / "variations.json", about.dump(1) + "\n");
  }
  partial.move_to(out);
  summary.images = plan.images.size();
  return summary;
}

}  // namespace vprbench
