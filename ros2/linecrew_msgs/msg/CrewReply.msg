# The planner's answer to one crew request. Topic rt/linecrew/crew_reply.
string origin
uint64 request_id
bool accepted
string detail
