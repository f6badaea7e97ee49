# A unit of work (model::Task).
uint8 KIND_INSPECT=0
uint8 KIND_MONITOR=1
uint8 KIND_DELIVER=2
uint8 SPLIT_NONE=0
uint8 SPLIT_RELAY=1
uint8 SPLIT_FRAGMENT=2

string id
string action_id
uint8 kind
string capability
Vec3 position
Vec3[] viewpoints
float64 duration
int32 crew_size
bool hard_crew
uint8 split
float64 fragment_overhead
float64 min_fragment
float64 priority
float64 arrival_time
float64[<=1] deadline
string[<=1] tool
string worker
int32 waypoint_index
