# Every stored candidate, and how many were generated since the start (the paper's Av.p).
std_msgs/Header header
cae_explore/Candidate[] candidates
uint32 generated
