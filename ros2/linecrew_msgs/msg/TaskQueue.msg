# A UAV's task queue from plan `plan_version` (agent::TaskQueue). Topic rt/linecrew/task_queue.
string uav
uint64 plan_version
float64 sent_at
QueuedStep[] steps
