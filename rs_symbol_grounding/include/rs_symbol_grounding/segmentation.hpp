// Segmentation of an organised cloud into smooth surfaces (thesis 7.4.1).
#pragma once

#include <pcl/PointIndices.h>
#include <pcl/point_types.h>

#include <vector>

#include "rs_symbol_grounding/cloud.hpp"
#include "rs_symbol_grounding/config.hpp"

namespace rs_symbol_grounding {

using Normals = pcl::PointCloud<pcl::Normal>;

// Integral-image normals of an organised cloud (NaN where undefined); the window is
// normal_smoothing / stride pixels, so that it covers the same area at every stride.
Normals::Ptr estimateNormals(const Cloud::ConstPtr& cloud, const SegmentationConfig& config,
                             int stride);

// The same into `normals`; the integral images are kept per thread between frames.
void estimateNormals(const Cloud::ConstPtr& cloud, const SegmentationConfig& config, int stride,
                     Normals& normals);

// Region growing over the points with a finite position and normal, their neighbours
// found as config.search says: the grid's window (GridRegionGrowing, an organised cloud),
// or PCL's RegionGrowing with OrganizedNeighbor (intrinsics and stride project a point to
// its grid pixel) or a kd-tree. Cluster sizes are config's pixels divided by stride^2.
// Returns the surfaces as indices into cloud.
std::vector<pcl::PointIndices> segmentSurfaces(const Cloud::ConstPtr& cloud,
                                               const Normals::Ptr& normals,
                                               const SegmentationConfig& config, int stride,
                                               const Intrinsics& intrinsics);

}  // namespace rs_symbol_grounding
