// The one pybind11 file: binds the core for rs_symbol_grounding.perception and nothing else.
// numpy arrays become ImageViews here and feature arrays on the way back; std::invalid_argument
// from the core reaches Python as ValueError (pybind11's standard translation), a frame too
// small for the normals' window as its subclass _FrameTooSmallError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "rs_symbol_grounding/labelled_pcd.hpp"
#include "rs_symbol_grounding/perception.hpp"
#include "rs_symbol_grounding/validation.hpp"

namespace py = pybind11;
namespace sg = rs_symbol_grounding;
using py::arg;

namespace {

using DepthArray = py::array_t<float, py::array::c_style>;
using ColourArray = py::array_t<std::uint8_t, py::array::c_style>;

sg::ImageView<float> depthView(const DepthArray& depth) {
  const auto h = depth.ndim() > 0 ? depth.shape(0) : 0;
  const auto w = depth.ndim() > 1 ? depth.shape(1) : 0;
  const int channels = depth.ndim() == 2 ? 1 : (depth.ndim() == 3 ? depth.shape(2) : 0);
  return {depth.data(), static_cast<int>(h), static_cast<int>(w), channels};
}

sg::ImageView<std::uint8_t> colourView(const ColourArray& rgb) {
  const auto h = rgb.ndim() > 0 ? rgb.shape(0) : 0;
  const auto w = rgb.ndim() > 1 ? rgb.shape(1) : 0;
  const int channels = rgb.ndim() == 3 ? rgb.shape(2) : 1;
  return {rgb.data(), static_cast<int>(h), static_cast<int>(w), channels};
}

using PoseArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

sg::CameraPose cameraPose(const PoseArray& matrix) {
  if (matrix.ndim() != 2 || matrix.shape(0) != 4 || matrix.shape(1) != 4)
    throw std::invalid_argument("camera_pose must be a 4 x 4 transform");
  sg::CameraPose pose;
  const auto m = matrix.unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) pose.matrix(r, c) = m(r, c);
  return pose;
}

PoseArray poseArray(const sg::CameraPose& pose) {
  PoseArray matrix({4, 4});
  auto m = matrix.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = pose.matrix(r, c);
  return matrix;
}

py::tuple perceive(const DepthArray& depth, const ColourArray& rgb,
                   const sg::Intrinsics& intrinsics, const sg::PerceptionConfig& config,
                   const PoseArray& camera_pose, sg::StageTimes* times = nullptr,
                   bool with_objects = false) {
  const sg::CameraPose pose = cameraPose(camera_pose);
  std::vector<sg::Surface> surfaces;
  {
    py::gil_scoped_release release;
    surfaces =
        sg::perceiveSurfaces(depthView(depth), colourView(rgb), intrinsics, config, pose, times);
  }
  const auto n = static_cast<py::ssize_t>(surfaces.size());
  py::array_t<float> features({n, static_cast<py::ssize_t>(sg::kFeatureCount)});
  auto out = features.mutable_unchecked<2>();
  py::list pixels;
  py::array_t<int> objects(n);
  auto object = objects.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    for (int k = 0; k < sg::kFeatureCount; ++k) out(i, k) = surfaces[i].features[k];
    pixels.append(py::array_t<int>(surfaces[i].pixels.size(), surfaces[i].pixels.data()));
    object(i) = surfaces[i].object;
  }
  if (with_objects) return py::make_tuple(features, pixels, objects);
  return py::make_tuple(features, pixels);
}

py::tuple perceiveTimed(const DepthArray& depth, const ColourArray& rgb,
                        const sg::Intrinsics& intrinsics, const sg::PerceptionConfig& config,
                        const PoseArray& camera_pose) {
  sg::StageTimes times;
  const py::tuple result = perceive(depth, rgb, intrinsics, config, camera_pose, &times);
  py::dict ms;
  ms["conversion"] = times.conversion;
  ms["normals"] = times.normals;
  ms["region_growing"] = times.region_growing;
  ms["features"] = times.features;
  return py::make_tuple(result[0], result[1], ms);
}

py::dict stageTimes(const sg::StageTimes& times) {
  py::dict ms;
  ms["conversion"] = times.conversion;
  ms["normals"] = times.normals;
  ms["region_growing"] = times.region_growing;
  ms["features"] = times.features;
  return ms;
}

py::tuple perceiveObjects(const DepthArray& depth, const ColourArray& rgb,
                          const sg::Intrinsics& intrinsics, const sg::PerceptionConfig& config,
                          const PoseArray& camera_pose) {
  sg::StageTimes times;
  const py::tuple result = perceive(depth, rgb, intrinsics, config, camera_pose, &times, true);
  return py::make_tuple(result[0], result[1], result[2], stageTimes(times));
}

py::tuple loadLabelledPcd(const std::string& path) {
  const auto cloud = sg::loadLabelledPcd(path);
  const auto h = static_cast<py::ssize_t>(cloud->height);
  const auto w = static_cast<py::ssize_t>(cloud->width);
  py::array_t<float> xyz({h, w, static_cast<py::ssize_t>(3)});
  py::array_t<std::uint8_t> rgb({h, w, static_cast<py::ssize_t>(3)});
  py::array_t<std::uint32_t> labels({h, w});
  auto p = xyz.mutable_unchecked<3>();
  auto c = rgb.mutable_unchecked<3>();
  auto l = labels.mutable_unchecked<2>();
  for (py::ssize_t r = 0; r < h; ++r) {
    for (py::ssize_t col = 0; col < w; ++col) {
      const auto& point = (*cloud)[static_cast<std::size_t>(r * w + col)];
      p(r, col, 0) = point.x;
      p(r, col, 1) = point.y;
      p(r, col, 2) = point.z;
      c(r, col, 0) = point.r;
      c(r, col, 1) = point.g;
      c(r, col, 2) = point.b;
      l(r, col) = point.label;
    }
  }
  return py::make_tuple(xyz, rgb, labels);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "Bindings of the rs_symbol_grounding_core library; use rs_symbol_grounding.perception.";
  m.attr("_FEATURE_COUNT") = sg::kFeatureCount;
  py::register_exception<sg::FrameTooSmall>(m, "_FrameTooSmallError", PyExc_ValueError);

  py::class_<sg::Intrinsics>(m, "_Intrinsics")
      .def(py::init<>())
      .def_readwrite("fx", &sg::Intrinsics::fx)
      .def_readwrite("fy", &sg::Intrinsics::fy)
      .def_readwrite("cx", &sg::Intrinsics::cx)
      .def_readwrite("cy", &sg::Intrinsics::cy);

  py::class_<sg::FilterConfig>(m, "_FilterConfig")
      .def(py::init<>())
      .def_readwrite("stride", &sg::FilterConfig::stride)
      .def_readwrite("min_depth", &sg::FilterConfig::min_depth)
      .def_readwrite("max_depth", &sg::FilterConfig::max_depth)
      .def_readwrite("max_forward", &sg::FilterConfig::max_forward)
      .def_readwrite("camera_height", &sg::FilterConfig::camera_height)
      .def_readwrite("camera_pitch_deg", &sg::FilterConfig::camera_pitch_deg)
      .def_readwrite("floor_tolerance", &sg::FilterConfig::floor_tolerance);

  py::enum_<sg::NeighbourSearch>(m, "_NeighbourSearch")
      .value("WINDOW", sg::NeighbourSearch::kWindow)
      .value("ORGANISED", sg::NeighbourSearch::kOrganised)
      .value("KD_TREE", sg::NeighbourSearch::kKdTree);

  using Seg = sg::SegmentationConfig;
  py::class_<Seg>(m, "_SegmentationConfig")
      .def(py::init<>())
      .def_readwrite("search", &Seg::search)
      .def_readwrite("window", &Seg::window)
      .def_readwrite("smoothness_threshold_deg", &Seg::smoothness_threshold_deg)
      .def_readwrite("curvature_threshold", &Seg::curvature_threshold)
      .def_readwrite("neighbours", &Seg::neighbours)
      .def_readwrite("min_cluster_pixels", &Seg::min_cluster_pixels)
      .def_readwrite("max_cluster_pixels", &Seg::max_cluster_pixels)
      .def_readwrite("normal_max_depth_change", &Seg::normal_max_depth_change)
      .def_readwrite("normal_smoothing", &Seg::normal_smoothing);

  using Feat = sg::FeatureConfig;
  py::class_<Feat>(m, "_FeatureConfig")
      .def(py::init<>())
      .def_readwrite("plane_threshold", &Feat::plane_threshold)
      .def_readwrite("cylinder_threshold", &Feat::cylinder_threshold)
      .def_readwrite("sphere_threshold", &Feat::sphere_threshold)
      .def_readwrite("line_threshold", &Feat::line_threshold)
      .def_readwrite("max_iterations", &Feat::max_iterations)
      .def_readwrite("max_model_points", &Feat::max_model_points)
      .def_readwrite("min_radius", &Feat::min_radius)
      .def_readwrite("max_radius", &Feat::max_radius);

  py::enum_<sg::SurfaceStage>(m, "_SurfaceStage")
      .value("REGIONS", sg::SurfaceStage::kRegions)
      .value("OBJECTS", sg::SurfaceStage::kObjects);

  using Obj = sg::ObjectConfig;
  py::class_<Obj>(m, "_ObjectConfig")
      .def(py::init<>())
      .def_readwrite("stage", &Obj::stage)
      .def_readwrite("support_min_pixels", &Obj::support_min_pixels)
      .def_readwrite("support_angular_deg", &Obj::support_angular_deg)
      .def_readwrite("support_distance", &Obj::support_distance)
      .def_readwrite("support_max_curvature", &Obj::support_max_curvature)
      .def_readwrite("support_margin", &Obj::support_margin)
      .def_readwrite("cluster_distance", &Obj::cluster_distance)
      .def_readwrite("concave_deg", &Obj::concave_deg)
      .def_readwrite("colour_chroma", &Obj::colour_chroma)
      .def_readwrite("colour_min_intensity", &Obj::colour_min_intensity)
      .def_readwrite("surface_concave_deg", &Obj::surface_concave_deg)
      .def_readwrite("surface_chroma", &Obj::surface_chroma)
      .def_readwrite("min_object_pixels", &Obj::min_object_pixels)
      .def_readwrite("object_surfaces", &Obj::object_surfaces);

  py::class_<sg::PerceptionConfig>(m, "_PerceptionConfig")
      .def(py::init<>())
      .def_readwrite("filter", &sg::PerceptionConfig::filter)
      .def_readwrite("segmentation", &sg::PerceptionConfig::segmentation)
      .def_readwrite("features", &sg::PerceptionConfig::features)
      .def_readwrite("objects", &sg::PerceptionConfig::objects);

  m.def("_set_pcl_messages", &sg::setPclMessages, arg("on"),
        "PCL's console messages on or off (off: MLESAC's degenerate samples are expected).");
  m.def(
      "_nominal_camera_pose",
      [](const sg::FilterConfig& filter) { return poseArray(sg::nominalCameraPose(filter)); },
      arg("filter"), "The optical frame's 4 x 4 pose in the floor frame of the mounting.");
  m.def("_perceive_timed", &perceiveTimed, arg("depth"), arg("rgb"), arg("intrinsics"),
        arg("config"), arg("camera_pose"),
        "_perceive, and the milliseconds of its stages: (features, pixels, {stage: ms}).");
  m.def("_perceive_objects", &perceiveObjects, arg("depth"), arg("rgb"), arg("intrinsics"),
        arg("config"), arg("camera_pose"),
        "_perceive_timed with each surface's object (-1 without the object stage):\n"
        "(features, pixels, objects int32 n, {stage: ms}).");
  m.def("_load_labelled_pcd", &loadLabelledPcd, arg("path"),
        "An organised labelled PCD file: (xyz float32 H x W x 3, rgb uint8 H x W x 3,\n"
        "labels uint32 H x W); ValueError naming the file when it cannot be read.");
  m.def(
      "_perceive",
      [](const DepthArray& depth, const ColourArray& rgb, const sg::Intrinsics& intrinsics,
         const sg::PerceptionConfig& config, const PoseArray& camera_pose) {
        return perceive(depth, rgb, intrinsics, config, camera_pose);
      },
      arg("depth"), arg("rgb"), arg("intrinsics"), arg("config"), arg("camera_pose"),
      "Surfaces of one RGBD frame: (features float32 n x 28, [full-image pixel indices]),\n"
      "centroids in the reference frame of camera_pose (the optical frame in it, 4 x 4).");
}
