<launch>
  <!-- Symbol perception on RITA's top camera: the templates of
       `python -m rs_exp.perception.dataset_run` (the main job writes them to
       data/perception), properties judged in `reference_frame`. -->
  <!-- The folder of the main job's data/: $RS_WORKSPACE, else the source space; from an
       install space set RS_WORKSPACE, or this argument, or templates. -->
  <arg name="workspace" default="$(eval optenv('RS_WORKSPACE') or find('rs_symbol_grounding') + '/..')"/>
  <arg name="templates" default="$(arg workspace)/data/perception/templates.npz"/>
  <arg name="input" default="images"/>             <!-- images | cloud -->
  <arg name="reference_frame" default="base_link"/>
  <arg name="camera" default="camera"/>
  <arg name="symbols" default="symbols"/>
  <!-- Perception settings: empty for the simulator's; a real camera's profile, e.g.
       $(find rs_symbol_grounding)/config/kinect.yaml (the object stage for real depth). -->
  <arg name="config" default=""/>
  <!-- Frames kept waiting: 1, the newest only (a live camera); a bag played at the camera's
       rate keeps every frame with at least as many as it has (docs/perception.md). -->
  <arg name="queue" default="1"/>
  <!-- Frames perceived at once, published in the order they came: 1, one at a time; 2 keeps
       up with a Kinect's 30 Hz in the object stage on two cores (docs/perception.md). -->
  <arg name="workers" default="1"/>
  <!-- Wall seconds to wait for a templates file written after the start (beside teaching). -->
  <arg name="wait_for_templates" default="0.0"/>

  <node name="symbol_perception" pkg="rs_symbol_grounding" type="symbol_perception"
        output="screen">
    <param name="templates" value="$(arg templates)"/>
    <param name="input" value="$(arg input)"/>
    <param name="config" value="$(arg config)"/>
    <param name="reference_frame" value="$(arg reference_frame)"/>
    <param name="queue" value="$(arg queue)"/>
    <param name="workers" value="$(arg workers)"/>
    <param name="wait_for_templates" value="$(arg wait_for_templates)"/>
    <remap from="camera" to="$(arg camera)"/>
    <remap from="symbols" to="$(arg symbols)"/>
  </node>
</launch>
