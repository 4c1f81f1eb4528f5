// Region growing on the organised cloud's grid (thesis 7.4.1): PCL RegionGrowing's
// algorithm, each point's neighbours the k nearest in 3D among a fixed window of cells.
#pragma once

#include <pcl/PointIndices.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "rs_symbol_grounding/cloud.hpp"
#include "rs_symbol_grounding/config.hpp"
#include "rs_symbol_grounding/segmentation.hpp"

namespace rs_symbol_grounding {

// The tests and the order of pcl::RegionGrowing (smooth mode, no residual test): seeds in
// ascending curvature; a region grows breadth first from its seed; a neighbour joins when
// its normal is within the smoothness angle of the current point's, and grows the region
// further when its curvature is at most the threshold. A point's neighbours are the k
// nearest in 3D among the window x window cells around it (PCL finds the k nearest of the
// whole image, which costs a search per point): within a surface the same, at a depth
// jump the near side's. Regions are returned as PCL returns them (in the order grown,
// indices ascending, sizes within [min_size, max_size]). Buffers are kept between frames.
class GridRegionGrowing {
 public:
  std::vector<pcl::PointIndices> segment(const Cloud& cloud, const Normals& normals,
                                         const SegmentationConfig& config, int min_size,
                                         int max_size);

 private:
  void prepare(const Cloud& cloud, const Normals& normals, int half);
  int grow(int seed, int label, float cos_threshold, float curvature, int neighbours);

  // A cell of the padded grid: an absent point is infinitely far.
  struct GridPoint {
    Eigen::Vector3f position, normal;
    float curvature = 0.0f;
  };
  static constexpr std::size_t kBlock = 8;  // distances compared a block at a time

  int width_ = 0, padded_width_ = 0, half_ = 0;
  std::vector<GridPoint> points_;     // the padded grid
  std::vector<int> labels_;           // -2 absent, -1 not yet in a region
  std::vector<int> offsets_;          // of the window's cells on the padded grid
  std::vector<float> distances_;      // squared, of the window's cells
  std::vector<int> queue_;            // padded cells, breadth first
  std::vector<std::uint64_t> seeds_;  // curvature bits << 32 | padded cell
  std::vector<int> sizes_;            // of every region grown, in label order
};

}  // namespace rs_symbol_grounding
