# The brain asks an executor to start, halt, resume or cancel a behaviour.
std_msgs/Header header
uint32 id                        # the behaviour instance
string behaviour                 # e.g. enter_room, push, ask
rs_msgs/KeyValue[] parameters
string command                   # start, halt, resume, cancel
