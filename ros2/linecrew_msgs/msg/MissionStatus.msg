# Mission control's view of the mission. Topic rt/linecrew/mission_status.
float64 time
uint64 plan_version
int32 replans
bool resolved
UavStatus[] uavs
TaskStatus[] tasks
