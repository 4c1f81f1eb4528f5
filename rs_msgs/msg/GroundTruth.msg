# The ground truth of one dataset sample (thesis 3.8): what stood in front of the camera,
# exactly. Recorded beside the camera images of the sample, with their stamp and frame.
std_msgs/Header header           # stamp of the sample; frame_id of the camera's optical frame
string kind                      # "failure" (a failure situation) or "training" (thesis 7.1)
uint32 index                     # situation index (failure) or training sample number
string place                     # the entrance ("west", "south", "east") or "empty"
string label                     # sorted concept symbols, e.g. "nearby-middle-red-ball"; "nothing"
string sentence                  # "There is a distant green ball on the left."
rs_msgs/Concept[] concepts       # type; colour, location, distance; pose in base_link, exact
uint32[] pixels                  # per concept: the pixels of the image it covers (0: unseen)
geometry_msgs/Pose robot_pose    # base_link in the world frame, noise included
geometry_msgs/Pose camera_pose   # the camera's optical frame (header.frame_id) in base_link
float32 overlap                  # deepest interpenetration of two concepts in metres (0: none)
uint32 redraws                   # times the pose noise was drawn again until every concept showed
