#include "rs_symbol_grounding/perception.hpp"

#include <pcl/console/print.h>

#include "rs_symbol_grounding/segmentation.hpp"

namespace rs_symbol_grounding {

namespace {

// The centroid (3 values) from the optical into the reference frame.
void toReference(const CameraPose& pose, float* centroid) {
  const auto& m = pose.matrix;
  const double x = centroid[0], y = centroid[1], z = centroid[2];
  for (int r = 0; r < 3; ++r)
    centroid[r] = static_cast<float>(m[r][0] * x + m[r][1] * y + m[r][2] * z + m[r][3]);
}

}  // namespace

std::vector<Surface> perceiveSurfaces(const ImageView<float>& depth,
                                      const ImageView<std::uint8_t>& rgb,
                                      const Intrinsics& intrinsics, const PerceptionConfig& config,
                                      const CameraPose& camera_pose) {
  // 7.4: the cloud of the overlapping colour and depth frames, through the pre-filter.
  const int stride = config.filter.stride;
  const Cloud::Ptr cloud = cloudFromRgbd(depth, rgb, intrinsics, config.filter, camera_pose);
  const Normals::Ptr normals = estimateNormals(cloud, config.segmentation, stride);
  // 7.4.1: surfaces by region growing; 7.4.2: one feature vector each.
  const auto regions = segmentSurfaces(cloud, normals, config.segmentation, stride);
  std::vector<Surface> surfaces;
  surfaces.reserve(regions.size());
  for (const auto& region : regions) {
    if (region.indices.size() < 4) continue;
    Surface surface;
    surface.features = surfaceFeatures(cloud, normals, region, config.features);
    toReference(camera_pose, &surface.features[kCentroidIndex]);
    surface.pixels.reserve(region.indices.size());
    for (const auto i : region.indices) {
      const int row = static_cast<int>(i) / static_cast<int>(cloud->width);
      const int col = static_cast<int>(i) % static_cast<int>(cloud->width);
      surface.pixels.push_back(row * stride * depth.width + col * stride);
    }
    surfaces.push_back(std::move(surface));
  }
  return surfaces;
}

}  // namespace rs_symbol_grounding

namespace rs_symbol_grounding {

void setPclMessages(bool on) {
  pcl::console::setVerbosityLevel(on ? pcl::console::L_WARN : pcl::console::L_ALWAYS);
}

}  // namespace rs_symbol_grounding
