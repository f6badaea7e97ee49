# The ROS 2 interface package of linecrew's wire types (idl/linecrew_msgs.idl). Build it in a
# colcon workspace; `ros2 topic echo /linecrew/beacon` then reads what linecrew's nodes send.
cmake_minimum_required(VERSION 3.8)
project(linecrew_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Vec3.msg"
  "msg/Task.msg"
  "msg/Step.msg"
  "msg/QueuedStep.msg"
  "msg/TaskQueue.msg"
  "msg/PlannerBeacon.msg"
  "msg/Beacon.msg"
  "msg/TaskOutcome.msg"
  "msg/CrewRequest.msg"
  "msg/CrewReply.msg"
  "msg/UavStatus.msg"
  "msg/TaskStatus.msg"
  "msg/MissionStatus.msg"
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
