# How a step ended (agent::TaskOutcome); `step_kind` uses Step_Constants. `run_from`: the
# work offset where the agent's uninterrupted run of this work began (<= offset; lower when
# the step continued work re-based from an earlier queue). Topic rt/linecrew/task_outcome.
uint8 OUTCOME_SUCCESS=0
uint8 OUTCOME_FAILURE=1
uint8 OUTCOME_HALTED=2

string uav
float64 time
uint64 plan_version
int32 step_index
uint8 step_kind
string task
int32 slot
float64 offset
float64 work_done
float64 run_from
uint8 outcome
string reason
