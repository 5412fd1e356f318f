# One person tracked from the laser (cae_explore.perception.people), in the header's frame
# of the People message that holds it. SI units (REP 103).
uint32 id                     # the same person keeps the same id while tracked
geometry_msgs/Point position  # m, centre of the body (z 0)
geometry_msgs/Vector3 velocity  # m/s (z 0)
float64 radius                # m, from the width the laser saw
float64[16] covariance        # of the state (x, y, vx, vy), row-major; m^2, m^2/s, m^2/s^2
float64 age                   # s since the track was born
