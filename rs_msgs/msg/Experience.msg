# One recovery attempt as remembered (thesis 4.4).
std_msgs/Header header           # stamp: when the failure happened
uint32 attempt
string behaviour
rs_msgs/KeyValue[] parameters
string observation               # the failure's observation as the recoverer saw it
string state                     # the failure state it was learned under
string solution
string technique
bool success
float64 duration                 # seconds from failure to recovered (or given up): d_o + d_a
float64 d_o                      # seconds of the original behaviour (thesis 4.2)
float64 d_a                      # seconds of the alternative behaviour (Cancel and replace)
float64 reward                   # thesis 4.2
bool advised                     # a person told the robot this solution (teaching by speech)
