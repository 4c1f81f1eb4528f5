<launch>
  <!-- The live demo (docs/live_demo.md): RITA in the pybullet arena (headless) and the
       brain learning which recovery solves each failure of the scenario.
       roslaunch rs_exp arena.launch seed:=1 attempts:=100
       The brain is required and, with exit_when_done (default), exits after its last
       attempt: the launch then shuts down and returns (exit_when_done:=false keeps it up
       serving recovery/statistics until Ctrl-C).
       recoverer is a method, a recoverer with an optional preset and overrides, as the
       experiments write it (rs_behavior_recovery.methods); what the brain observes for it
       (the symbols, or the top camera's colour and depth images) is what its plug-in
       declares. With perception:=true the symbols come from symbol_perception on the top
       camera (templates of the main job) instead of the scene's ground truth:
       roslaunch rs_exp arena.launch recoverer:=symbolic perception:=true
       and with the calibrated symbolic learner:
       roslaunch rs_exp arena.launch recoverer:=symbolic/calibrated perception:=true
       recoverer:=non_symbolic runs its robot preset, objects (the snapshot's segments
       compared as sets, states on evidence); another preset or override is named in the
       method, e.g.
       roslaunch rs_exp arena.launch recoverer:=non_symbolic/discovery
       roslaunch rs_exp arena.launch recoverer:=non_symbolic/views,radius=0.05 -->
  <arg name="recoverer" default="ground_truth"/>
  <arg name="seed" default="1"/>
  <arg name="attempts" default="100"/>
  <arg name="exit_when_done" default="true"/>
  <arg name="scenario" default="scenario1"/>
  <arg name="record" default=""/>
  <arg name="frames_dir" default=""/>
  <arg name="frames_at_failures" default="0"/>
  <arg name="rate" default="10.0"/>
  <arg name="output" default="screen"/>
  <arg name="perception" default="false"/>
  <!-- speech:=true: the robot speaks (rs_speech's speak node: the sound card, else WAV
       files under ~/.ros/speech) and the people in the arena hear its ask as sound,
       through the speech recogniser, instead of as text. -->
  <arg name="speech" default="false"/>
  <!-- The folder of the main job's data/ (rs_exp.workspace): $RS_WORKSPACE, else the source
       space; from an install space set RS_WORKSPACE, or this argument, or the paths below. -->
  <arg name="workspace" default="$(eval optenv('RS_WORKSPACE') or find('rs_exp') + '/..')"/>
  <arg name="templates" default="$(arg workspace)/data/perception/templates.npz"/>
  <!-- Test nodes that must listen to world/truth before simulated time starts. -->
  <arg name="truth_subscribers" default="0"/>

  <param name="use_sim_time" value="true"/>

  <node name="rita_sim" pkg="en_sim" type="rita_sim" required="true" output="$(arg output)">
    <rosparam command="load" file="$(find en_sim)/config/rita_sim.yaml"/>
    <!-- The failures of the scenario's seeded draw, as in the batch experiments. -->
    <param name="episode/failures" value="rs_exp.arena_failures:ScenarioFailures"/>
    <param name="episode/scenario" value="$(arg scenario)"/>
    <param name="episode/seed" value="$(arg seed)"/>
    <param name="episode/attempts" value="$(arg attempts)"/>
    <param name="record" value="$(arg record)"/>
    <param name="frames_dir" value="$(arg frames_dir)"/>
    <param name="frames_at_failures" value="$(arg frames_at_failures)"/>
    <param name="truth_subscribers" value="$(arg truth_subscribers)"/>
    <param name="recovery/speech" value="$(arg speech)"/>
    <!-- a cmd_vel drives for one control period of move_base (lock-step) -->
    <param name="drive/cmd_vel_hold" value="0.1"/>
    <param name="truth_symbols" value="true" unless="$(arg perception)"/>
    <param name="truth_symbols" value="false" if="$(arg perception)"/>
  </node>

  <!-- The brain drives enter_room as goals of en_nav's move_base and runs the recoveries as
       rita_sim's Recovery actions; rita_sim stages each attempt (~next_attempt). -->
  <node name="move_base" pkg="en_nav" type="move_base" required="true" output="$(arg output)">
    <rosparam command="load" file="$(find en_nav)/config/move_base.yaml"/>
    <!-- rita_sim's true pose, as a localisation would give it: the wheel odometry drifts
         a few centimetres and degrees on each approach, enough to push a ball askew -->
    <param name="odom_topic" value="base_pose_ground_truth"/>
    <!-- each step waits for the pose and scan of the period rita_sim just ran -->
    <param name="sensor_sync" value="0.2"/>
  </node>

  <node if="$(arg speech)" name="speak" pkg="rs_speech" type="speak" output="$(arg output)"/>

  <node if="$(arg perception)" name="symbol_perception" pkg="rs_symbol_grounding"
        type="symbol_perception" required="true" output="$(arg output)">
    <param name="templates" value="$(arg templates)"/>
    <param name="reference_frame" value="entrance"/>
  </node>

  <node name="brain" pkg="en_behavior" type="brain" required="true" output="$(arg output)">
    <param name="recoverer" value="$(arg recoverer)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="attempts" value="$(arg attempts)"/>
    <param name="exit_when_done" value="$(arg exit_when_done)"/>
    <param name="rate" value="$(arg rate)"/>
  </node>
</launch>
