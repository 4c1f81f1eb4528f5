// The core's entry points refuse what its stages cannot work on (validation.hpp): frames
// smaller than the normals' window, settings out of range, non-finite intrinsics and poses.
// Each case was a crash or a sanitizer report of the fuzz targets (rs_symbol_grounding/fuzz)
// before the checks; now it is one std::invalid_argument naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "rs_symbol_grounding/features.hpp"
#include "rs_symbol_grounding/perception.hpp"
#include "rs_symbol_grounding/segmentation.hpp"
#include "rs_symbol_grounding/validation.hpp"

namespace sg = rs_symbol_grounding;

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();

// A frame of height x width pixels facing a wall `z` metres away.
struct Frame {
  Frame(int height, int width, float z)
      : height(height),
        width(width),
        depth(static_cast<std::size_t>(height) * width, z),
        rgb(3 * depth.size(), 128) {}
  int height, width;
  std::vector<float> depth;
  std::vector<std::uint8_t> rgb;
};

sg::Intrinsics intrinsics(const Frame& f) {
  return {f.width * 0.9, f.width * 0.9, (f.width - 1) / 2.0, (f.height - 1) / 2.0};
}

std::vector<sg::Surface> perceive(const Frame& f, const sg::PerceptionConfig& config = {},
                                  const sg::Intrinsics* k = nullptr,
                                  const sg::CameraPose& pose = {}) {
  return sg::perceiveSurfaces({f.depth.data(), f.height, f.width, 1},
                              {f.rgb.data(), f.height, f.width, 3}, k ? *k : intrinsics(f), config,
                              pose);
}

// The message of the std::invalid_argument that `call` throws ("" if none).
std::string refusal(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST(SmallFrames, ASinglePixelRowColumnOrAFrameBelowTheWindowIsRefusedNamingItsSize) {
  // The defaults (normal_smoothing 10 at stride 2): a border of 5 grid cells, 21 pixels a side.
  const sg::PerceptionConfig config;
  EXPECT_EQ(sg::minimumFrameSide(config.filter, config.segmentation), 21);
  for (const auto& [h, w] : std::vector<std::pair<int, int>>{
           {1, 1}, {1, 640}, {480, 1}, {2, 2}, {8, 8}, {20, 20}, {20, 640}, {480, 20}}) {
    const Frame frame(h, w, 2.0f);
    try {
      perceive(frame, config);
      ADD_FAILURE() << h << "x" << w << " was accepted";
    } catch (const sg::FrameTooSmall& error) {
      const std::string what = error.what();
      EXPECT_NE(what.find(std::to_string(h) + "x" + std::to_string(w)), std::string::npos) << what;
      EXPECT_NE(what.find("at least 21x21"), std::string::npos) << what;
      EXPECT_NE(what.find("segmentation.normal_smoothing"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos);
    }
  }
}

TEST(SmallFrames, TheLeastFrameOfEachStrideIsPerceivedWithoutError) {
  for (const int stride : {1, 2, 3, 5}) {
    sg::PerceptionConfig config;
    config.filter.stride = stride;
    config.filter.floor_tolerance = 0.0;
    config.segmentation.min_cluster_pixels = 1;
    const int side = sg::minimumFrameSide(config.filter, config.segmentation);
    const Frame frame(side, side, 2.0f);
    EXPECT_NO_THROW(perceive(frame, config)) << "stride " << stride << ", side " << side;
    const Frame smaller(side - 1, side, 2.0f);
    EXPECT_THROW(perceive(smaller, config), sg::FrameTooSmall) << "stride " << stride;
  }
}

TEST(SmallFrames, AnAllNaNFrameOfAnySizeIsRefused) {
  for (const int side : {1, 5, 64}) {
    const Frame frame(side, side, kNaN);
    EXPECT_THROW(perceive(frame), std::invalid_argument) << side;
  }
}

TEST(SmallFrames, NormalsOfACloudBelowTheWindowAreRefused) {
  sg::Cloud::Ptr cloud(new sg::Cloud(1, 1, pcl::PointXYZRGB(0.0f, 0.0f, 2.0f)));
  sg::Normals normals;
  EXPECT_THROW(sg::estimateNormals(cloud, sg::SegmentationConfig{}, 2, normals), sg::FrameTooSmall);
  cloud.reset(new sg::Cloud(640, 1, pcl::PointXYZRGB(0.0f, 0.0f, 2.0f)));
  EXPECT_THROW(sg::estimateNormals(cloud, sg::SegmentationConfig{}, 1, normals), sg::FrameTooSmall);
}

TEST(ChangingSizes, AFrameAfterOneOfAnotherSizeHasTheNormalsItHasAlone) {
  // PCL's integral images keep the size of the largest cloud seen: a smaller frame after a
  // larger one was read past its end (the fuzz target's finding), or as the wrong shape.
  const auto plane = [](int height, int width) {
    sg::Cloud::Ptr cloud(new sg::Cloud(width, height));
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u)
        (*cloud)(u, v) = pcl::PointXYZRGB(0.01f * (u - width / 2.0f), 0.01f * (v - height / 2.0f),
                                          2.0f + 0.002f * u);
    return cloud;
  };
  const auto normals_of = [](const sg::Cloud::Ptr& cloud) {
    sg::Normals normals;
    sg::estimateNormals(cloud, sg::SegmentationConfig{}, 2, normals);
    return normals;
  };
  const auto same = [](const sg::Normals& a, const sg::Normals& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const float x = a[i].normal_z, y = b[i].normal_z;
      if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
    }
    return true;
  };
  const auto small = plane(16, 64), transposed = plane(64, 16), large = plane(48, 64);
  const sg::Normals alone = normals_of(small);
  const sg::Normals transposed_alone = normals_of(transposed);
  normals_of(large);
  EXPECT_TRUE(same(normals_of(small), alone));
  EXPECT_TRUE(same(normals_of(transposed), transposed_alone));
  EXPECT_TRUE(same(normals_of(small), alone));
}

TEST(Settings, EachSettingOutOfItsRangeIsRefusedNamingIt) {
  const Frame frame(60, 80, 2.0f);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<std::string, std::function<void(sg::PerceptionConfig&)>>> cases = {
      {"filter.stride", [](auto& c) { c.filter.stride = 0; }},
      {"filter.min_depth", [&](auto& c) { c.filter.min_depth = nan; }},
      {"filter.max_depth", [](auto& c) { c.filter.max_depth = 0.1; }},
      {"filter.camera_height", [&](auto& c) { c.filter.camera_height = inf; }},
      {"segmentation.window", [](auto& c) { c.segmentation.window = 8; }},
      {"segmentation.window", [](auto& c) { c.segmentation.window = 1 << 30 | 1; }},
      {"segmentation.neighbours", [](auto& c) { c.segmentation.neighbours = 0; }},
      {"segmentation.normal_smoothing", [&](auto& c) { c.segmentation.normal_smoothing = inf; }},
      {"segmentation.normal_smoothing", [&](auto& c) { c.segmentation.normal_smoothing = nan; }},
      {"segmentation.max_cluster_pixels", [](auto& c) { c.segmentation.max_cluster_pixels = -1; }},
      {"features.plane_threshold", [&](auto& c) { c.features.plane_threshold = nan; }},
      {"features.max_iterations", [](auto& c) { c.features.max_iterations = 0; }},
      {"features.max_radius", [&](auto& c) { c.features.max_radius = inf; }},
      {"objects.support_min_pixels", [](auto& c) { c.objects.support_min_pixels = 0; }},
      {"objects.support_angular_deg", [&](auto& c) { c.objects.support_angular_deg = nan; }},
      {"objects.support_distance", [](auto& c) { c.objects.support_distance = -0.1; }},
      {"objects.support_margin", [&](auto& c) { c.objects.support_margin = inf; }},
      {"objects.cluster_distance", [](auto& c) { c.objects.cluster_distance = 0.0; }},
      {"objects.concave_deg", [](auto& c) { c.objects.concave_deg = 181.0; }},
      {"objects.colour_chroma", [&](auto& c) { c.objects.colour_chroma = nan; }},
      {"objects.colour_min_intensity", [](auto& c) { c.objects.colour_min_intensity = 256.0; }},
      {"objects.surface_concave_deg", [](auto& c) { c.objects.surface_concave_deg = 0.0; }},
      {"objects.surface_chroma", [](auto& c) { c.objects.surface_chroma = -0.1; }},
      {"objects.min_object_pixels", [](auto& c) { c.objects.min_object_pixels = 0; }},
  };
  for (const auto& [field, change] : cases) {
    sg::PerceptionConfig config;
    change(config);
    const std::string what = refusal([&] { perceive(frame, config); });
    EXPECT_NE(what.find("'" + field + "'"), std::string::npos) << field << ": '" << what << "'";
  }
}

TEST(Settings, NonFiniteIntrinsicsOrPosesAreRefusedNamingThem) {
  const Frame frame(60, 80, 2.0f);
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(), 0.0}) {
    sg::Intrinsics k = intrinsics(frame);
    k.fx = bad;
    EXPECT_NE(refusal([&] { perceive(frame, {}, &k); }).find("'intrinsics.fx'"), std::string::npos);
  }
  sg::Intrinsics k = intrinsics(frame);
  k.cy = std::nan("");
  EXPECT_NE(refusal([&] { perceive(frame, {}, &k); }).find("'intrinsics.cy'"), std::string::npos);
  sg::CameraPose pose;
  pose.matrix(0, 3) = std::nan("");
  EXPECT_NE(refusal([&] { perceive(frame, {}, nullptr, pose); }).find("'camera_pose'"),
            std::string::npos);
}

TEST(Settings, TheFeaturesOfASurfaceRefuseModelSettingsOutOfRange) {
  sg::Cloud::Ptr cloud(new sg::Cloud(4, 1, pcl::PointXYZRGB(0.0f, 0.0f, 2.0f)));
  for (int i = 0; i < 4; ++i) (*cloud)[i].x = 0.1f * i;
  sg::Normals::Ptr normals(new sg::Normals(4, 1));
  pcl::PointIndices surface;
  surface.indices = {0, 1, 2, 3};
  sg::FeatureConfig config;
  config.sphere_threshold = -1.0;
  EXPECT_NE(refusal([&] {
              sg::surfaceFeatures(cloud, normals, surface, config);
            }).find("'features.sphere_threshold'"),
            std::string::npos);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
