# The symbols of one observation: a list of concepts and the sentence they read as.
std_msgs/Header header
rs_msgs/Concept[] concepts
string sentence                  # "There is a red ball nearby on the left."
