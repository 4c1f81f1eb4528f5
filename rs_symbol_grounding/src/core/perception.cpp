#include "rs_symbol_grounding/perception.hpp"

#include <pcl/console/print.h>

#include <chrono>

#include "rs_symbol_grounding/object_stage.hpp"
#include "rs_symbol_grounding/segmentation.hpp"
#include "rs_symbol_grounding/validation.hpp"

namespace rs_symbol_grounding {

namespace {

// The centroid (3 values) from the optical into the reference frame.
void toReference(const CameraPose& pose, float* centroid) {
  Eigen::Map<Eigen::Vector3f> point(centroid);
  const Eigen::Vector4d optical(point.x(), point.y(), point.z(), 1.0);
  point = (pose.matrix * optical).head<3>().cast<float>();
}

// Milliseconds since `start`, and `start` moved to now.
double lap(std::chrono::steady_clock::time_point& start) {
  const auto now = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - start).count();
  start = now;
  return ms;
}

}  // namespace

std::vector<Surface> perceiveSurfaces(const ImageView<float>& depth,
                                      const ImageView<std::uint8_t>& rgb,
                                      const Intrinsics& intrinsics, const PerceptionConfig& config,
                                      const CameraPose& camera_pose, StageTimes* times) {
  StageTimes unused;
  StageTimes& t = times != nullptr ? *times : unused;
  auto clock = std::chrono::steady_clock::now();
  // Bad settings, intrinsics or pose are refused before any stage runs (validation.hpp).
  checkConfig(config);
  checkIntrinsics(intrinsics);
  checkCameraPose(camera_pose);
  // 7.4: the cloud of the overlapping colour and depth frames, through the pre-filter.
  const int stride = config.filter.stride;
  // The cloud and its normals keep their memory from frame to frame (one pair per thread).
  thread_local const Cloud::Ptr cloud(new Cloud);
  thread_local const Normals::Ptr normals(new Normals);
  cloudFromRgbd(depth, rgb, intrinsics, config.filter, camera_pose, *cloud);
  checkFrameSize(depth.height, depth.width, config.filter, config.segmentation);
  t.conversion = lap(clock);
  estimateNormals(cloud, config.segmentation, stride, *normals);
  t.normals = lap(clock);
  // 7.4.1: surfaces by region growing; 7.4.2: one feature vector each.
  // On real depth the object stage instead (object_stage.hpp): supports, objects, surfaces.
  ObjectSurfaces found;
  if (config.objects.stage == SurfaceStage::kObjects)
    found = segmentObjects(cloud, normals, config, intrinsics);
  else
    found.surfaces = segmentSurfaces(cloud, normals, config.segmentation, stride, intrinsics);
  const auto& regions = found.surfaces;
  t.region_growing = lap(clock);
  std::vector<Surface> surfaces;
  surfaces.reserve(regions.size());
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const auto& region = regions[r];
    if (region.indices.size() < 4) continue;
    Surface surface;
    if (!found.objects.empty()) surface.object = found.objects[r];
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
  t.features = lap(clock);
  return surfaces;
}

}  // namespace rs_symbol_grounding

namespace rs_symbol_grounding {

void setPclMessages(bool on) {
  pcl::console::setVerbosityLevel(on ? pcl::console::L_WARN : pcl::console::L_ALWAYS);
}

}  // namespace rs_symbol_grounding
