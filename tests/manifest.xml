<!-- A rosbuild-style manifest, on purpose: it lets rospack, roslaunch and rostest find
     this folder as the resource "tests" (so that `rostest tests/<feature>/<file>.test`
     runs by path and scripted nodes are found as <node pkg="tests" type="..."/>), while
     catkin, which only reads package.xml, does not build it as a package. -->
<package>
  <description brief="Cross-package integration tests (rostest)">
    One folder per feature, each with its .test launch file and its scripted nodes.
  </description>
  <license>BSD-3-Clause</license>
</package>
