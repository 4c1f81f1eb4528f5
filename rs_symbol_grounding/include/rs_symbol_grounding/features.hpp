// The 28-value feature vector of one surface (thesis 7.4.2, SPEC 8), in this order:
//   0-2   least-squares plane normal (nx, ny, nz), facing the camera      (item 1)
//   3     surface curvature lambda0 / (lambda0 + lambda1 + lambda2)        (item 1)
//   4-7   MLESAC inlier ratios: plane, cylinder, sphere, line              (item 2)
//   8-19  4-bin normalised histograms of R, then G, then B                 (item 3)
//   20-22 centroid (x, y, z), metres: optical frame here, the reference frame
//         in perceiveSurfaces                                              (item 4)
//   23    surface size: width * height, m^2                                (item 4)
//   24    cubic size: width * height * depth, m^3                          (item 4)
//   25-27 width, height, depth: extents along the 1st, 2nd, 3rd principal axes
#pragma once

#include <pcl/PointIndices.h>

#include <array>

#include "rs_symbol_grounding/cloud.hpp"
#include "rs_symbol_grounding/config.hpp"
#include "rs_symbol_grounding/segmentation.hpp"

namespace rs_symbol_grounding {

constexpr int kFeatureCount = 28;
constexpr int kHistogramBins = 4;
constexpr int kCentroidIndex = 20;
using FeatureVector = std::array<float, kFeatureCount>;

// Features of the surface `indices` of cloud; normals are needed by the cylinder model.
// Throws std::invalid_argument for a surface of fewer than 4 points.
FeatureVector surfaceFeatures(const Cloud::ConstPtr& cloud, const Normals::ConstPtr& normals,
                              const pcl::PointIndices& indices, const FeatureConfig& config);

}  // namespace rs_symbol_grounding
