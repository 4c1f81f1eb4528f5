# What the recoverer chose for a failure, and why.
std_msgs/Header header
uint32 attempt                   # 1-based count of recovery attempts of this brain
string behaviour
string solution                  # continue, push, ask, alternative_route, ...
string technique                 # continue, halt_and_resume, cancel_and_replace
string explanation               # a sentence the robot can say
