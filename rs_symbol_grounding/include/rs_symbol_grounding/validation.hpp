// The checks at the core's entry points. A frame, a setting, the intrinsics or a camera pose
// that a stage cannot work on is refused before any stage runs, with one
// std::invalid_argument naming the field and what is wrong with it (ValueError in Python).
#pragma once

#include <pcl/PointIndices.h>

#include <stdexcept>

#include "rs_symbol_grounding/cloud.hpp"
#include "rs_symbol_grounding/config.hpp"
#include "rs_symbol_grounding/segmentation.hpp"

namespace rs_symbol_grounding {

// A frame with fewer rows or columns than the integral-image normals need: at the stride's
// grid, a border of normal_smoothing / stride cells on each side has no normal, and one cell
// more than both borders is the least that has one.
class FrameTooSmall : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Every field within the range it is documented for (config.hpp; config.py has the same
// limits), non-finite values refused where they make no sense. checkConfig checks all four.
void checkFilter(const FilterConfig& filter);
void checkSegmentation(const SegmentationConfig& segmentation);
void checkFeatures(const FeatureConfig& features);
void checkObjects(const ObjectConfig& objects);
void checkConfig(const PerceptionConfig& config);

// Focal lengths finite and positive, the principal point finite.
void checkIntrinsics(const Intrinsics& intrinsics);

// Sixteen finite values.
void checkCameraPose(const CameraPose& pose);

// The fewest pixels a side of a frame needs with these settings (see FrameTooSmall).
int minimumFrameSide(const FilterConfig& filter, const SegmentationConfig& segmentation);

// Throws FrameTooSmall for a frame of height x width pixels below minimumFrameSide.
void checkFrameSize(int height, int width, const FilterConfig& filter,
                    const SegmentationConfig& segmentation);

// The same for the grid of a cloud (stride already applied), the normals' window being
// normal_smoothing / stride cells.
void checkCloudSize(const Cloud& cloud, const SegmentationConfig& segmentation, int stride);

// The deepest point the normals' window supports: PCL widens it by depth / 10 cells, and past
// 10 (border + 1) metres it reaches beyond the border into memory outside the image.
double maximumNormalDepth(const SegmentationConfig& segmentation, int stride);

// Throws std::invalid_argument for a point of the cloud deeper than maximumNormalDepth.
void checkCloudDepth(const Cloud& cloud, const SegmentationConfig& segmentation, int stride);

// Throws std::invalid_argument for a surface index outside the cloud, more indices than the
// cloud has points, a surface point that is not finite, or normals that are not one per point.
void checkSurface(const Cloud& cloud, const Normals& normals, const pcl::PointIndices& surface);

}  // namespace rs_symbol_grounding
