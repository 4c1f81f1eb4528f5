// Settings of the symbol perception core (thesis 7.4), with their defaults.
//
// The thesis names the methods (PCL region growing, MLESAC, 4-bin histograms, PCA) but
// not their parameters; the defaults below are PCL's tutorial values where the thesis
// cites the tutorial (7.4.1, footnote 2) and otherwise chosen for the simulated Kinect
// (sigma = 0.0015 z^2, docs/simulator.md). docs/perception.md lists the reasons.
#pragma once

#include <Eigen/Core>

namespace rs_symbol_grounding {

// Pinhole intrinsics of the depth-registered colour camera (CameraInfo K).
struct Intrinsics {
  double fx = 570.3;
  double fy = 570.3;
  double cx = 319.5;
  double cy = 239.5;
};

// The cheap stage before region growing. It keeps the cloud organised, so that normals
// come from integral images; stride 1 and the full depth range give the plain variant.
// The forward limit and the floor are judged in the reference frame of the camera pose
// (x forward, y left, z up, on the floor); without a pose that frame is the camera's
// nominal mounting below.
struct FilterConfig {
  int stride = 2;          // keep every stride-th row and column
  double min_depth = 0.5;  // metres along the optical axis: the sensor's range
  double max_depth = 4.5;
  double max_forward = 3.5;  // metres ahead in the reference frame: the entrance wall
                             // stands at 3.6 m, concepts end before it
  // The nominal mounting (docs/simulator.md: the top camera 1.19 m above the floor,
  // pitched 10 degrees down), the reference frame when the caller gives no pose.
  double camera_height = 1.19;
  double camera_pitch_deg = 10.0;
  // Floor removal: points less than floor_tolerance above the reference frame's floor
  // (z = 0) are dropped; floor_tolerance <= 0 keeps the floor.
  double floor_tolerance = 0.03;
};

// How region growing finds each point's k nearest neighbours.
enum class NeighbourSearch {
  kWindow,     // the k nearest in 3D among a fixed window of the organised cloud's grid
  kOrganised,  // PCL's OrganizedNeighbor: the exact k nearest, found in the cloud's image
  kKdTree,     // PCL's KdTree (FLANN), the same as kOrganised; also for an unorganised cloud
};

// Region growing (7.4.1). Cluster sizes are in full-resolution pixels: the core
// divides them by stride^2, so that a setting means the same surface at every stride.
struct SegmentationConfig {
  NeighbourSearch search = NeighbourSearch::kWindow;
  int window = 7;  // kWindow: side of the square of grid cells around a point searched
  double smoothness_threshold_deg = 15.0;  // PCL tutorial: 3; the ball is drawn in facets
  double curvature_threshold = 1.0;        // PCL tutorial: 1.0
  int neighbours = 30;                     // PCL tutorial: 30 (nearest neighbours only)
  int min_cluster_pixels = 200;            // occluded concepts show small pieces
  int max_cluster_pixels = 1000000;
  double normal_max_depth_change = 0.02;  // integral-image normals: factor of depth
  double normal_smoothing = 10.0;         // integral-image window, pixels at stride 1
};

// The model fits of 7.4.2 item 2 (MLESAC, seeded: PCL's fixed seed 12345).
struct FeatureConfig {
  double plane_threshold = 0.02;  // metres; about the sensor noise at 3.6 m
  double cylinder_threshold = 0.02;
  double sphere_threshold = 0.02;
  double line_threshold = 0.02;
  int max_iterations = 50;
  int max_model_points = 200;  // a surface's points are subsampled evenly to this
  double min_radius = 0.05;    // sphere and cylinder radius limits, metres
  double max_radius = 1.0;
};

// A rigid transform: the camera's optical frame (x right, y down, z forward) in the
// reference frame, homogeneous 4 x 4.
struct CameraPose {
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
};

// The optical frame in the frame on the floor under the camera of the nominal mounting.
CameraPose nominalCameraPose(const FilterConfig& filter);

// Which stage turns the filtered cloud into surfaces.
enum class SurfaceStage {
  kRegions,  // region growing over the whole cloud (7.4.1): the simulator's pipeline
  kObjects,  // supporting planes removed, objects clustered, surfaces grown inside each
};

// The object stage for real depth (object_stage.hpp). Pixel counts are full-resolution
// pixels, divided by stride^2 as the cluster sizes are. The defaults suit a PrimeSense-class
// sensor looking at a table from about a metre (config/kinect.yaml gives the reasons).
struct ObjectConfig {
  SurfaceStage stage = SurfaceStage::kRegions;
  int support_min_pixels = 20000;    // a supporting plane covers at least this much image
  double support_angular_deg = 3.0;  // neighbouring normals of one plane differ by less
  double support_distance = 0.02;    // metres: neighbouring plane offsets differ by less
  double support_max_curvature = 0.01;
  double support_margin = 0.01;    // metres: points this close to a supporting plane are on it
  double cluster_distance = 0.01;  // metres at 1 m depth between neighbours of one object (z^2)
  double concave_deg = 180.0;      // neighbours meeting concavely at more are parted (180: never)
  double colour_chroma = 0.0;  // neighbours whose chromaticities differ more are parted (0: never)
  double colour_min_intensity = 0.0;   // 0-255: darker cells' chromaticity is not compared
  double surface_concave_deg = 180.0;  // adjacent surfaces meeting concavely at more are parted
  double surface_chroma = 0.0;  // adjacent surfaces whose mean chromaticities differ more: parted
  int min_object_pixels = 300;
  bool object_surfaces = true;  // the smooth surfaces inside each object, not the object whole
};

struct PerceptionConfig {
  FilterConfig filter;
  SegmentationConfig segmentation;
  FeatureConfig features;
  ObjectConfig objects;
};

}  // namespace rs_symbol_grounding
