# Symbol perception settings (rs_symbol_grounding.config.load_config), the defaults of
# config.hpp (PCL stages) and config.py (templates); a test keeps this file equal to them.
# A file of one's own names only what it changes. docs/perception.md gives the reasons.
filter:                        # the cheap stage before region growing (organised cloud)
  stride: 2                    # every 2nd row and column: a quarter of the points
  min_depth: 0.5               # metres along the optical axis: the sensor's range
  max_depth: 4.5
  max_forward: 3.5             # metres ahead in the reference frame: the wall is at 3.6 m
  camera_height: 1.19          # the nominal mounting (reference frame without a pose):
  camera_pitch_deg: 10.0       #   height above the floor and downward pitch
  floor_tolerance: 0.03        # points this close above the reference floor (0: keep it)
segmentation:                  # integral-image normals and region growing (7.4.1)
  search: window               # k nearest in a window of the grid (organised, kd_tree: PCL's)
  window: 7                    # grid cells on a side of that window (odd)
  smoothness_threshold_deg: 15.0   # PCL's tutorial: 3; the simulator draws the ball in facets
  curvature_threshold: 1.0     # PCL's tutorial
  neighbours: 30               # PCL's tutorial
  min_cluster_pixels: 200      # full-resolution pixels (divided by stride^2)
  max_cluster_pixels: 1000000
  normal_max_depth_change: 0.02
  normal_smoothing: 10.0       # window in full-resolution pixels (divided by stride)
features:                      # MLESAC inlier ratios (7.4.2 item 2), PCL's fixed seed
  plane_threshold: 0.02        # metres: the depth noise at about 3.6 m
  cylinder_threshold: 0.02
  sphere_threshold: 0.02
  line_threshold: 0.02
  max_iterations: 50
  max_model_points: 200        # a surface's points, subsampled evenly, that the fits see
  min_radius: 0.05             # sphere and cylinder radius limits, metres
  max_radius: 1.0
templates:                     # 7.5 and 7.6
  bandwidth: 0.2               # KDE of eq. 7.1, in units of the feature's training range
  match_sigma: 2.5             # farther from every prototype (in its sigmas): background
  presence_sigma: 2.0          # present with >= mean - 2 sigma matching surfaces (7.6)
  neighbours: 3                # k of the property kNN (7.6.1)
  instance_radius: 0.6         # metres between surfaces of one instance (ground plane)
  max_instances: 1             # per concept type, the most surfaces first (SPEC 3; 0: any)
  vote_radius: 0.2             # metres: a surface takes the class of most matched ones there
  random_state: 0
objects:                       # the object stage for real depth (config/kinect.yaml uses it)
  stage: regions               # regions: region growing over the cloud (the simulator's)
  support_min_pixels: 20000    # a plane this large (full-resolution pixels) is a support
  support_angular_deg: 3.0     # neighbouring normals of one supporting plane
  support_distance: 0.02       # metres between neighbouring offsets of one supporting plane
  support_max_curvature: 0.01
  support_margin: 0.01         # metres: points this close to a support's plane are on it
  cluster_distance: 0.01       # metres between neighbours of one object at 1 m (times z^2)
  concave_deg: 180.0           # a concave crease sharper than this parts objects (180: none)
  colour_chroma: 0.0           # neighbours' chromaticities differing more part them (0: none)
  colour_min_intensity: 0.0    # 0-255: darker cells' colours are not compared
  surface_concave_deg: 180.0   # adjacent surfaces meeting concavely at more part (180: none)
  surface_chroma: 0.0          # adjacent surfaces' mean chromaticities differing more (0: none)
  min_object_pixels: 300       # full-resolution pixels
  object_surfaces: true        # each object's smooth surfaces (false: the object whole)
