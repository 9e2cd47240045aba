// torchscript: and cnn: (after ONNX normalisation) against PyTorch itself: torch_test_models.py (run with
// /usr/bin/python3) writes random-weight models as TorchScript and ONNX, and torch's own outputs on corridor
// images that it pre-processes with cv2 (bilinear resize, RGB, /255, ImageNet mean/std), independently of
// vprbench. Skipped, saying why, where python3-torch or torchvision is missing or this build has no libtorch.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <optional>

#include "vprbench/io/image_io.h"
#include "vprbench/io/npy.h"
#include "vprbench/technique/cnn/cnn_technique.h"
#include "vprbench/technique/registry.h"
#include "vprbench/technique/torchscript/torch_model.h"
#include "vprbench/technique/torchscript/torchscript.h"
#include "vprbench/testing/create_as.h"
#include "vprbench/testing/technique_scores.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::torchscript {
namespace {

constexpr const char* kImageNet = ",mean=0.485/0.456/0.406,std=0.229/0.224/0.225";

struct TorchModels {
  std::filesystem::path dir;
  std::vector<std::filesystem::path> images;
};

std::string read_whole_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The models and torch's outputs, nullopt with `why` set when they cannot be made. ctest runs every test in its
// own process, so they are made once into a folder named after the script's text and the images (made under a
// private name and renamed into place, so that concurrent tests never see half a folder) and reused.
const std::optional<TorchModels>& torch_models(std::string& why) {
  static std::optional<TorchModels> models;
  static std::string reason;
  static bool tried = false;
  if (!tried) {
    tried = true;
    const auto shared = testing::shared_dir();
    const auto script =
        std::filesystem::path(VPRBENCH_SOURCE_DIR) / "src/vprbench/technique/torchscript/torch_test_models.py";
    if (!TorchModel::available()) {
      reason = "this build has no libtorch";
    } else if (!shared || !std::filesystem::exists(*shared / "datasets/corridor/query/7.jpg")) {
      reason = "shared/datasets/corridor not found";
    } else if (!std::filesystem::exists("/usr/bin/python3")) {
      reason = "/usr/bin/python3 not found";
    } else {
      TorchModels m;
      for (const char* name : {"query/0.jpg", "query/7.jpg", "ref/50.jpg"})
        m.images.push_back(*shared / "datasets/corridor" / name);
      std::string key = read_whole_file(script);
      for (const auto& image : m.images) key += image.string();
      m.dir = std::filesystem::temp_directory_path() /
              ("vprbench_torch_models_" + std::to_string(std::hash<std::string>{}(key)));
      if (!std::filesystem::exists(m.dir / "done")) {
        const auto work = m.dir.string() + ".part" + std::to_string(::getpid());
        std::filesystem::create_directories(work);
        std::string cmd = "/usr/bin/python3 " + script.string() + " " + work;
        for (const auto& image : m.images) cmd.append(" ").append(image.string());
        cmd.append(" > ").append(work).append("/log.txt 2>&1");
        const int status = std::system(cmd.c_str());
        if (status == 0) {
          std::ofstream(std::filesystem::path(work) / "done") << "ok\n";
          std::error_code ec;
          std::filesystem::rename(work, m.dir, ec);  // fails when another test got there first: use its folder
        }
        if (status != 0)
          reason = WEXITSTATUS(status) == 3 ? "/usr/bin/python3 lacks torch, torchvision or cv2 (python3-torch, "
                                              "python3-torchvision, python3-opencv)"
                                            : "torch_test_models.py failed (see " + work + "/log.txt)";
        std::error_code ec;
        if (status == 0) std::filesystem::remove_all(work, ec);
      }
      if (reason.empty()) models = m;
    }
  }
  why = reason;
  return models;
}

#define VPRBENCH_REQUIRE_TORCH(var)          \
  std::string var##_why;                     \
  const auto& var = torch_models(var##_why); \
  if (!var) GTEST_SKIP() << var##_why << "; skipping"

// Every image's descriptor against torch's row, to 1e-4.
void expect_matches_torch(const ImageTechnique& technique, const TorchModels& m, const std::string& npy) {
  const NpyArray want = read_npy(m.dir / npy);
  ASSERT_EQ(want.shape.size(), 2u);
  ASSERT_EQ(want.shape[0], m.images.size());
  for (std::size_t i = 0; i < m.images.size(); ++i) {
    const Descriptor d = technique.encode(read_image_bgr(m.images[i]));
    ASSERT_EQ(d.values.total(), want.shape[1]) << npy;
    double norm = 0;
    for (std::size_t k = 0; k < want.shape[1]; ++k) {
      EXPECT_NEAR(d.values.ptr<float>()[k], want.as_double(i * want.shape[1] + k), 1e-4) << npy << " image " << i;
      norm += want.as_double(i * want.shape[1] + k) * want.as_double(i * want.shape[1] + k);
    }
    EXPECT_NEAR(norm, 1.0, 1e-5);  // the oracle rows are L2-normalised: a comparison of unit vectors
  }
}

TEST(TorchScript, CnnWithGemClampMatchesTorch) {
  VPRBENCH_REQUIRE_TORCH(m);
  const auto t = testing::create_as<TorchScriptTechnique>("torchscript:model=" + (m->dir / "cnn_gem.pt").string() +
                                                          ",size=64x48" + kImageNet);
  expect_matches_torch(*t, *m, "cnn_gem_torch.npy");
}

TEST(TorchScript, SameExportThroughNormalisedOnnxInCnnMatchesTorch) {
  // The ONNX export holds Identity, Clip with min as an input, Reciprocal of a parameter and the Shape/Expand of
  // F.normalize: OpenCV 4.6 loads it only after normalisation.
  VPRBENCH_REQUIRE_TORCH(m);
  const auto t = testing::create_as<cnn::CnnTechnique>("cnn:model=" + (m->dir / "cnn_gem.onnx").string() +
                                                       ",size=64x48" + kImageNet);
  EXPECT_NE(t->network().normalisation().find("Clip"), std::string::npos) << t->network().normalisation();
  expect_matches_torch(*t, *m, "cnn_gem_torch.npy");
}

// The model's load time must reach the run's timing, outside t_e, with the scores streamed or made whole.
TEST(TorchScript, EvaluationRecordsTheModelLoadTime) {
  VPRBENCH_REQUIRE_TORCH(m);
  const auto t = testing::create_as<TorchScriptTechnique>("torchscript:model=" + (m->dir / "cnn_gem.pt").string() +
                                                          ",size=64x48" + kImageNet);
  Dataset dataset;
  dataset.root = m->dir;
  dataset.query_images = {m->images[0], m->images[1]};
  dataset.ref_images = {m->images[2]};
  dataset.num_queries = 2;
  dataset.num_refs = 1;
  for (const auto& output :
       {t->evaluate(dataset, RunContext{}), static_cast<TechniqueOutput>(testing::evaluate_whole(*t, dataset))}) {
    ASSERT_TRUE(output.timing.model_load_s.has_value());
    EXPECT_GT(*output.timing.model_load_s, 0.0);
    ASSERT_TRUE(output.timing.encode_s_per_image.has_value());
  }
}

TEST(TorchScript, VisionTransformerClsMatchesTorch) {
  VPRBENCH_REQUIRE_TORCH(m);
  const auto t = testing::create_as<TorchScriptTechnique>("torchscript:model=" + (m->dir / "vit_cls.pt").string() +
                                                          ",size=32x32" + kImageNet);
  expect_matches_torch(*t, *m, "vit_cls_torch.npy");
}

TEST(TorchScript, TokenPoolingsOfAVitBackboneMatchNumpy) {
  VPRBENCH_REQUIRE_TORCH(m);
  const std::string base = "torchscript:model=" + (m->dir / "vit_tokens.pt").string() + ",size=32x32" + kImageNet;
  for (const std::string tokens : {"cls", "mean", "gem"}) {
    SCOPED_TRACE(tokens);
    const auto t = testing::create_as<TorchScriptTechnique>(base + ",tokens=" + tokens);
    expect_matches_torch(*t, *m, "vit_tokens_torch_" + tokens + ".npy");
  }
}

TEST(TorchScript, VitOnnxInCnnEitherMatchesOrFailsWithOneLineNamingTorchScript) {
  // OpenCV 4.6 imports the normalised ViT graph but cannot run it (its attention reshapes): the error must be
  // one line that points to torchscript:. Should a later OpenCV run it, it must then match torch.
  VPRBENCH_REQUIRE_TORCH(m);
  const std::string spec = "cnn:model=" + (m->dir / "vit_cls.onnx").string() + ",size=32x32" + kImageNet;
  std::unique_ptr<Technique> technique;
  const std::string error = testing::error_of([&] { technique = create_technique(spec); });
  if (error.empty()) {
    expect_matches_torch(dynamic_cast<const ImageTechnique&>(*technique), *m, "vit_cls_torch.npy");
    return;
  }
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_NE(error.find("vit_cls.onnx"), std::string::npos) << error;
  EXPECT_NE(error.find("torchscript:model="), std::string::npos) << error;
}

TEST(TorchScript, OutputShapeThePoolingCannotTakeIsOneLine) {
  VPRBENCH_REQUIRE_TORCH(m);
  const std::string tokens = "torchscript:model=" + (m->dir / "vit_tokens.pt").string() + ",size=32x32";
  const std::string vector = "torchscript:model=" + (m->dir / "cnn_gem.pt").string() + ",size=64x48";
  const std::string no_tokens = testing::error_of([&] { create_technique(tokens); });
  EXPECT_NE(no_tokens.find("output (1, 17, 32) is (N, T, C) tokens: set tokens=cls, mean or gem"), std::string::npos)
      << no_tokens;
  const std::string map_pool = testing::error_of([&] { create_technique(tokens + ",tokens=cls,pool=gem"); });
  EXPECT_NE(map_pool.find("pool=gem:p=3 takes (1, C, H, W) maps"), std::string::npos) << map_pool;
  const std::string pooled = testing::error_of([&] { create_technique(vector + ",pool=gem"); });
  EXPECT_NE(pooled.find("output (1, 12) is already a vector"), std::string::npos) << pooled;
  const std::string stray = testing::error_of([&] { create_technique(vector + ",tokens=mean"); });
  EXPECT_NE(stray.find("tokens=mean takes (1, T, C) token outputs"), std::string::npos) << stray;
  for (const auto& e : {no_tokens, map_pool, pooled, stray}) EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(TorchScript, AFileThatIsNotTorchScriptIsOneLine) {
  if (!TorchModel::available()) GTEST_SKIP() << "this build has no libtorch; skipping";
  testing::TempDir tmp;
  const auto junk = tmp.path() / "model.pt";
  std::ofstream(junk) << "not a zip archive";
  const std::string error = testing::error_of([&] { create_technique("torchscript:model=" + junk.string()); });
  EXPECT_NE(error.find(junk.string() + ": not a TorchScript file"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  const std::string missing =
      testing::error_of([&] { create_technique("torchscript:model=" + (tmp.path() / "none.pt").string()); });
  EXPECT_NE(missing.find("none.pt: model file not found"), std::string::npos) << missing;
  const std::string none = testing::error_of([&] { create_technique("torchscript"); });
  EXPECT_NE(none.find("parameter 'model' is required"), std::string::npos) << none;
}

TEST(TorchScript, BuildWithoutLibtorchSaysSoInOneLine) {
  if (TorchModel::available()) GTEST_SKIP() << "this build has libtorch; the no-libtorch line is not reachable";
  const std::string error = testing::error_of([] { create_technique("torchscript:model=x.pt"); });
  EXPECT_NE(error.find("this build of vprbench has no libtorch"), std::string::npos) << error;
}

}  // namespace
}  // namespace vprbench::torchscript
