# A crew's gesture: a new or updated action (`action_json`: the action as in the scenario
# format) or a cancellation of `action_id`. (`origin`, `request_id`) identifies it.
# Topic rt/linecrew/crew_request.
uint8 KIND_NEW=0
uint8 KIND_UPDATE=1
uint8 KIND_CANCEL=2

string origin
uint64 request_id
uint8 kind
string action_id
string action_json
