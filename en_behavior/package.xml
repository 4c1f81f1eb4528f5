<?xml version="1.0"?>
<package format="2">
  <name>en_behavior</name>
  <version>0.1.0</version>
  <description>Hierarchical behaviour architecture with a central memory and failure recovery (continue, cancel and replace, halt and resume); the brain node wraps it for ROS.</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rospy</depend>
  <depend>std_msgs</depend>
  <depend>rs_msgs</depend>
  <depend>rs_util</depend>
  <depend>rs_behavior_recovery</depend>
  <depend>rs_symbol_grounding</depend>
  <depend>sensor_msgs</depend>
  <exec_depend>roslib</exec_depend>
  <!-- The recovery layer: serves and calls actions of any type (actionlib), fills their
       goals, requests and messages from YAML (genpy). -->
  <exec_depend>actionlib</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <exec_depend>genpy</exec_depend>
  <!-- A py_trees Fallback that learns the order of its recoveries (learned_fallback). -->
  <exec_depend>python3-py-trees-pip</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <!-- The experience store: SQLAlchemy, its migrations, and the PostgreSQL driver that
       SQLAlchemy loads for a postgresql URL. -->
  <exec_depend>python3-sqlalchemy</exec_depend>
  <exec_depend>python3-alembic</exec_depend>
  <exec_depend>python3-psycopg2</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
</package>
