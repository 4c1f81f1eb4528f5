#include "rs_symbol_grounding/segmentation.hpp"

#include <pcl/features/integral_image_normal.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/comparator.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>
#include <pcl/segmentation/region_growing.h>

#include <algorithm>
#include <cmath>

namespace rs_symbol_grounding {

namespace {

using Point = pcl::PointXYZRGB;

// Two grid neighbours are one surface when both have a normal, their normals differ by
// less than the smoothness threshold (the test of PCL's RegionGrowing), both curvatures
// are at most the curvature threshold, and no depth jump lies between them (the depth
// change of the integral-image normals: a factor of the depth).
class SmoothnessComparator : public pcl::Comparator<Point> {
 public:
  SmoothnessComparator(const Normals::ConstPtr& normals, const SegmentationConfig& config)
      : normals_(normals),
        cos_smoothness_(
            static_cast<float>(std::cos(config.smoothness_threshold_deg * M_PI / 180.0))),
        curvature_(static_cast<float>(config.curvature_threshold)),
        depth_change_(static_cast<float>(config.normal_max_depth_change)) {}

  bool compare(int a, int b) const override {
    const pcl::Normal& na = (*normals_)[a];
    const pcl::Normal& nb = (*normals_)[b];
    if (!(na.curvature <= curvature_) || !(nb.curvature <= curvature_)) return false;
    const float za = (*input_)[a].z, zb = (*input_)[b].z;
    if (!(std::abs(za - zb) <= depth_change_ * std::min(za, zb))) return false;
    const float dot =
        na.normal_x * nb.normal_x + na.normal_y * nb.normal_y + na.normal_z * nb.normal_z;
    return std::abs(dot) >= cos_smoothness_;
  }

 private:
  Normals::ConstPtr normals_;
  float cos_smoothness_, curvature_, depth_change_;
};

std::vector<pcl::PointIndices> organisedSurfaces(const Cloud::ConstPtr& cloud,
                                                 const Normals::Ptr& normals,
                                                 const SegmentationConfig& config, int min_size,
                                                 int max_size) {
  auto comparator = std::make_shared<SmoothnessComparator>(normals, config);
  comparator->setInputCloud(cloud);
  pcl::OrganizedConnectedComponentSegmentation<Point, pcl::Label> segmentation(comparator);
  segmentation.setInputCloud(cloud);
  pcl::PointCloud<pcl::Label> labels;
  std::vector<pcl::PointIndices> components;
  segmentation.segment(labels, components);
  std::vector<pcl::PointIndices> surfaces;
  for (auto& component : components) {
    const int size = static_cast<int>(component.indices.size());
    if (size >= min_size && size <= max_size) surfaces.push_back(std::move(component));
  }
  return surfaces;
}

}  // namespace

Normals::Ptr estimateNormals(const Cloud::ConstPtr& cloud, const SegmentationConfig& config,
                             int stride) {
  auto normals = Normals::Ptr(new Normals);
  estimateNormals(cloud, config, stride, *normals);
  return normals;
}

void estimateNormals(const Cloud::ConstPtr& cloud, const SegmentationConfig& config, int stride,
                     Normals& normals) {
  // One estimator per thread: its integral images keep their memory from frame to frame.
  thread_local pcl::IntegralImageNormalEstimation<pcl::PointXYZRGB, pcl::Normal> estimation;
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
  const int max_size = std::max(min_size, config.max_cluster_pixels / area);
  if (config.method == SegmentationMethod::kOrganised)
    return organisedSurfaces(cloud, normals, config, min_size, max_size);

  // 7.4.1: surfaces from a smoothness and a curvature threshold (PCL's tutorial).
  pcl::RegionGrowing<pcl::PointXYZRGB, pcl::Normal> growing;
  growing.setMinClusterSize(min_size);
  growing.setMaxClusterSize(max_size);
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
