#include "rs_symbol_grounding/validation.hpp"

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace rs_symbol_grounding {

namespace {

// The widest window of grid cells region growing is given: beyond it the padded grid's
// size overflows long before a robot could wait for it.
constexpr int kMaxWindow = 255;
// The most MLESAC iterations a model fit is given: each costs a pass over up to
// max_model_points points, and a surface's four fits at this limit already take seconds.
constexpr int kMaxIterations = 100000;

std::string text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void require(bool ok, const std::string& field, const std::string& what, double value) {
  if (!ok) throw std::invalid_argument("'" + field + "' must be " + what + ", got " + text(value));
}

void positive(double value, const std::string& field) {
  require(value > 0.0 && std::isfinite(value), field, "finite and greater than 0", value);
}

void finite(double value, const std::string& field) {
  require(std::isfinite(value), field, "finite", value);
}

// The border of the integral-image normals in grid cells: PCL's int(normal_smoothing_size)
// of estimateNormals' setting, held below what no frame reaches.
int normalBorder(const SegmentationConfig& segmentation, int stride) {
  const float size = std::max(2.0f, static_cast<float>(segmentation.normal_smoothing / stride));
  return static_cast<int>(std::min(size, 1e6f));
}

}  // namespace

void checkFilter(const FilterConfig& f) {
  require(f.stride >= 1, "filter.stride", "at least 1", f.stride);
  require(f.min_depth >= 0.0 && std::isfinite(f.min_depth), "filter.min_depth",
          "finite and at least 0", f.min_depth);
  require(f.max_depth > f.min_depth, "filter.max_depth",
          "greater than 'filter.min_depth' (" + text(f.min_depth) + ")", f.max_depth);
  require(f.max_forward > 0.0, "filter.max_forward", "greater than 0", f.max_forward);
  finite(f.camera_height, "filter.camera_height");
  finite(f.camera_pitch_deg, "filter.camera_pitch_deg");
  require(!std::isnan(f.floor_tolerance), "filter.floor_tolerance", "a number", f.floor_tolerance);
}

void checkSegmentation(const SegmentationConfig& s) {
  require(s.window >= 3 && s.window <= kMaxWindow && s.window % 2 == 1, "segmentation.window",
          "odd, within 3.." + std::to_string(kMaxWindow), s.window);
  positive(s.smoothness_threshold_deg, "segmentation.smoothness_threshold_deg");
  require(s.curvature_threshold > 0.0, "segmentation.curvature_threshold", "greater than 0",
          s.curvature_threshold);
  require(s.neighbours >= 1, "segmentation.neighbours", "at least 1", s.neighbours);
  require(s.min_cluster_pixels >= 1, "segmentation.min_cluster_pixels", "at least 1",
          s.min_cluster_pixels);
  require(
      s.max_cluster_pixels >= s.min_cluster_pixels, "segmentation.max_cluster_pixels",
      "at least 'segmentation.min_cluster_pixels' (" + std::to_string(s.min_cluster_pixels) + ")",
      s.max_cluster_pixels);
  positive(s.normal_max_depth_change, "segmentation.normal_max_depth_change");
  positive(s.normal_smoothing, "segmentation.normal_smoothing");
}

void checkFeatures(const FeatureConfig& t) {
  positive(t.plane_threshold, "features.plane_threshold");
  positive(t.cylinder_threshold, "features.cylinder_threshold");
  positive(t.sphere_threshold, "features.sphere_threshold");
  positive(t.line_threshold, "features.line_threshold");
  require(t.max_iterations >= 1 && t.max_iterations <= kMaxIterations, "features.max_iterations",
          "within 1.." + std::to_string(kMaxIterations), t.max_iterations);
  require(t.max_model_points >= 3, "features.max_model_points", "at least 3", t.max_model_points);
  positive(t.min_radius, "features.min_radius");
  require(t.max_radius >= t.min_radius && std::isfinite(t.max_radius), "features.max_radius",
          "finite and at least 'features.min_radius' (" + text(t.min_radius) + ")", t.max_radius);
}

void checkObjects(const ObjectConfig& o) {
  require(o.stage == SurfaceStage::kRegions || o.stage == SurfaceStage::kObjects, "objects.stage",
          "regions or objects", static_cast<double>(static_cast<int>(o.stage)));
  require(o.support_min_pixels >= 3, "objects.support_min_pixels", "at least 3",
          o.support_min_pixels);
  positive(o.support_angular_deg, "objects.support_angular_deg");
  positive(o.support_distance, "objects.support_distance");
  positive(o.support_max_curvature, "objects.support_max_curvature");
  require(o.support_margin >= 0.0 && std::isfinite(o.support_margin), "objects.support_margin",
          "finite and at least 0", o.support_margin);
  positive(o.cluster_distance, "objects.cluster_distance");
  require(o.concave_deg > 0.0 && o.concave_deg <= 180.0, "objects.concave_deg",
          "greater than 0 and at most 180", o.concave_deg);
  require(o.colour_chroma >= 0.0 && std::isfinite(o.colour_chroma), "objects.colour_chroma",
          "finite and at least 0", o.colour_chroma);
  require(o.colour_min_intensity >= 0.0 && o.colour_min_intensity <= 255.0,
          "objects.colour_min_intensity", "from 0 to 255", o.colour_min_intensity);
  require(o.surface_concave_deg > 0.0 && o.surface_concave_deg <= 180.0,
          "objects.surface_concave_deg", "greater than 0 and at most 180", o.surface_concave_deg);
  require(o.surface_chroma >= 0.0 && std::isfinite(o.surface_chroma), "objects.surface_chroma",
          "finite and at least 0", o.surface_chroma);
  require(o.min_object_pixels >= 1, "objects.min_object_pixels", "at least 1", o.min_object_pixels);
}

void checkConfig(const PerceptionConfig& config) {
  checkFilter(config.filter);
  checkSegmentation(config.segmentation);
  checkFeatures(config.features);
  checkObjects(config.objects);
}

void checkIntrinsics(const Intrinsics& intrinsics) {
  positive(intrinsics.fx, "intrinsics.fx");
  positive(intrinsics.fy, "intrinsics.fy");
  finite(intrinsics.cx, "intrinsics.cx");
  finite(intrinsics.cy, "intrinsics.cy");
}

void checkCameraPose(const CameraPose& pose) {
  if (!pose.matrix.allFinite())
    throw std::invalid_argument("'camera_pose' must hold finite values only");
}

int minimumFrameSide(const FilterConfig& filter, const SegmentationConfig& segmentation) {
  // A grid of 2 border + 1 cells a side, at pixels 0, stride, ...: 2 border stride + 1 pixels.
  const long side = 2L * normalBorder(segmentation, filter.stride) * filter.stride + 1;
  return static_cast<int>(std::min<long>(side, std::numeric_limits<int>::max()));
}

void checkFrameSize(int height, int width, const FilterConfig& filter,
                    const SegmentationConfig& segmentation) {
  const int side = minimumFrameSide(filter, segmentation);
  if (height < side || width < side)
    throw FrameTooSmall("frame of " + std::to_string(height) + "x" + std::to_string(width) +
                        " pixels is smaller than the normals' window: it needs at least " +
                        std::to_string(side) + "x" + std::to_string(side) +
                        " ('segmentation.normal_smoothing' " + text(segmentation.normal_smoothing) +
                        " at 'filter.stride' " + std::to_string(filter.stride) + ")");
}

void checkCloudSize(const Cloud& cloud, const SegmentationConfig& segmentation, int stride) {
  require(stride >= 1, "stride", "at least 1", stride);
  const int side = 2 * normalBorder(segmentation, stride) + 1;
  if (static_cast<int>(cloud.height) < side || static_cast<int>(cloud.width) < side)
    throw FrameTooSmall(
        "organised cloud of " + std::to_string(cloud.height) + "x" + std::to_string(cloud.width) +
        " points is smaller than the normals' window: it needs at least " + std::to_string(side) +
        "x" + std::to_string(side) + " ('segmentation.normal_smoothing' " +
        text(segmentation.normal_smoothing) + " at stride " + std::to_string(stride) + ")");
}

double maximumNormalDepth(const SegmentationConfig& segmentation, int stride) {
  // PCL's window at depth z is int(normal_smoothing_size + z / 10) cells wide (smooth
  // surfaces); it stays within the image while at most 2 border + 1, which holds for
  // z / 10 < border + 1 since normal_smoothing_size < border + 1.
  return 10.0 * (normalBorder(segmentation, stride) + 1);
}

void checkCloudDepth(const Cloud& cloud, const SegmentationConfig& segmentation, int stride) {
  const double limit = maximumNormalDepth(segmentation, stride);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float z = cloud[i].z;
    if (std::isfinite(z) && z >= limit)
      throw std::invalid_argument(
          "point " + std::to_string(i) + " is " + text(z) + " m deep, beyond the " + text(limit) +
          " m the normals' window supports ('segmentation.normal_smoothing' " +
          text(segmentation.normal_smoothing) + " at stride " + std::to_string(stride) +
          "): set 'filter.max_depth' below it");
  }
}

void checkSurface(const Cloud& cloud, const Normals& normals, const pcl::PointIndices& surface) {
  if (normals.size() != cloud.size())
    throw std::invalid_argument("normals are " + std::to_string(normals.size()) +
                                " but the cloud has " + std::to_string(cloud.size()) + " points");
  // PCL's models drop every index of a surface with more indices than the cloud has points.
  if (surface.indices.size() > cloud.size())
    throw std::invalid_argument("surface has " + std::to_string(surface.indices.size()) +
                                " indices but the cloud only " + std::to_string(cloud.size()) +
                                " points");
  for (const auto i : surface.indices) {
    if (i < 0 || static_cast<std::size_t>(i) >= cloud.size())
      throw std::invalid_argument("surface index " + std::to_string(i) +
                                  " is outside the cloud of " + std::to_string(cloud.size()) +
                                  " points");
    if (!pcl::isFinite(cloud[i]))
      throw std::invalid_argument("surface point " + std::to_string(i) + " is not finite");
  }
}

}  // namespace rs_symbol_grounding
