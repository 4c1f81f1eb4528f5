// What the fuzz targets read from libFuzzer's bytes: sizes, settings, poses and images, each
// value either a plain one within its usual range or one of the values that break code
// (NaN, infinities, zero, negatives, the extremes of the type).
#pragma once

#include <fuzzer/FuzzedDataProvider.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "rs_symbol_grounding/config.hpp"

namespace rs_symbol_grounding::fuzz {

// A double: the default, one in [low, high], or a special value.
inline double pickDouble(FuzzedDataProvider& in, double usual, double low, double high) {
  constexpr double kSpecial[] = {std::numeric_limits<double>::quiet_NaN(),
                                 std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity(),
                                 0.0,
                                 -1.0,
                                 1e-300,
                                 1e300,
                                 std::numeric_limits<double>::max(),
                                 std::numeric_limits<double>::lowest()};
  switch (in.ConsumeIntegralInRange(0, 3)) {
    case 0:
      return usual;
    case 1:
      return in.ConsumeFloatingPointInRange(low, high);
    case 2:
      return in.PickValueInArray(kSpecial);
    default:
      return in.ConsumeFloatingPoint<double>();
  }
}

// An int: the default, one in [low, high], or an extreme.
inline int pickInt(FuzzedDataProvider& in, int usual, int low, int high) {
  constexpr int kSpecial[] = {
      0, -1, 1, 2, std::numeric_limits<int>::max(), std::numeric_limits<int>::min()};
  switch (in.ConsumeIntegralInRange(0, 2)) {
    case 0:
      return usual;
    case 1:
      return in.ConsumeIntegralInRange(low, high);
    default:
      return in.PickValueInArray(kSpecial);
  }
}

// Settings near the defaults, any field possibly out of its range. Fields whose cost grows
// without bound (window, iterations) stay within a range that keeps one input fast.
inline PerceptionConfig pickConfig(FuzzedDataProvider& in) {
  PerceptionConfig c;
  if (!in.ConsumeBool()) return c;
  auto& f = c.filter;
  f.stride = pickInt(in, f.stride, -2, 8);
  f.min_depth = pickDouble(in, f.min_depth, -1.0, 5.0);
  f.max_depth = pickDouble(in, f.max_depth, -1.0, 10.0);
  f.max_forward = pickDouble(in, f.max_forward, -1.0, 10.0);
  f.camera_height = pickDouble(in, f.camera_height, -2.0, 3.0);
  f.camera_pitch_deg = pickDouble(in, f.camera_pitch_deg, -180.0, 180.0);
  f.floor_tolerance = pickDouble(in, f.floor_tolerance, -1.0, 1.0);
  auto& s = c.segmentation;
  s.search = in.PickValueInArray(
      {NeighbourSearch::kWindow, NeighbourSearch::kOrganised, NeighbourSearch::kKdTree});
  s.window = pickInt(in, s.window, -3, 15);
  s.smoothness_threshold_deg = pickDouble(in, s.smoothness_threshold_deg, -10.0, 360.0);
  s.curvature_threshold = pickDouble(in, s.curvature_threshold, -1.0, 2.0);
  s.neighbours = pickInt(in, s.neighbours, -1, 64);
  s.min_cluster_pixels = pickInt(in, s.min_cluster_pixels, -10, 2000);
  s.max_cluster_pixels = pickInt(in, s.max_cluster_pixels, -10, 2000000);
  s.normal_max_depth_change = pickDouble(in, s.normal_max_depth_change, -1.0, 1.0);
  s.normal_smoothing = pickDouble(in, s.normal_smoothing, -1.0, 40.0);
  auto& t = c.features;
  t.plane_threshold = pickDouble(in, t.plane_threshold, -1.0, 1.0);
  t.cylinder_threshold = pickDouble(in, t.cylinder_threshold, -1.0, 1.0);
  t.sphere_threshold = pickDouble(in, t.sphere_threshold, -1.0, 1.0);
  t.line_threshold = pickDouble(in, t.line_threshold, -1.0, 1.0);
  t.max_iterations = pickInt(in, t.max_iterations, -5, 100);
  t.max_model_points = pickInt(in, t.max_model_points, -5, 300);
  t.min_radius = pickDouble(in, t.min_radius, -1.0, 2.0);
  t.max_radius = pickDouble(in, t.max_radius, -1.0, 3.0);
  return c;
}

// The object stage for real depth (object_stage.hpp) now and then, with settings near its
// defaults or out of their ranges; otherwise the simulator's region growing.
inline void pickObjects(FuzzedDataProvider& in, ObjectConfig& o) {
  if (in.ConsumeIntegralInRange(0, 2) != 0) return;
  o.stage = SurfaceStage::kObjects;
  if (!in.ConsumeBool()) return;
  o.support_min_pixels = pickInt(in, 40, -5, 5000);
  o.support_angular_deg = pickDouble(in, o.support_angular_deg, -5.0, 200.0);
  o.support_distance = pickDouble(in, o.support_distance, -1.0, 1.0);
  o.support_max_curvature = pickDouble(in, o.support_max_curvature, -1.0, 1.0);
  o.support_margin = pickDouble(in, o.support_margin, -1.0, 1.0);
  o.cluster_distance = pickDouble(in, o.cluster_distance, -1.0, 1.0);
  o.concave_deg = pickDouble(in, o.concave_deg, -10.0, 400.0);
  o.colour_chroma = pickDouble(in, 0.05, -1.0, 2.0);
  o.colour_min_intensity = pickDouble(in, o.colour_min_intensity, -10.0, 300.0);
  o.surface_concave_deg = pickDouble(in, 10.0, -10.0, 400.0);
  o.surface_chroma = pickDouble(in, o.surface_chroma, -1.0, 2.0);
  o.min_object_pixels = pickInt(in, o.min_object_pixels, -5, 5000);
  o.object_surfaces = in.ConsumeBool();
}

// A camera pose: the identity, the nominal mounting, a rigid one from angles and a
// translation, or sixteen arbitrary values.
inline CameraPose pickPose(FuzzedDataProvider& in, const FilterConfig& filter) {
  CameraPose pose;
  switch (in.ConsumeIntegralInRange(0, 3)) {
    case 0:
      return pose;
    case 1:
      return nominalCameraPose(filter);
    case 2: {
      const double a = pickDouble(in, 0.0, -M_PI, M_PI), b = pickDouble(in, 0.0, -M_PI, M_PI);
      pose.matrix.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
                                           Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()))
                                              .toRotationMatrix();
      for (int r = 0; r < 3; ++r) pose.matrix(r, 3) = pickDouble(in, 0.0, -5.0, 5.0);
      return pose;
    }
    default:
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) pose.matrix(r, c) = pickDouble(in, pose.matrix(r, c), -2, 2);
      return pose;
  }
}

// A depth in metres from one byte: mostly within the sensor's range, sometimes NaN, an
// infinity, zero or negative; `base` and `slope` make smooth surfaces of the rest.
inline float depthOf(std::uint8_t byte, float base) {
  switch (byte >> 5) {
    case 0:
      return std::numeric_limits<float>::quiet_NaN();
    case 1:
      return (byte & 1) ? std::numeric_limits<float>::infinity()
                        : -std::numeric_limits<float>::infinity();
    case 2:
      return (byte & 1) ? 0.0f : -static_cast<float>(byte);
    default:
      return base + 0.01f * static_cast<float>(byte & 31);
  }
}

}  // namespace rs_symbol_grounding::fuzz
