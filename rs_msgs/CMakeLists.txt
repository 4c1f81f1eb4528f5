cmake_minimum_required(VERSION 3.0.2)
project(rs_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs actionlib_msgs)
# The conversions beside the messages (src/rs_msgs): catkin merges them with the generated
# rs_msgs.msg and rs_msgs.srv, so both import from the devel and the install space.
catkin_python_setup()

add_message_files(FILES
  KeyValue.msg
  ConceptProperty.msg
  Concept.msg
  SymbolicRepresentation.msg
  FailureEvent.msg
  RecoveryDecision.msg
  Experience.msg
  SolutionStatistics.msg
  GroundTruth.msg
  AudioChunk.msg
  Heard.msg
  Spoken.msg
)
add_service_files(FILES GetStatistics.srv NextAttempt.srv)
# Recoveries served as actions (push, ask, alternative_route: rita_sim's servers).
add_action_files(FILES Recovery.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs actionlib_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs actionlib_msgs)
