# An executor reports the state of a behaviour instance it runs.
std_msgs/Header header
uint32 id
string behaviour
string state                     # running, finished, failed, halted, cancelled
string reason                    # why it failed, when it failed
string label                     # ground-truth failure state when known, else empty
