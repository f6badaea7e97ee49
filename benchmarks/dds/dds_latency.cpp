// Message latency over Cyclone DDS on loopback, between two processes: agent beacon → planner
// and task queue → agent, one way, p50 / p99 / max. The sender stamps each message with the
// monotonic clock (shared by the processes of one host); the receiver, blocked on its waitset,
// subtracts on arrival. A small driver, not a Google Benchmark: the quantity is a distribution
// across processes.
//
//   dds_latency [COUNT] [PERIOD_MS]     (defaults 2000 messages each way, one every 2 ms)
//
// Traffic stays on loopback: CYCLONEDDS_URI is set to the loopback configuration unless given.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "linecrew/dds/cyclone_transport.hpp"
#include "linecrew/dds/process.hpp"

namespace {
using namespace linecrew;
using namespace std::chrono_literals;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A realistic queue: ten execute steps with their tasks.
agent::TaskQueue queue_of(std::uint64_t version) {
  agent::TaskQueue q;
  q.uav = "UAV-1";
  q.plan_version = version;
  for (int i = 0; i < 10; ++i) {
    agent::QueuedStep s;
    s.step = {model::StepKind::execute,
              "span/wp" + std::to_string(i),
              0,
              0,
              8,
              "",
              "",
              10.0 * i,
              10.0 * i + 8};
    s.place = {20.0 * i, 0, 18};
    model::Task t;
    t.id = s.step.task;
    t.action_id = "span";
    t.capability = "inspect";
    t.position = s.place;
    t.duration = 8;
    s.task = t;
    q.steps.push_back(s);
  }
  return q;
}

void report(const char* what, std::vector<double> ms) {
  if (ms.empty()) {
    std::printf("%-26s no samples\n", what);
    return;
  }
  std::sort(ms.begin(), ms.end());
  auto at = [&](double q) {
    return ms[std::min(ms.size() - 1, static_cast<std::size_t>(q * ms.size()))];
  };
  std::printf("%-26s n=%zu  p50 %.3f ms  p99 %.3f ms  max %.3f ms\n", what, ms.size(), at(0.50),
              at(0.99), ms.back());
}

// Wait until `t` has a peer on `topic` (discovery), at most 10 s.
bool matched(dds::Transport& t, dds::Topic topic) {
  const double until = now_s() + 10;
  while (t.matched(topic) == 0 && now_s() < until) std::this_thread::sleep_for(10ms);
  return t.matched(topic) > 0;
}

// The agent process: sends `count` beacons, measures the queues it receives, prints them.
int agent_side(int domain, int count, double period) {
  dds::CycloneTransport link(dds::Endpoints::agent("UAV-1"),
                             {static_cast<std::uint32_t>(domain), ""});
  if (!matched(link, dds::Topic::beacon) || !matched(link, dds::Topic::task_queue)) return 2;
  std::vector<double> queue_ms;
  dds::Inbox inbox;
  double next = now_s();
  int sent = 0;
  while (sent < count || static_cast<int>(queue_ms.size()) < count) {
    if (sent < count && now_s() >= next) {
      agent::Beacon b;
      b.uav = "UAV-1";
      b.time = now_s();
      link.send(b);
      ++sent;
      next += period;
    }
    if (link.wait(std::chrono::microseconds(200))) {
      inbox.clear();
      link.poll(inbox);
      const double at = now_s();
      for (const auto& q : inbox.queues) queue_ms.push_back((at - q.sent_at) * 1e3);
    }
    if (sent >= count && now_s() > next + 5.0) break;  // queues lost? report what arrived
  }
  for (double v : queue_ms) std::printf("%.6f\n", v);
  return 0;
}

int planner_side(const char* self, int domain, int count, double period) {
  dds::CycloneTransport ground(dds::Endpoints::planner(), {static_cast<std::uint32_t>(domain), ""});
  dds::ChildProcess agent(
      {self, "--agent", std::to_string(domain), std::to_string(count), std::to_string(period)});
  if (!matched(ground, dds::Topic::task_queue)) return 2;
  std::vector<double> beacon_ms;
  dds::Inbox inbox;
  double next = now_s();
  int sent = 0;
  const double until = now_s() + 60;
  while ((sent < count || static_cast<int>(beacon_ms.size()) < count) && now_s() < until) {
    if (sent < count && now_s() >= next) {
      agent::TaskQueue q = queue_of(static_cast<std::uint64_t>(sent + 1));
      q.sent_at = now_s();
      ground.send(q);
      ++sent;
      next += period;
    }
    if (ground.wait(std::chrono::microseconds(200))) {
      inbox.clear();
      ground.poll(inbox);
      const double at = now_s();
      for (const auto& b : inbox.beacons) beacon_ms.push_back((at - b.time) * 1e3);
    }
    if (sent >= count && now_s() > next + 5.0) break;
  }
  std::vector<double> queue_ms;
  const double end = now_s() + 30;
  while (!agent.poll_exit() && now_s() < end) {
    for (const auto& line : agent.read_lines()) queue_ms.push_back(std::atof(line.c_str()));
    std::this_thread::sleep_for(5ms);
  }
  for (const auto& line : agent.read_lines()) queue_ms.push_back(std::atof(line.c_str()));
  std::printf("loopback, two processes, %d messages each way, one every %.1f ms\n", count,
              period * 1e3);
  report("beacon -> planner", beacon_ms);
  report("queue (10 steps) -> agent", queue_ms);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (std::getenv("CYCLONEDDS_URI") == nullptr)
    setenv("CYCLONEDDS_URI", dds::loopback_config(8).c_str(), 1);
  if (argc == 5 && std::string(argv[1]) == "--agent")
    return agent_side(std::atoi(argv[2]), std::atoi(argv[3]), std::atof(argv[4]));
  const int count = argc > 1 ? std::atoi(argv[1]) : 2000;
  const double period = (argc > 2 ? std::atof(argv[2]) : 2.0) / 1e3;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  return planner_side(self.c_str(), 150 + getpid() % 50, count, period);
}
