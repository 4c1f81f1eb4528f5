# A failure-prone behaviour failed (thesis 4.1).
std_msgs/Header header           # stamp: when the failure happened
uint32 behaviour_id              # the instance that failed
string behaviour                 # e.g. enter_room
rs_msgs/KeyValue[] parameters    # the behaviour's configuration
string reason                    # why it failed, e.g. "entrance blocked"
string label                     # ground-truth failure state when known, else empty
