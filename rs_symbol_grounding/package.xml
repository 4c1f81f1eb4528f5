<?xml version="1.0"?>
<package format="2">
  <name>rs_symbol_grounding</name>
  <version>0.1.0</version>
  <description>Symbol perception: a PCL core that segments point clouds into surfaces and learns concept templates.</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rs_util</depend>
  <test_depend>rostest</test_depend>
</package>
