# An observed concept (thesis 6.1): its type and its properties.
string type                      # box, ball, person, ...
rs_msgs/ConceptProperty[] properties
geometry_msgs/Pose pose          # in the robot's base frame; identity when unknown
float32 confidence               # 1.0 for ground truth
