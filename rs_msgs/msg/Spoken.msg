# An utterance the robot has said (thesis 3.4), published when it is done.
std_msgs/Header header
string text
string wav                       # the WAV file written when there is no sound card, else ""
bool played                      # played on the sound card
string error                     # why it could not be said, "" when it was
