// The core's pipeline: images to cloud, surfaces and features (thesis 7.4, figure 7.1).
#pragma once

#include <vector>

#include "rs_symbol_grounding/cloud.hpp"
#include "rs_symbol_grounding/config.hpp"
#include "rs_symbol_grounding/features.hpp"

namespace rs_symbol_grounding {

// Wall-clock milliseconds of each stage of one frame (the benchmark's profile).
struct StageTimes {
  double conversion = 0.0;      // images to the filtered organised cloud
  double normals = 0.0;         // integral-image normals
  double region_growing = 0.0;  // region growing (7.4.1), or the whole object stage
  double features = 0.0;        // the 28 features of every surface, MLESAC included
};

struct Surface {
  std::vector<int> pixels;  // row * width + column in the full-resolution image
  FeatureVector features;
  int object = -1;  // the object stage's object it belongs to; -1 from region growing
};

// Filter, normals, region growing (or the object stage, config.objects.stage), then one feature
// vector per surface, its centroid in the reference frame of camera_pose (the other features do not
// depend on the frame, or stay in the optical frame: the normal, facing the camera).
std::vector<Surface> perceiveSurfaces(const ImageView<float>& depth,
                                      const ImageView<std::uint8_t>& rgb,
                                      const Intrinsics& intrinsics, const PerceptionConfig& config,
                                      const CameraPose& camera_pose, StageTimes* times = nullptr);

}  // namespace rs_symbol_grounding

namespace rs_symbol_grounding {

// PCL's console messages on (true) or off. MLESAC reports every degenerate sample of a
// small or flat surface ("Sample points too similar or collinear"), which is expected here.
void setPclMessages(bool on);

}  // namespace rs_symbol_grounding
