<launch>
  <!-- Symbol perception on RITA's top camera: the templates of
       `python -m rs_exp.perception.dataset_run` (the main job writes them to
       data/perception), properties judged in `reference_frame`. -->
  <arg name="templates" default="$(find rs_symbol_grounding)/../data/perception/templates.npz"/>
  <arg name="input" default="images"/>             <!-- images | cloud -->
  <arg name="reference_frame" default="base_link"/>
  <arg name="camera" default="camera"/>
  <arg name="symbols" default="symbols"/>

  <node name="symbol_perception" pkg="rs_symbol_grounding" type="symbol_perception"
        output="screen">
    <param name="templates" value="$(arg templates)"/>
    <param name="input" value="$(arg input)"/>
    <param name="reference_frame" value="$(arg reference_frame)"/>
    <remap from="camera" to="$(arg camera)"/>
    <remap from="symbols" to="$(arg symbols)"/>
  </node>
</launch>
