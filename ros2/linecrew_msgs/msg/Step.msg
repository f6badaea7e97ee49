# One step of a UAV's plan (model::Step).
uint8 KIND_EXECUTE=0
uint8 KIND_RECHARGE=1
uint8 KIND_PICK_TOOL=2
uint8 KIND_DROP_TOOL=3
uint8 KIND_WAIT=4

uint8 kind
string task
int32 slot
float64 offset
float64 length
string station
string tool
float64 start
float64 end
