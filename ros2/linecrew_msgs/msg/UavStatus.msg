# One UAV as mission control sees it.
uint8 STATE_ACTIVE=0
uint8 STATE_LOST=1
uint8 STATE_EMERGENCY=2
uint8 STATE_AWAITING_PLAN=3
uint8 STATE_UNKNOWN=4

string uav
uint8 state
float64 charge
string current_task
string current_kind
uint64 plan_version
float64 last_heard
