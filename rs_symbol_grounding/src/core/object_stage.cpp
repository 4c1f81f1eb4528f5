#include "rs_symbol_grounding/object_stage.hpp"

#include <pcl/segmentation/euclidean_cluster_comparator.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace rs_symbol_grounding {

namespace {

using Labels = pcl::PointCloud<pcl::Label>;
constexpr std::uint32_t kFree = 0;     // a point off the support: may join an object
constexpr std::uint32_t kSupport = 1;  // a point of a supporting plane, or invalid

// Step 1: the labels, kSupport for the points of the supporting planes and invalid points.
void labelSupport(const Cloud::ConstPtr& cloud, const Normals::Ptr& normals,
                  const ObjectConfig& config, int area, Labels& labels) {
  labels.resize(cloud->size());
  labels.width = cloud->width;
  labels.height = cloud->height;
  for (std::size_t i = 0; i < cloud->size(); ++i)
    labels[i].label = std::isfinite((*cloud)[i].z) ? kFree : kSupport;
  pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZRGB, pcl::Normal, pcl::Label> planes;
  planes.setMinInliers(static_cast<unsigned>(std::max(3, config.support_min_pixels / area)));
  planes.setAngularThreshold(config.support_angular_deg * M_PI / 180.0);
  planes.setDistanceThreshold(config.support_distance);
  planes.setMaximumCurvature(config.support_max_curvature);
  planes.setInputNormals(normals);
  planes.setInputCloud(cloud);
  std::vector<pcl::PlanarRegion<pcl::PointXYZRGB>,
              Eigen::aligned_allocator<pcl::PlanarRegion<pcl::PointXYZRGB>>>
      regions;
  std::vector<pcl::ModelCoefficients> models;
  std::vector<pcl::PointIndices> inliers, label_indices, boundaries;
  auto plane_labels = Labels::Ptr(new Labels);
  planes.segmentAndRefine(regions, models, inliers, plane_labels, label_indices, boundaries);
  for (const auto& plane : inliers)
    for (const auto i : plane.indices) labels[i].label = kSupport;
  if (config.support_margin <= 0.0) return;
  // The object's foot and the plane's ragged edge: within the margin of a plane's model.
  for (const auto& model : models) {
    if (model.values.size() < 4) continue;
    const Eigen::Vector4f plane(model.values[0], model.values[1], model.values[2], model.values[3]);
    const float norm = plane.head<3>().norm();
    if (!(norm > 0.0f)) continue;
    const float margin = static_cast<float>(config.support_margin) * norm;
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      if (labels[i].label != kFree) continue;
      const auto& p = (*cloud)[i];
      if (std::abs(plane.head<3>().dot(p.getVector3fMap()) + plane[3]) < margin)
        labels[i].label = kSupport;
    }
  }
}

// PCL's EuclideanClusterComparator test (both points off the support, closer than the
// distance times z^2), and LCCP's convexity criterion (Stein et al., CVPR 2014): where two
// neighbours' normals differ by more than the concave angle, they join only when the
// surface between them bends convexly, (n1 - n2) . (p1 - p2) > 0 with normals towards the
// camera. An object is convex at its own edges (a box's, a cup's rim) and meets what it
// stands on or leans against in a concave crease, so the crease parts two stacked boxes.
class ConvexEuclideanComparator : public pcl::Comparator<pcl::PointXYZRGB> {
 public:
  ConvexEuclideanComparator(const Labels::ConstPtr& labels, const Normals::ConstPtr& normals,
                            float distance, float concave_deg)
      : labels_(labels),
        normals_(normals),
        distance_(distance),
        cos_concave_(static_cast<float>(std::cos(concave_deg * M_PI / 180.0))) {}

  bool compare(int i, int j) const override {
    if ((*labels_)[i].label != kFree || (*labels_)[j].label != kFree) return false;
    const Eigen::Vector3f p = (*input_)[i].getVector3fMap();
    const Eigen::Vector3f q = (*input_)[j].getVector3fMap();
    if ((p - q).squaredNorm() >= std::pow(distance_ * p.z() * p.z(), 2)) return false;
    const Eigen::Vector3f m = (*normals_)[i].getNormalVector3fMap();
    const Eigen::Vector3f n = (*normals_)[j].getNormalVector3fMap();
    if (!m.allFinite() || !n.allFinite() || m.dot(n) >= cos_concave_) return true;
    return (m - n).dot(p - q) > 0.0f;
  }

 private:
  Labels::ConstPtr labels_;
  Normals::ConstPtr normals_;
  float distance_;
  float cos_concave_;
};

}  // namespace

ObjectSurfaces segmentObjects(const Cloud::ConstPtr& cloud, const Normals::Ptr& normals,
                              const PerceptionConfig& config, const Intrinsics& intrinsics) {
  const ObjectConfig& objects = config.objects;
  const int stride = config.filter.stride;
  const int area = stride * stride;
  ObjectSurfaces out;
  if (!cloud->isOrganized() || cloud->empty()) return out;
  thread_local const Labels::Ptr labels(new Labels);
  labelSupport(cloud, normals, objects, area, *labels);

  // Step 2: connected components of the free points, neighbours closer than the distance.
  pcl::Comparator<pcl::PointXYZRGB>::Ptr comparator;
  if (objects.concave_deg < 180.0) {
    comparator = std::make_shared<ConvexEuclideanComparator>(
        labels, normals, static_cast<float>(objects.cluster_distance),
        static_cast<float>(objects.concave_deg));
  } else {
    using Euclidean = pcl::EuclideanClusterComparator<pcl::PointXYZRGB, pcl::Label>;
    auto euclidean = std::make_shared<Euclidean>();
    euclidean->setLabels(labels);
    // PCL compares only the points whose label is in this set (its "exclude" set includes).
    euclidean->setExcludeLabels(
        std::make_shared<const Euclidean::ExcludeLabelSet>(Euclidean::ExcludeLabelSet{kFree}));
    euclidean->setDistanceThreshold(static_cast<float>(objects.cluster_distance), true);
    comparator = euclidean;
  }
  comparator->setInputCloud(cloud);
  pcl::OrganizedConnectedComponentSegmentation<pcl::PointXYZRGB, pcl::Label> components(comparator);
  components.setInputCloud(cloud);
  Labels component_labels;
  std::vector<pcl::PointIndices> clusters;
  components.segment(component_labels, clusters);
  const std::size_t min_object = std::max(1, objects.min_object_pixels / area);
  std::vector<int> object_of(cloud->size(), -1);
  std::vector<pcl::PointIndices> whole;
  for (auto& cluster : clusters) {
    if (cluster.indices.size() < min_object) continue;
    if (labels->at(cluster.indices.front()).label != kFree) continue;  // the support's
    for (const auto i : cluster.indices) object_of[i] = static_cast<int>(whole.size());
    whole.push_back(std::move(cluster));
  }
  out.object_count = static_cast<int>(whole.size());
  if (!objects.object_surfaces) {
    for (int k = 0; k < out.object_count; ++k) out.objects.push_back(k);
    out.surfaces = std::move(whole);
    return out;
  }

  // Step 3: region growing on the objects' points alone, each region cut by object.
  thread_local const Cloud::Ptr masked(new Cloud);
  *masked = *cloud;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < masked->size(); ++i)
    if (object_of[i] < 0) (*masked)[i].x = (*masked)[i].y = (*masked)[i].z = nan;
  const auto regions = segmentSurfaces(masked, normals, config.segmentation, stride, intrinsics);
  const std::size_t min_surface = std::max(1, config.segmentation.min_cluster_pixels / area);
  std::vector<bool> in_surface(cloud->size(), false);
  std::vector<pcl::PointIndices> parts(whole.size());
  for (const auto& region : regions) {
    for (auto& part : parts) part.indices.clear();
    for (const auto i : region.indices) parts[object_of[i]].indices.push_back(i);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      if (parts[k].indices.size() < min_surface) continue;
      for (const auto i : parts[k].indices) in_surface[i] = true;
      out.surfaces.push_back(parts[k]);
      out.objects.push_back(static_cast<int>(k));
    }
  }
  // What no surface took (edges, small facets) stays with its object as one more surface,
  // or as the object's only one: the objects' surfaces together cover each object.
  for (std::size_t k = 0; k < whole.size(); ++k) {
    pcl::PointIndices rest;
    for (const auto i : whole[k].indices)
      if (!in_surface[i]) rest.indices.push_back(i);
    if (rest.indices.size() < min_surface && rest.indices.size() < whole[k].indices.size())
      continue;
    out.surfaces.push_back(std::move(rest));
    out.objects.push_back(static_cast<int>(k));
  }
  return out;
}

}  // namespace rs_symbol_grounding
