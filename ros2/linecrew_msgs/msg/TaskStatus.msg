# One requested task as mission control sees it.
uint8 FATE_OPEN=0
uint8 FATE_DONE=1
uint8 FATE_FAILED=2
uint8 FATE_UNASSIGNABLE=3
uint8 FATE_CANCELLED=4

string task
string action
uint8 fate
string reason
float64 finished_at
