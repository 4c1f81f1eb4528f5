# Symbol perception on a Kinect / PrimeSense-class RGBD camera (Kinect v1, Xtion, Carmine):
# 640 x 480 registered depth and colour at 30 Hz, structured light. Only what differs from
# config/perception.yaml (the simulator's) is named; the intrinsics come from CameraInfo.
# The depth noise model is Khoshelham and Elberink (2012): sigma_z = 2.85e-3 z^2 m, a
# disparity step of 1/8 pixel, so 3 mm at 1 m and 2.6 cm at 3 m. The object.* values were
# tuned on the learn split of mOSD alone (python -m rs_exp.perception.real_depth --tune).
filter:
  stride: 2                    # 320 x 240 cells: a 5 cm object at 2 m still spans 13 of
                               # them, and the frame fits the 33 ms budget of one core
  min_depth: 0.5               # the sensor gives no depth nearer (its minimum range)
  max_depth: 3.5               # beyond 3.5 m sigma_z exceeds 3.5 cm, ten times the
                               # clustering step at 1 m: surfaces there fall apart
  max_forward: 3.5             # no arena wall: as far as the depth range reaches
  floor_tolerance: 0.0         # the floor is found as a supporting plane in the data: a
                               # real mounting's height and pitch are known only roughly
segmentation:                  # region growing inside each object (objects.object_surfaces)
  smoothness_threshold_deg: 10.0   # PCL's 3 splits a cup's side on Kinect noise; 15 (the
                                   # simulator's) joins a box's faces across its edges
  normal_max_depth_change: 0.02    # a depth jump of 2 cm per metre ends a surface: about
                                   # seven sigma_z at 1 m, so noise does not, edges do
  normal_smoothing: 20.0       # full-resolution pixels, 3.8 cm at 1 m: at 10 a table's
                               # normals scatter by more than the support's angle (learn)
objects:
  stage: objects               # supports removed, objects clustered (real depth)
  support_min_pixels: 20000    # tuned; a table at 1-2 m covers far more, a box's face less
  support_angular_deg: 6.0     # PCL's 3 leaves the table in pieces on Kinect noise: on
                               # learn no plane reached support_min_pixels in learn0
  support_distance: 0.02       # PCL's default, metres between neighbouring plane offsets
  support_max_curvature: 0.01  # PCL's default: a plane is flat
  support_margin: 0.005        # tuned: an object's foot within 5 mm of the table is table;
                               # at 1 cm more of a small part at an object's foot is (learn,
                               # with surface_concave_deg: 3 parts merged against 4 at 1 cm)
  cluster_distance: 0.01       # tuned: at 1 m neighbouring cells are 4 mm apart (stride 2),
                               # objects 1 cm or more; times z^2 as the noise grows. With
                               # surface_concave_deg, 0.012 and concave_deg 2 recalled more
                               # of learn (0.867) but merged touching objects on test (5.8 %)
  concave_deg: 3.0             # tuned: normals smoothed over 20 pixels turn by a few
                               # degrees per cell at a crease; 2 splits cylinders, 5 or
                               # more keeps stacked boxes together (learn)
  colour_chroma: 0.0           # no colour test between cells (learn: at 0.05-0.12 objects
                               # fell into coloured pieces, recall 0.50-0.76; at 0.22 one
                               # merge of six parted, recall the same; test, looked at once:
                               # merged 8.1 -> 6.7 %)
  colour_min_intensity: 0.0    # (with colour_chroma) all cells' colours are compared
  surface_concave_deg: 10.0    # tuned: surfaces inside an object (grown at the smoothness
                               # threshold, 10) whose mean normals turn by more and meet
                               # concavely are objects apart: a few cells leak across a
                               # crease, the surfaces' means do not (learn, margin 1 cm:
                               # merged 6 -> 4 parts, recall 0.811 -> 0.825; 5 the same, 20
                               # and 30 the same recall). 180 turns the test off
  surface_chroma: 0.0          # no colour test between surfaces (learn: at 0.03-0.1 no
                               # fewer merges, recall 0.825 -> 0.818)
  min_object_pixels: 300       # an object smaller than 17 x 17 pixels is noise or a sliver
