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

// A cell's colour for the colour test: its chromaticity (r, g of R / (R + G + B), ...),
// which shading and the light's strength do not change, and its intensity (R + G + B) / 3.
struct Chroma {
  float r = 0.0f, g = 0.0f, intensity = 0.0f;
};

Chroma chromaOf(const pcl::PointXYZRGB& p) {
  const float sum = static_cast<float>(p.r) + static_cast<float>(p.g) + static_cast<float>(p.b);
  if (!(sum > 0.0f)) return {1.0f / 3.0f, 1.0f / 3.0f, 0.0f};
  return {p.r / sum, p.g / sum, sum / 3.0f};
}

void chromaticities(const Cloud& cloud, std::vector<Chroma>& out) {
  out.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) out[i] = chromaOf(cloud[i]);
}

// PCL's EuclideanClusterComparator test (both points off the support, closer than the
// distance times z^2), and LCCP's convexity criterion (Stein et al., CVPR 2014): where two
// neighbours' normals differ by more than the concave angle, they join only when the
// surface between them bends convexly, (n1 - n2) . (p1 - p2) > 0 with normals towards the
// camera. An object is convex at its own edges (a box's, a cup's rim) and meets what it
// stands on or leans against in a concave crease, so the crease parts two stacked boxes.
// With a colour test (chroma > 0), neighbours both brighter than the least intensity whose
// chromaticities differ by more than chroma stay apart too: objects that touch along a flat
// contact, where neither distance nor crease parts them, mostly differ in colour.
class ConvexEuclideanComparator : public pcl::Comparator<pcl::PointXYZRGB> {
 public:
  ConvexEuclideanComparator(const Labels::ConstPtr& labels, const Normals::ConstPtr& normals,
                            const ObjectConfig& config, const std::vector<Chroma>* chroma)
      : labels_(labels),
        normals_(normals),
        chroma_(chroma),
        distance_(static_cast<float>(config.cluster_distance)),
        cos_concave_(static_cast<float>(std::cos(config.concave_deg * M_PI / 180.0))),
        chroma_squared_(static_cast<float>(config.colour_chroma * config.colour_chroma)),
        min_intensity_(static_cast<float>(config.colour_min_intensity)) {}

  bool compare(int i, int j) const override {
    if ((*labels_)[i].label != kFree || (*labels_)[j].label != kFree) return false;
    const Eigen::Vector3f p = (*input_)[i].getVector3fMap();
    const Eigen::Vector3f q = (*input_)[j].getVector3fMap();
    if ((p - q).squaredNorm() >= std::pow(distance_ * p.z() * p.z(), 2)) return false;
    if (chroma_ != nullptr && differentColour((*chroma_)[i], (*chroma_)[j])) return false;
    const Eigen::Vector3f m = (*normals_)[i].getNormalVector3fMap();
    const Eigen::Vector3f n = (*normals_)[j].getNormalVector3fMap();
    if (!m.allFinite() || !n.allFinite() || m.dot(n) >= cos_concave_) return true;
    return (m - n).dot(p - q) > 0.0f;
  }

 private:
  bool differentColour(const Chroma& a, const Chroma& b) const {
    if (a.intensity < min_intensity_ || b.intensity < min_intensity_) return false;
    const float dr = a.r - b.r, dg = a.g - b.g;
    return dr * dr + dg * dg > chroma_squared_;
  }

  Labels::ConstPtr labels_;
  Normals::ConstPtr normals_;
  const std::vector<Chroma>* chroma_;
  float distance_;
  float cos_concave_;
  float chroma_squared_;
  float min_intensity_;
};

// Step 4, LCCP's criterion between surfaces rather than neighbouring cells (Stein et al.
// judge supervoxels): inside each object, two adjacent surfaces stay together when their
// mean normals differ by less than surface_concave_deg or meet convexly, (n1 - n2) .
// (c1 - c2) > 0 of their normals and centroids, and (with surface_chroma > 0) their mean
// chromaticities differ by at most surface_chroma. A few neighbouring cells that passed the
// cell test join two objects into one component; the surfaces' means do not leak. The
// objects are the groups of surfaces so joined; the points no surface took go to the
// surface nearest on the grid within their object (breadth first), and so to its group.
class SurfaceGroups {
 public:
  SurfaceGroups(const Cloud& cloud, const Normals& normals, const ObjectConfig& config)
      : cloud_(cloud),
        normals_(normals),
        cos_concave_(static_cast<float>(std::cos(config.surface_concave_deg * M_PI / 180.0))),
        chroma_(static_cast<float>(config.surface_chroma)) {}

  // grown: the region surfaces (each inside one object), moved into out; object_of: the
  // object of every point (-1 none). out gets the surfaces, each with its new object, and
  // after them, per new object, its points no surface took (when min_surface or more, or
  // when they are all it has).
  void regroup(std::vector<pcl::PointIndices>& grown, const std::vector<int>& object_of,
               int object_count, std::size_t min_surface, ObjectSurfaces& out) {
    const std::size_t n = grown.size();
    surface_of_.assign(cloud_.size(), -1);
    for (std::size_t s = 0; s < n; ++s)
      for (const auto i : grown[s].indices) surface_of_[i] = static_cast<int>(s);
    fill(object_of);
    means(grown);
    parent_.resize(n);
    for (std::size_t s = 0; s < n; ++s) parent_[s] = static_cast<int>(s);
    const int width = static_cast<int>(cloud_.width);
    for (std::size_t i = 0; i < cloud_.size(); ++i) {
      const int a = surface_of_[i];
      if (a < 0) continue;
      const bool right = (static_cast<int>(i) + 1) % width != 0;
      for (const std::size_t j : {i + 1, i + width}) {
        if (j >= cloud_.size() || (j == i + 1 && !right)) continue;
        const int b = surface_of_[j];
        if (b < 0 || b == a || object_of[i] != object_of[j]) continue;
        if (find(a) != find(b) && together(a, b)) parent_[find(a)] = find(b);
      }
    }
    // The groups in the order of their first surface; an object's points that no surface
    // reached (an object without region surfaces) are a group of their own.
    std::vector<int> group_of_root(n, -1), unreached(object_count, -1);
    std::vector<int> group(n);
    int groups = 0;
    for (std::size_t s = 0; s < n; ++s) {
      int& g = group_of_root[find(static_cast<int>(s))];
      if (g < 0) g = groups++;
      group[s] = g;
    }
    for (std::size_t s = 0; s < n; ++s) {
      out.surfaces.push_back(std::move(grown[s]));
      out.objects.push_back(group[s]);
    }
    std::vector<std::size_t> surfaces_of_group(groups, 0);
    for (std::size_t s = 0; s < n; ++s) ++surfaces_of_group[group[s]];
    std::vector<pcl::PointIndices> left;
    std::vector<int> left_group;
    std::vector<int> slot;  // group -> its entry in left
    for (std::size_t i = 0; i < cloud_.size(); ++i) {
      if (object_of[i] < 0 || taken_[i]) continue;
      int g;
      if (surface_of_[i] >= 0) {
        g = group[surface_of_[i]];
      } else {
        int& u = unreached[object_of[i]];
        if (u < 0) u = groups++;
        g = u;
      }
      if (static_cast<std::size_t>(g) >= slot.size()) slot.resize(g + 1, -1);
      if (slot[g] < 0) {
        slot[g] = static_cast<int>(left.size());
        left.emplace_back();
        left_group.push_back(g);
      }
      left[slot[g]].indices.push_back(static_cast<int>(i));
    }
    surfaces_of_group.resize(groups, 0);
    for (std::size_t k = 0; k < left.size(); ++k) {
      const int g = left_group[k];
      if (left[k].indices.size() < min_surface && surfaces_of_group[g] > 0) continue;
      out.surfaces.push_back(std::move(left[k]));
      out.objects.push_back(g);
    }
    out.object_count = groups;
  }

 private:
  // Every object's point no surface took joins the nearest surface of its object on the grid.
  void fill(const std::vector<int>& object_of) {
    taken_.assign(cloud_.size(), false);
    queue_.clear();
    for (std::size_t i = 0; i < cloud_.size(); ++i)
      if (surface_of_[i] >= 0) {
        taken_[i] = true;
        queue_.push_back(static_cast<int>(i));
      }
    const int width = static_cast<int>(cloud_.width);
    const int size = static_cast<int>(cloud_.size());
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const int i = queue_[head];
      const int x = i % width;
      for (const int j : {x > 0 ? i - 1 : -1, x + 1 < width ? i + 1 : -1, i - width, i + width}) {
        if (j < 0 || j >= size || surface_of_[j] >= 0 || object_of[j] != object_of[i]) continue;
        surface_of_[j] = surface_of_[i];
        queue_.push_back(j);
      }
    }
  }

  void means(const std::vector<pcl::PointIndices>& grown) {
    normal_.assign(grown.size(), Eigen::Vector3f::Zero());
    centroid_.assign(grown.size(), Eigen::Vector3f::Zero());
    chroma_mean_.assign(grown.size(), Eigen::Vector2f::Zero());
    for (std::size_t s = 0; s < grown.size(); ++s) {
      for (const auto i : grown[s].indices) {
        const auto& p = cloud_[i];
        const Eigen::Vector3f m = normals_[i].getNormalVector3fMap();
        if (m.allFinite()) normal_[s] += m;
        centroid_[s] += p.getVector3fMap();
        const Chroma c = chromaOf(p);
        chroma_mean_[s] += Eigen::Vector2f(c.r, c.g);
      }
      const float count = static_cast<float>(std::max<std::size_t>(1, grown[s].indices.size()));
      if (normal_[s].norm() > 0.0f) normal_[s].normalize();
      centroid_[s] /= count;
      chroma_mean_[s] /= count;
    }
  }

  bool together(int a, int b) const {
    if (chroma_ > 0.0f && (chroma_mean_[a] - chroma_mean_[b]).norm() > chroma_) return false;
    if (normal_[a].dot(normal_[b]) >= cos_concave_) return true;
    return (normal_[a] - normal_[b]).dot(centroid_[a] - centroid_[b]) > 0.0f;
  }

  int find(int s) {
    while (parent_[s] != s) s = parent_[s] = parent_[parent_[s]];
    return s;
  }

  const Cloud& cloud_;
  const Normals& normals_;
  float cos_concave_;
  float chroma_;
  std::vector<int> surface_of_, queue_, parent_;
  std::vector<bool> taken_;
  std::vector<Eigen::Vector3f> normal_, centroid_;
  std::vector<Eigen::Vector2f> chroma_mean_;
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
  thread_local std::vector<Chroma> chroma;
  if (objects.colour_chroma > 0.0) chromaticities(*cloud, chroma);
  if (objects.concave_deg < 180.0 || objects.colour_chroma > 0.0) {
    comparator = std::make_shared<ConvexEuclideanComparator>(
        labels, normals, objects, objects.colour_chroma > 0.0 ? &chroma : nullptr);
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
  if (objects.surface_concave_deg < 180.0 || objects.surface_chroma > 0.0) {
    std::vector<pcl::PointIndices> grown = std::move(out.surfaces);
    out = ObjectSurfaces{};
    SurfaceGroups(*cloud, *normals, objects)
        .regroup(grown, object_of, static_cast<int>(whole.size()), min_surface, out);
    return out;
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
