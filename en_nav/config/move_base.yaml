# The move_base node's parameters (en_nav.config has the defaults and says where each comes
# from); this file lists every key with its default. Times are seconds, lengths metres.
drive:
  cruise_speed: 0.6        # rita_sim's drive.cruise_speed
  turn_speed: 1.2          # rita_sim's drive.turn_speed
  min_turn_speed: 0.2      # on the spot, at least this (friction)
  heading_gain: 2.0        # rad/s per rad of heading error
  turn_in_place: 0.6       # heading error above which it turns on the spot
  approach: 0.3            # speed at the goal; approach + distance in the last metre
goal:
  xy_tolerance: 0.1        # move_base's base_local_planner default
  yaw_tolerance: 0.1
blocked:
  stop_distance: 0.9       # rita_sim's detection: a laser return this close ahead,
  corridor_half_width: 0.32  # inside the corridor,
  patience: 1.5            # for this long: the goal is aborted ("blocked: ... in the way")
progress:
  stall_time: 4.0          # rita_sim's detection: driving less than stall_progress closer
  stall_progress: 0.05     # in this long aborts the goal ("stalled: ...")
frame: odom                # the frame of goals and odometry: the arena's world frame
rate: 10.0                 # control steps per second (rita_sim's control period 0.1 s)
odom_timeout: 1.0
scan_timeout: 1.0
sensor_sync: 0.0           # wall s a step waits for odometry and a scan newer than the last step's
action: move_base
odom_topic: odom
scan_topic: scan
cmd_vel_topic: cmd_vel
