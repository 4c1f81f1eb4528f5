// Unit tests of the PCL core on synthetic depth images: ray-cast planes, spheres, boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "rs_symbol_grounding/perception.hpp"

namespace sg = rs_symbol_grounding;

namespace {

constexpr int kWidth = 320, kHeight = 240;
const float kNaN = std::numeric_limits<float>::quiet_NaN();

struct Frame {
  std::vector<float> depth = std::vector<float>(kWidth * kHeight, kNaN);
  std::vector<std::uint8_t> rgb = std::vector<std::uint8_t>(3 * kWidth * kHeight, 200);
  sg::ImageView<float> depthView() const { return {depth.data(), kHeight, kWidth, 1}; }
  sg::ImageView<std::uint8_t> rgbView() const { return {rgb.data(), kHeight, kWidth, 3}; }
};

sg::Intrinsics intrinsics() { return {285.0, 285.0, 159.5, 119.5}; }

// Depth of the nearest hit of each pixel's ray (direction (x, y, 1) per unit z).
Frame rayCast(const std::function<float(double, double)>& hit) {
  Frame frame;
  const auto k = intrinsics();
  for (int v = 0; v < kHeight; ++v)
    for (int u = 0; u < kWidth; ++u)
      frame.depth[v * kWidth + u] = hit((u - k.cx) / k.fx, (v - k.cy) / k.fy);
  return frame;
}

float sphereDepth(double x, double y, double cx, double cy, double cz, double r) {
  // |t d - c|^2 = r^2 with d = (x, y, 1): the smaller root is the depth z = t.
  const double a = x * x + y * y + 1.0, b = -2.0 * (x * cx + y * cy + cz);
  const double c = cx * cx + cy * cy + cz * cz - r * r, disc = b * b - 4 * a * c;
  return disc < 0 ? kNaN : static_cast<float>((-b - std::sqrt(disc)) / (2 * a));
}

float boxDepth(double x, double y, const double lo[3], const double hi[3]) {
  // The slab method for an axis-aligned box; t is the depth since d_z = 1.
  const double d[3] = {x, y, 1.0};
  double near = 0.0, far = 1e9;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (0.0 < lo[i] || 0.0 > hi[i]) return kNaN;
      continue;
    }
    double t0 = lo[i] / d[i], t1 = hi[i] / d[i];
    if (t0 > t1) std::swap(t0, t1);
    near = std::max(near, t0);
    far = std::min(far, t1);
  }
  return near <= far ? static_cast<float>(near) : kNaN;
}

sg::PerceptionConfig config() {
  sg::PerceptionConfig c;
  c.filter.stride = 1;
  c.filter.floor_tolerance = 0.0;  // these scenes have no floor to remove
  c.segmentation.min_cluster_pixels = 100;
  return c;
}

std::vector<sg::Surface> perceive(const Frame& f, const sg::PerceptionConfig& c = config()) {
  return sg::perceiveSurfaces(f.depthView(), f.rgbView(), intrinsics(), c, sg::CameraPose{});
}

}  // namespace

TEST(Segmentation, APlaneIsOneRegionWithAPlaneInlierRatioNearOne) {
  const Frame frame = rayCast(
      [](double x, double y) { return std::abs(x) < 0.4 && std::abs(y) < 0.3 ? 2.0f : kNaN; });
  const auto surfaces = perceive(frame);
  ASSERT_EQ(surfaces.size(), 1u);
  const auto& f = surfaces[0].features;
  EXPECT_GT(f[4], 0.95f);           // plane inlier ratio
  EXPECT_NEAR(f[2], -1.0f, 1e-3f);  // the normal faces the camera: -z
  EXPECT_LT(f[3], 1e-3f);           // no curvature
  EXPECT_NEAR(f[22], 2.0f, 1e-3f);  // centroid z
  EXPECT_LT(f[27], 0.01f);          // no depth extent
}

TEST(Segmentation, EverySearchGivesTheSameSurfaces) {
  // A 0.6 x 0.4 m panel at 2 m before a wall at 3 m: the same normal, a depth jump between,
  // which the window's nearest neighbours do not cross.
  const Frame frame = rayCast(
      [](double x, double y) { return std::abs(x) < 0.15 && std::abs(y) < 0.1 ? 2.0f : 3.0f; });
  auto c = config();
  c.segmentation.search = sg::NeighbourSearch::kKdTree;
  const auto tree = perceive(frame, c);
  c.segmentation.search = sg::NeighbourSearch::kOrganised;
  const auto organised = perceive(frame, c);
  c.segmentation.search = sg::NeighbourSearch::kWindow;
  const auto window = perceive(frame, c);
  ASSERT_EQ(tree.size(), 2u);
  ASSERT_EQ(organised.size(), tree.size());
  ASSERT_EQ(window.size(), tree.size());
  for (std::size_t i = 0; i < tree.size(); ++i) {
    EXPECT_EQ(organised[i].pixels, tree[i].pixels);
    EXPECT_EQ(organised[i].features, tree[i].features);
    EXPECT_EQ(window[i].pixels, tree[i].pixels);
  }
  const float z0 = tree[0].features[22], z1 = tree[1].features[22];
  EXPECT_NEAR(std::min(z0, z1), 2.0f, 1e-2f);
  EXPECT_NEAR(std::max(z0, z1), 3.0f, 1e-2f);
}

TEST(Profile, EveryStageIsTimed) {
  const Frame frame = rayCast([](double, double) { return 2.0f; });
  sg::StageTimes times;
  sg::perceiveSurfaces(frame.depthView(), frame.rgbView(), intrinsics(), config(), sg::CameraPose{},
                       &times);
  for (const double ms : {times.conversion, times.normals, times.region_growing, times.features})
    EXPECT_GT(ms, 0.0);
}

TEST(Features, ASphereHasAHighSphereRatio) {
  const Frame frame = rayCast([](double x, double y) { return sphereDepth(x, y, 0, 0, 2, 0.3); });
  const auto surfaces = perceive(frame);
  ASSERT_GE(surfaces.size(), 1u);
  const auto largest = std::max_element(surfaces.begin(), surfaces.end(), [](auto& a, auto& b) {
    return a.pixels.size() < b.pixels.size();
  });
  EXPECT_GT(largest->features[6], 0.9f);  // sphere inlier ratio
  EXPECT_GT(largest->features[6], largest->features[4]);
}

TEST(Segmentation, TwoSeparatedBoxesGiveAtLeastTwoRegions) {
  const double lo1[3] = {-0.8, -0.2, 2.0}, hi1[3] = {-0.3, 0.3, 2.5};
  const double lo2[3] = {0.3, -0.2, 2.0}, hi2[3] = {0.8, 0.3, 2.5};
  const Frame frame = rayCast([&](double x, double y) {
    const float a = boxDepth(x, y, lo1, hi1), b = boxDepth(x, y, lo2, hi2);
    return std::isnan(a) ? b : a;
  });
  const auto surfaces = perceive(frame);
  EXPECT_GE(surfaces.size(), 2u);
  bool left = false, right = false;
  for (const auto& s : surfaces) {
    left = left || s.features[20] < 0.0f;
    right = right || s.features[20] > 0.0f;
  }
  EXPECT_TRUE(left && right);
}

TEST(Segmentation, TheWindowSeparatesABoxFromTheBoxBehindIt) {
  // Two boxes overlapping in the image, the right one 0.3 m behind the left: the faces of
  // both stay apart, as with PCL's search of the whole image.
  const double lo1[3] = {-0.5, -0.2, 2.0}, hi1[3] = {0.1, 0.3, 2.4};
  const double lo2[3] = {-0.1, -0.3, 2.7}, hi2[3] = {0.6, 0.2, 3.1};
  const Frame frame = rayCast([&](double x, double y) {
    const float a = boxDepth(x, y, lo1, hi1), b = boxDepth(x, y, lo2, hi2);
    return std::isnan(a) ? b : a;
  });
  auto c = config();
  c.segmentation.search = sg::NeighbourSearch::kOrganised;
  const auto organised = perceive(frame, c);
  const auto window = perceive(frame);
  ASSERT_EQ(window.size(), organised.size());
  ASSERT_GE(window.size(), 2u);
  for (const auto& s : window) {  // every surface lies on one box
    const float z = s.features[22];
    EXPECT_TRUE(z < 2.45f || z > 2.65f) << "a surface spans both boxes: centroid z " << z;
  }
}

TEST(ReferenceFrame, CentroidsAreInTheFrameOfTheCameraPoseAndTheForwardLimitCutsInIt) {
  const Frame frame = rayCast(
      [](double x, double y) { return std::abs(x) < 0.4 && std::abs(y) < 0.3 ? 2.0f : kNaN; });
  sg::FilterConfig mount;
  mount.camera_height = 1.0;
  mount.camera_pitch_deg = 0.0;  // level: 2 m along the optical axis is 2 m ahead
  const sg::CameraPose pose = sg::nominalCameraPose(mount);
  const auto surfaces =
      sg::perceiveSurfaces(frame.depthView(), frame.rgbView(), intrinsics(), config(), pose);
  ASSERT_EQ(surfaces.size(), 1u);
  EXPECT_NEAR(surfaces[0].features[20], 2.0f, 1e-3f);  // x forward
  EXPECT_NEAR(surfaces[0].features[21], 0.0f, 1e-2f);  // y left
  EXPECT_NEAR(surfaces[0].features[22], 1.0f, 1e-2f);  // z up: the camera's height
  sg::PerceptionConfig near = config();
  near.filter.max_forward = 1.5;
  EXPECT_TRUE(
      sg::perceiveSurfaces(frame.depthView(), frame.rgbView(), intrinsics(), near, pose).empty());
}

TEST(Features, EachColourHistogramSumsToOne) {
  Frame frame = rayCast(
      [](double x, double y) { return std::abs(x) < 0.4 && std::abs(y) < 0.3 ? 2.0f : kNaN; });
  for (std::size_t i = 0; i < frame.rgb.size(); ++i)
    frame.rgb[i] = static_cast<std::uint8_t>(i * 7);
  const auto surfaces = perceive(frame);
  ASSERT_EQ(surfaces.size(), 1u);
  for (int channel = 0; channel < 3; ++channel) {
    const float* h = surfaces[0].features.data() + 8 + channel * sg::kHistogramBins;
    EXPECT_NEAR(std::accumulate(h, h + sg::kHistogramBins, 0.0f), 1.0f, 1e-5f);
  }
}

TEST(Filter, AStrideKeepsTheSurfaceAndItsPixelsInTheFullImage) {
  const Frame frame = rayCast(
      [](double x, double y) { return std::abs(x) < 0.4 && std::abs(y) < 0.3 ? 2.0f : kNaN; });
  auto c = config();
  c.filter.stride = 2;
  const auto surfaces = perceive(frame, c);
  ASSERT_EQ(surfaces.size(), 1u);
  for (int pixel : surfaces[0].pixels) EXPECT_FALSE(std::isnan(frame.depth[pixel]));
  // The plane spans slopes of +-0.4 at 2 m: 1.6 m wide, less the window at its borders.
  EXPECT_NEAR(surfaces[0].features[25], 1.6f, 0.1f);
}

TEST(Input, BadImagesThrowInvalidArgument) {
  const Frame nan_frame;
  EXPECT_THROW(perceive(nan_frame), std::invalid_argument);  // all NaN
  const Frame frame = rayCast([](double, double) { return 2.0f; });
  const sg::ImageView<float> empty{nullptr, 0, 0, 1};
  EXPECT_THROW(
      sg::perceiveSurfaces(empty, frame.rgbView(), intrinsics(), config(), sg::CameraPose{}),
      std::invalid_argument);
  const sg::ImageView<std::uint8_t> smaller{frame.rgb.data(), kHeight / 2, kWidth, 3};
  EXPECT_THROW(
      sg::perceiveSurfaces(frame.depthView(), smaller, intrinsics(), config(), sg::CameraPose{}),
      std::invalid_argument);
  const sg::ImageView<std::uint8_t> grey{frame.rgb.data(), kHeight, kWidth, 1};
  EXPECT_THROW(
      sg::perceiveSurfaces(frame.depthView(), grey, intrinsics(), config(), sg::CameraPose{}),
      std::invalid_argument);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
