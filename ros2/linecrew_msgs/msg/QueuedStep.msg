# One step of a queue, self-contained (agent::QueuedStep): `task` holds the task of an
# execute step, nothing otherwise.
Step step
Vec3 place
Task[<=1] task
