#include "rs_symbol_grounding/segmentation.hpp"

#include <pcl/features/integral_image_normal.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>

#include <algorithm>
#include <cmath>

namespace rs_symbol_grounding {

Normals::Ptr estimateNormals(const Cloud::ConstPtr& cloud, const SegmentationConfig& config,
                             int stride) {
  pcl::IntegralImageNormalEstimation<pcl::PointXYZRGB, pcl::Normal> estimation;
  // Covariance matrix: of the integral-image methods the one that also gives the
  // curvature region growing needs (average 3D gradient leaves it NaN); a depth-dependent
  // window follows the sensor's noise growing with z, and depth jumps end a surface.
  estimation.setNormalEstimationMethod(estimation.COVARIANCE_MATRIX);
  estimation.setMaxDepthChangeFactor(static_cast<float>(config.normal_max_depth_change));
  estimation.setNormalSmoothingSize(
      std::max(2.0f, static_cast<float>(config.normal_smoothing / stride)));
  estimation.setDepthDependentSmoothing(true);
  estimation.setInputCloud(cloud);
  auto normals = Normals::Ptr(new Normals);
  estimation.compute(*normals);
  return normals;
}

std::vector<pcl::PointIndices> segmentSurfaces(const Cloud::ConstPtr& cloud,
                                               const Normals::Ptr& normals,
                                               const SegmentationConfig& config, int stride) {
  // Region growing sees only points with a position and a normal.
  auto valid = pcl::IndicesPtr(new pcl::Indices);
  valid->reserve(cloud->size());
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const auto& p = (*cloud)[i];
    const auto& n = (*normals)[i];
    if (std::isfinite(p.z) && std::isfinite(n.normal_x) && std::isfinite(n.curvature))
      valid->push_back(static_cast<pcl::index_t>(i));
  }
  const int area = stride * stride;
  const int min_size = std::max(1, config.min_cluster_pixels / area);
  if (static_cast<int>(valid->size()) < min_size) return {};

  // 7.4.1: surfaces from a smoothness and a curvature threshold (PCL's tutorial).
  pcl::RegionGrowing<pcl::PointXYZRGB, pcl::Normal> growing;
  growing.setMinClusterSize(min_size);
  growing.setMaxClusterSize(std::max(min_size, config.max_cluster_pixels / area));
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
