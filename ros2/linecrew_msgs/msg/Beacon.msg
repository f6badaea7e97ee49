# An agent's periodic report (agent::Beacon). Topic rt/linecrew/beacon.
string uav
float64 time
uint64 plan_version
int32 current_step
string current_task
string current_kind
float64 progress
string bt_status
float64 charge
Vec3 position
string tool
bool landed
bool emergency
bool awaiting_plan
float64 drain_factor
