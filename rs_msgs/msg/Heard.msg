# A sentence the robot heard (thesis 3.4) and what it means.
std_msgs/Header header
string text                      # "there is a blue box nearby in the middle"; "" for nothing
float32 confidence               # the recogniser's posterior probability of the sentence, 0-1
string meaning                   # scene, command or not_understood
string speaker                   # who said it: the source of the symbols
rs_msgs/Concept[] concepts       # a scene's concepts, in the sentence's order
string command                   # a command's: continue, push, ask, alternative_route, stop
string reason                    # why it was not understood
