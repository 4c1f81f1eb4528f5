#include "rs_symbol_grounding/segmentation.hpp"

#include <pcl/common/point_tests.h>
#include <pcl/features/integral_image_normal.h>
#include <pcl/search/kdtree.h>
#include <pcl/search/organized.h>
#include <pcl/segmentation/region_growing.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "rs_symbol_grounding/grid_growing.hpp"
#include "rs_symbol_grounding/validation.hpp"

namespace rs_symbol_grounding {

namespace {

using Point = pcl::PointXYZRGB;

// PCL's OrganizedNeighbor with the camera's projection instead of one estimated from the
// cloud: that estimate fails for a scene that is one plane (degenerate), and it costs a
// fit per frame. The grid pixel (column, row) of a point is its image pixel / stride.
class ProjectedNeighbours : public pcl::search::OrganizedNeighbor<Point> {
 public:
  ProjectedNeighbours(const Intrinsics& intrinsics, int stride) {
    const float s = static_cast<float>(stride);
    KR_ << static_cast<float>(intrinsics.fx) / s, 0.0f, static_cast<float>(intrinsics.cx) / s, 0.0f,
        static_cast<float>(intrinsics.fy) / s, static_cast<float>(intrinsics.cy) / s, 0.0f, 0.0f,
        1.0f;
    projection_matrix_.setZero();
    projection_matrix_.topLeftCorner<3, 3>() = KR_;
    KR_KRT_ = KR_ * KR_.transpose();
  }

  void setInputCloud(const PointCloudConstPtr& cloud,
                     const pcl::IndicesConstPtr& indices = pcl::IndicesConstPtr()) override {
    input_ = cloud;
    indices_ = indices;
    if (indices_ && !indices_->empty()) {
      mask_.assign(input_->size(), 0);
      for (const auto& i : *indices_) mask_[i] = 1;
    } else {
      mask_.assign(input_->size(), 1);
    }
  }
};

}  // namespace

Normals::Ptr estimateNormals(const Cloud::ConstPtr& cloud, const SegmentationConfig& config,
                             int stride) {
  auto normals = Normals::Ptr(new Normals);
  estimateNormals(cloud, config, stride, *normals);
  return normals;
}

void estimateNormals(const Cloud::ConstPtr& cloud, const SegmentationConfig& config, int stride,
                     Normals& normals) {
  // PCL's integral images index past a grid smaller than their window.
  checkSegmentation(config);
  checkCloudSize(*cloud, config, stride);
  checkCloudDepth(*cloud, config, stride);
  // One estimator per thread: its integral images keep their memory from frame to frame.
  // A new one for a cloud of another size: PCL's IntegralImage2D keeps the size of the
  // largest cloud it has seen and reads a smaller one as if it were that large.
  using Estimation = pcl::IntegralImageNormalEstimation<pcl::PointXYZRGB, pcl::Normal>;
  thread_local std::optional<Estimation> kept;
  thread_local std::pair<std::uint32_t, std::uint32_t> kept_size{0, 0};
  if (!kept || kept_size != std::make_pair(cloud->width, cloud->height)) {
    kept.emplace();
    kept_size = {cloud->width, cloud->height};
  }
  Estimation& estimation = *kept;
  // Covariance matrix: of the integral-image methods the one that also gives the
  // curvature region growing needs (average 3D gradient leaves it NaN); a depth-dependent
  // window follows the sensor's noise growing with z, and depth jumps end a surface.
  estimation.setNormalEstimationMethod(estimation.COVARIANCE_MATRIX);
  estimation.setMaxDepthChangeFactor(static_cast<float>(config.normal_max_depth_change));
  estimation.setNormalSmoothingSize(
      std::max(2.0f, static_cast<float>(config.normal_smoothing / stride)));
  estimation.setDepthDependentSmoothing(true);
  estimation.setInputCloud(cloud);
  estimation.compute(normals);
}

std::vector<pcl::PointIndices> segmentSurfaces(const Cloud::ConstPtr& cloud,
                                               const Normals::Ptr& normals,
                                               const SegmentationConfig& config, int stride,
                                               const Intrinsics& intrinsics) {
  checkSegmentation(config);
  checkIntrinsics(intrinsics);
  if (stride < 1)
    throw std::invalid_argument("'stride' must be at least 1, got " + std::to_string(stride));
  if (normals->size() != cloud->size())
    throw std::invalid_argument("normals must be as many as the cloud's points");
  const long long area = static_cast<long long>(stride) * stride;  // no overflow for any stride
  const int min_size = static_cast<int>(std::max(1LL, config.min_cluster_pixels / area));
  const int max_size =
      static_cast<int>(std::max<long long>(min_size, config.max_cluster_pixels / area));
  if (config.search == NeighbourSearch::kWindow && cloud->isOrganized()) {
    thread_local GridRegionGrowing grid;  // its buffers kept from frame to frame
    return grid.segment(*cloud, *normals, config, min_size, max_size);
  }
  // Region growing sees only points with a position and a normal.
  auto valid = pcl::IndicesPtr(new pcl::Indices);
  valid->reserve(cloud->size());
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const auto& p = (*cloud)[i];
    const auto& n = (*normals)[i];
    if (pcl::isFinite(p) && std::isfinite(n.normal_x) && std::isfinite(n.curvature))
      valid->push_back(static_cast<pcl::index_t>(i));
  }
  if (static_cast<int>(valid->size()) < min_size) return {};

  // 7.4.1: surfaces from a smoothness and a curvature threshold (PCL's tutorial).
  pcl::RegionGrowing<pcl::PointXYZRGB, pcl::Normal> growing;
  growing.setMinClusterSize(min_size);
  growing.setMaxClusterSize(max_size);
  // The neighbours of an organised cloud are found in its image (exact k nearest, the
  // kd-tree's), without building a tree.
  if (config.search == NeighbourSearch::kOrganised && cloud->isOrganized())
    growing.setSearchMethod(std::make_shared<ProjectedNeighbours>(intrinsics, stride));
  else
    growing.setSearchMethod(
        pcl::search::KdTree<pcl::PointXYZRGB>::Ptr(new pcl::search::KdTree<pcl::PointXYZRGB>));
  growing.setNumberOfNeighbours(config.neighbours);
  growing.setInputCloud(cloud);
  growing.setIndices(valid);
  growing.setInputNormals(normals);
  growing.setSmoothnessThreshold(
      static_cast<float>(config.smoothness_threshold_deg / 180.0 * M_PI));
  growing.setCurvatureThreshold(static_cast<float>(config.curvature_threshold));
  std::vector<pcl::PointIndices> surfaces;
  growing.extract(surfaces);
  return surfaces;
}

}  // namespace rs_symbol_grounding
