# Defaults of the pybullet simulator (en_sim). The same dotted keys override them:
# pass a file with only the keys to change to en_sim.load_config, or a dict such as
# {"camera.depth_noise_k": 0.0}. Units: metres, radians, kilograms, seconds.
# The typed schema with these defaults is en_sim/src/en_sim/config.py; docs/simulator.md
# says why each value was chosen.

data_dir: ""                  # folder of rita.urdf and objects/; empty: this folder

physics:
  timestep: 0.004166666666666667  # 1/240 s, pybullet's default step
  gravity: 9.81
  solver_iterations: 50

robot:
  urdf: rita.urdf             # relative to this folder
  max_wheel_torque: 5.0       # N m per driven wheel: 125 N of drive, 3 m/s^2, no wheel slip
  lift_position: 0.0          # prismatic table-top joint, 0 = nominal height (0.75 m)

camera:                       # the top RGBD camera, Kinect / Xtion-like
  link: top_camera_rgb_optical_frame   # the URDF link it renders from (an optical frame)
  frame_id: top_camera_rgb_optical_frame  # the name in CameraInfo and the point cloud
  width: 640
  height: 480
  fx: 570.3                   # 58.6 deg horizontal, 45.6 deg vertical field of view
  fy: 570.3
  cx: 319.5
  cy: 239.5
  near_clip: 0.05             # OpenGL clipping planes of the renderer
  far_clip: 25.0
  min_depth: 0.5              # valid depth range; NaN outside
  max_depth: 4.5
  depth_noise_k: 0.0015       # depth noise sigma = k z^2 (about 2 cm at 3.6 m)
  light_direction: [0.4, -0.3, 1.0]
  shadows: true

lower_camera:
  link: lower_camera_rgb_optical_frame
  frame_id: lower_camera_rgb_optical_frame

laser:
  link: laser_link
  frame_id: laser_link
  angle_min: -2.0944          # Hokuyo URG-04LX-like: 240 deg, 683 beams, 0.02-5.6 m
  angle_max: 2.0944
  beams: 683
  range_min: 0.02
  range_max: 5.6

arena:
  room_size: 6.0              # inner side of the square room
  wall_thickness: 0.1
  wall_height: 2.5
  door_width: 1.0
  door_height: 2.0
  floor_size: 30.0
  floor_rgba: [0.55, 0.55, 0.57, 1.0]
  room_floor_rgba: [0.62, 0.58, 0.52, 1.0]
  wall_rgba: [0.93, 0.92, 0.88, 1.0]
  lintel_rgba: [0.45, 0.42, 0.40, 1.0]

layout:                       # figure 3.5, distances along the robot's view of an entrance
  stand_distance: 3.6         # robot to the wall of the entrance
  nearby: 1.8                 # robot to the nearby row of concept positions
  distant: 3.0                # robot to the distant row
  nearby_offset: 0.7          # lateral offset of left / right in the nearby row
  distant_offset: 1.1         # lateral offset of left / right in the distant row

objects:
  box_mass: 80.0
  box_friction: 1.0
  ball_mass: 0.45
  ball_friction: 0.6
  ball_rolling_friction: 0.0005
  ball_restitution: 0.5
  person_mass: 70.0
  person_max_force: 3000.0    # N the person's feet resist with
  step_aside_distance: 1.2    # sideways, out of the passage
  step_aside_speed: 0.6       # m/s, a walking person

colours:                      # rgb of each concept colour
  red: [0.85, 0.08, 0.08]
  green: [0.10, 0.70, 0.15]
  blue: [0.10, 0.20, 0.85]
  yellow: [0.95, 0.85, 0.10]
