# One candidate local goal of the exploration, in the explorer's (odom) frame.
uint8 OPEN=0
uint8 VISITED=1
uint8 FAILED=2
uint8 DELETED=3
uint8 CLUSTER=0     # kind: a CAE cluster point
uint8 OPEN_RUN=1    # kind: the middle of a run of no-return beams
uint8 POI=2         # kind: a GDAE point of interest
uint32 id
geometry_msgs/Point position   # m
uint8 state
uint8 kind
float32 cost                   # heuristic cost, m (NaN unless open)
