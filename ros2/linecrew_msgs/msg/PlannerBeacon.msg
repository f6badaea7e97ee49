# The planner's heartbeat; `time` is the mission clock (agent::PlannerBeacon).
# Topic rt/linecrew/planner_beacon.
float64 time
uint64 plan_version
