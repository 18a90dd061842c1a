#include "vnect/regressor/location_map/model_description.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace vnect::location_map {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kRelease = std::string(VNECT_SOURCE_DIR) + "/configs/location_map/vnect_release.json";

// A scratch folder with the shipped release description and empty stand-ins for its weights.
class Scratch {
 public:
  Scratch() : dir_(fs::temp_directory_path() / ("location_map_desc_" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
    std::ofstream(dir_ / "vnect_net.prototxt") << "";
    std::ofstream(dir_ / "vnect_model.caffemodel") << "";
    std::ifstream in(kRelease);
    release_ = nlohmann::json::parse(in);
  }
  ~Scratch() { fs::remove_all(dir_); }
  std::string Write(const nlohmann::json& j, const std::string& name = "d.json") {
    std::ofstream(dir_ / name) << j.dump(2);
    return (dir_ / name).string();
  }
  nlohmann::json release_;

 private:
  fs::path dir_;
};

TEST(ModelDescription, ShippedReleaseDescriptionSaysWhatDesignMdSays) {
  Scratch scratch;
  const StatusOr<ModelDescription> d = LoadModelDescription(scratch.Write(scratch.release_));
  ASSERT_TRUE(d.ok()) << d.status().ToString();
  EXPECT_EQ(d->format, ModelFormat::kCaffe);
  EXPECT_EQ(d->input_width, 368);
  EXPECT_EQ(d->input_height, 368);
  EXPECT_EQ(d->channel_order, ChannelOrder::kBgr);
  EXPECT_NEAR(d->pixel_scale * 255.0, 1.0, 1e-12);
  EXPECT_EQ(d->pixel_offset, -0.4);
  EXPECT_EQ(d->outputs.combined, "res5c_branch2c");
  EXPECT_EQ(d->stride, 8);
  EXPECT_EQ(d->location_unit_mm, 100.0);
  ASSERT_EQ(d->num_joints(), kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(d->joints[j], j);  // The project's order.
  EXPECT_EQ(d->root_joint, kPelvis);
  // Paths are resolved beside the description.
  EXPECT_EQ(fs::path(d->weights_path).filename(), "vnect_model.caffemodel");
  EXPECT_TRUE(fs::path(d->network_path).is_absolute());
}

TEST(ModelDescription, ShippedReleaseWithoutTheWeightsNamesTheMissingFile) {
  const StatusOr<ModelDescription> d = LoadModelDescription(kRelease);
  if (fs::exists(fs::path(kRelease).parent_path() / "vnect_net.prototxt")) GTEST_SKIP();
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.status().code(), StatusCode::kNotFound);
  EXPECT_THAT(d.status().message(), HasSubstr("vnect_net.prototxt"));
}

TEST(ModelDescription, MissingFileIsNotFound) {
  const StatusOr<ModelDescription> d = LoadModelDescription("/nonexistent/x.json");
  EXPECT_EQ(d.status().code(), StatusCode::kNotFound);
}

TEST(ModelDescription, BadFieldsAreNamed) {
  Scratch scratch;
  struct Case {
    const char* pointer;
    nlohmann::json value;
    const char* expect;
  };
  const std::vector<Case> cases = {
      {"/format", "pytorch", "'format'"},
      {"/input/width", -3, "'input.width'"},
      {"/input/channel_order", "bgra", "'input.channel_order'"},
      {"/joints/3", "r_elbw", "'joints[3]'"},
      {"/root_joint", "hips", "'root_joint'"},
      {"/outputs/layout", "nchw", "'outputs.layout'"},
      {"/stride", "8", "'stride'"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = scratch.release_;
    j[nlohmann::json::json_pointer(c.pointer)] = c.value;
    const StatusOr<ModelDescription> d = LoadModelDescription(scratch.Write(j));
    ASSERT_FALSE(d.ok()) << c.pointer;
    EXPECT_EQ(d.status().code(), StatusCode::kInvalidArgument) << c.pointer;
    EXPECT_THAT(d.status().message(), HasSubstr(c.expect)) << d.status().ToString();
  }
}

TEST(ModelDescription, StructuralErrors) {
  Scratch scratch;
  nlohmann::json no_outputs = scratch.release_;
  no_outputs["outputs"] = nlohmann::json::object();
  EXPECT_THAT(LoadModelDescription(scratch.Write(no_outputs)).status().message(),
              HasSubstr("'outputs'"));
  nlohmann::json no_root = scratch.release_;
  no_root["joints"] = {"head_top", "neck", "r_wrist"};
  EXPECT_THAT(LoadModelDescription(scratch.Write(no_root)).status().message(),
              HasSubstr("not in 'joints'"));
  nlohmann::json twice = scratch.release_;
  twice["joints"][1] = "head_top";
  EXPECT_THAT(LoadModelDescription(scratch.Write(twice)).status().message(),
              HasSubstr("listed twice"));
  nlohmann::json missing_weights = scratch.release_;
  missing_weights["weights"] = "elsewhere.caffemodel";
  const Status s = LoadModelDescription(scratch.Write(missing_weights)).status();
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_THAT(s.message(), HasSubstr("elsewhere.caffemodel"));
  nlohmann::json onnx_with_prototxt = scratch.release_;
  onnx_with_prototxt["format"] = "onnx";
  EXPECT_THAT(LoadModelDescription(scratch.Write(onnx_with_prototxt)).status().message(),
              HasSubstr("'network'"));
}

TEST(ModelDescription, MalformedJsonSaysWhere) {
  Scratch scratch;
  const std::string path = scratch.Write(nlohmann::json::object(), "broken.json");
  std::ofstream(path) << "{\n  \"format\": \"caffe\",\n  oops\n}";
  const Status s = LoadModelDescription(path).status();
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("line 3"));
}

}  // namespace
}  // namespace vnect::location_map
