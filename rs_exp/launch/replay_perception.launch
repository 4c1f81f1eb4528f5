<launch>
  <!-- The dataset replayed to symbol perception and the brain: each failure's recorded
       images and tf tree go to symbol_perception, whose symbols (read in the entrance's
       frame, as the ground truth's locations are) are all the brain's symbolic recoverer
       sees. Templates: the main job's (data/perception), or train them with
       `python -m rs_exp.perception.dataset_run`. recoverer is a method of a recoverer of
       symbols, e.g. symbolic/calibrated (the calibrated learner, docs/symbolic.md).
       roslaunch rs_exp replay_perception.launch scenario:=scenario3 attempts:=200 -->
  <!-- The folder of the main job's data/ (rs_exp.workspace): $RS_WORKSPACE, else the source
       space; from an install space set RS_WORKSPACE, or this argument, or the paths below. -->
  <arg name="workspace" default="$(eval optenv('RS_WORKSPACE') or find('rs_exp') + '/..')"/>
  <arg name="dataset" default="$(arg workspace)/data/dataset"/>
  <arg name="templates" default="$(arg workspace)/data/perception/templates.npz"/>
  <arg name="wait_for_templates" default="0.0"/>
  <arg name="wait_for_dataset" default="0.0"/>
  <arg name="scenario" default="scenario1"/>
  <arg name="seed" default="1"/>
  <arg name="attempts" default="100"/>
  <arg name="speed" default="100.0"/>
  <arg name="truth_subscribers" default="0"/>
  <arg name="subscriber_timeout" default="30.0"/>
  <arg name="output" default="screen"/>
  <arg name="recoverer" default="symbolic"/>

  <param name="use_sim_time" value="true"/>

  <node name="world" pkg="rs_exp" type="dataset_world" required="true" output="$(arg output)">
    <param name="dataset" value="$(arg dataset)"/>
    <param name="wait_for_dataset" value="$(arg wait_for_dataset)"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="attempts" value="$(arg attempts)"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="truth_subscribers" value="$(arg truth_subscribers)"/>
    <param name="subscriber_timeout" value="$(arg subscriber_timeout)"/>
    <param name="truth_symbols" value="false"/>
    <!-- The clock stands still until perception has answered for a replayed frame. -->
    <param name="settle" value="0.05"/>
  </node>

  <node name="symbol_perception" pkg="rs_symbol_grounding" type="symbol_perception"
        required="true" output="$(arg output)">
    <param name="templates" value="$(arg templates)"/>
    <param name="wait_for_templates" value="$(arg wait_for_templates)"/>
    <param name="reference_frame" value="entrance"/>
  </node>

  <node name="brain" pkg="en_behavior" type="brain" required="true" output="$(arg output)">
    <rosparam command="load" file="$(find rs_exp)/config/dataset_world_navigation.yaml"
              ns="navigation"/>
    <param name="recoverer" value="$(arg recoverer)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="attempts" value="$(arg attempts)"/>
  </node>
</launch>
