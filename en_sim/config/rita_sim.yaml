# rita_sim's parameters for the live demo (docs/live_demo.md). The defaults are in
# en_sim.live.config; this file lists every key with its default, so that a change here
# is a change of the demo. Times are simulated seconds, lengths metres.
drive:
  control_period: 0.1      # one laser scan and one (v, omega) per period
  cruise_speed: 0.6
  turn_speed: 1.2
  lookahead: 0.8
  inside: 1.0              # enter_room's goal: this far into the room
  start_back: [0.3, 1.5]   # a random start: further back than the stand pose...
  start_lateral: 1.0       # ...up to this far to either side...
  start_yaw: 0.5           # ...with up to this heading error
  corner_margin: 1.5       # alternative_route passes the room's corners this far out
  cmd_vel_hold: 0.5        # a cmd_vel drives this long (control_period: lock-step with move_base)
detection:
  stop_distance: 0.9       # a laser return this close ahead, inside the corridor,
  corridor_half_width: 0.32
  patience: 1.5            # for this long: the entrance is blocked
  stall_time: 4.0          # or less than stall_progress along the path in this long
  stall_progress: 0.05
recovery:
  push_speed: 0.8
  push_distance: 1.2
  push_min_progress: 1.05
  push_timeout: 5.0
  push_settle: 1.0         # after the shove: wait, then back off (when through)
  push_back_off: 0.6
  push_back_speed: 0.3
  ask_sentence: "Excuse me, could you please step aside? I would like to enter the room."
  ask_speech_time: 3.0     # people react once the sentence has been said
  ask_timeout: 5.0
  speech: false            # people hear the ask as sound, through the recogniser (speech:=true)
episode:
  failures: ""             # module:callable of the failure plan; empty: none (arena.launch: rs_exp's)
  scenario: scenario1
  seed: 1
  attempts: 100
  person_complies: 0.9     # SPEC 2: p of ask
  passer_by_leaves: 0.9    # SPEC 2: p of continue
  other_entrance_blocked: 0.5   # SPEC 2: p of alternative_route
rates:                     # Hz of simulated time; 0 disables the periodic stream
  clock: 100.0
  odom: 20.0
  joint_states: 10.0
  scan: 10.0
  camera: 0.0              # rendering costs 0.1-0.25 s of wall time; 0: on failures and ~render
  camera_on_failure: true
pacing:
  idle_step: 0.05          # simulated s per loop while the brain decides...
  idle_wall: 0.01          # ...taking this much wall time
  max_speed: 0.0           # simulated s per wall s while behaviours run; 0: as fast as it goes
  controller_wait: 1.0     # wall s the clock waits for move_base's next cmd_vel during its goals
frames_dir: ""
frames_at_failures: 0
record: ""
truth_symbols: true        # false: symbol_perception reads the symbols from the camera...
perception_timeout: 5.0    # ...and the failure waits this many wall s for its answer
# Overrides of the simulator's own settings (en_sim/config/simulator.yaml), e.g.:
sim:
  camera:
    shadows: false         # 0.11 s a frame instead of 0.24 s
