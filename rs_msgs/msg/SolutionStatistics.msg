# What the brain has learned of one solution in one failure state.
string state
string solution
uint32 count
float64 mean_reward
float64 std_reward
