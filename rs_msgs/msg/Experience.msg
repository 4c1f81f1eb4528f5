# One recovery attempt as remembered (thesis 4.4).
std_msgs/Header header           # stamp: when the failure happened
uint32 attempt
string behaviour
rs_msgs/KeyValue[] parameters
string observation               # the failure's observation as the recoverer saw it
string solution
string technique
bool success
float64 duration                 # seconds from failure to recovered (or given up)
float64 reward                   # thesis 4.2
