// Objects on real depth: the supporting planes (a floor, a table) removed, what stands on
// them clustered on the organised cloud, and the smooth surfaces inside each object kept
// for the features (7.4.2 needs surfaces: a box's faces, a cup's side). On the simulator's
// frames region growing over the whole cloud finds the concepts; on a real sensor's noisy
// depth one smoothness angle either merges a table with its objects or splits both.
#pragma once

#include <pcl/PointIndices.h>

#include <vector>

#include "rs_symbol_grounding/cloud.hpp"
#include "rs_symbol_grounding/config.hpp"
#include "rs_symbol_grounding/segmentation.hpp"

namespace rs_symbol_grounding {

// Surfaces (indices into cloud) and, for each, the object it belongs to (0, 1, ...).
struct ObjectSurfaces {
  std::vector<pcl::PointIndices> surfaces;
  std::vector<int> objects;
  int object_count = 0;
};

// 1. PCL's OrganizedMultiPlaneSegmentation (refined) finds the planes of at least
//    support_min_pixels; their inliers, and the points within support_margin of their
//    models, are the support. 2. PCL's OrganizedConnectedComponentSegmentation with a
//    EuclideanClusterComparator joins neighbouring grid cells off the support closer than
//    cluster_distance z^2 (with concave_deg < 180, and not across a concave crease of more
//    than that angle: LCCP's convexity test; with colour_chroma > 0, nor between cells
//    brighter than colour_min_intensity whose chromaticities differ by more); components of
//    min_object_pixels or more are the objects.
//    3. With object_surfaces, region growing (segmentSurfaces) inside the objects splits
//    each into its smooth surfaces, a region that spans two objects cut between them; the
//    points of an object no surface took are one more surface of it (its only one when
//    none reached the minimum size).
//    4. With surface_concave_deg < 180 or surface_chroma > 0, the adjacent surfaces of each
//    object stay together only when their mean normals differ by less than
//    surface_concave_deg or meet convexly (LCCP's test on surfaces) and, with
//    surface_chroma > 0, their mean chromaticities differ by at most that; the groups so
//    joined are the objects, and the points no surface took go to the nearest surface of
//    their object on the grid. The cloud must be organised; normals are those of
//    estimateNormals.
ObjectSurfaces segmentObjects(const Cloud::ConstPtr& cloud, const Normals::Ptr& normals,
                              const PerceptionConfig& config, const Intrinsics& intrinsics);

}  // namespace rs_symbol_grounding
