#pragma once
// The multi-process DDS tests: a fixture that starts the built `linecrew` nodes as child
// processes (on loopback, or in network namespaces the test creates), collects their output,
// waits for what they print, and cleans every process and namespace up by its id / name.
//
// All traffic stays on loopback (unicast to 127.0.0.1, no multicast) or inside the test's own
// namespaces (unicast to the namespaces' own addresses). The tests run only when
// LINECREW_DDS_TESTS=1 (the dds stage of .ci/run): each starts several processes for tens of
// seconds.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "linecrew/dds/cyclone_transport.hpp"
#include "linecrew/dds/process.hpp"

namespace linecrew::testing {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

inline const fs::path kTestData = fs::path(LINECREW_SOURCE_DIR) / "tests" / "dds" / "data";

inline double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The first of `candidates` that exists, or "".
inline std::string find_tool(std::initializer_list<const char*> candidates) {
  for (const char* c : candidates)
    if (fs::exists(c)) return c;
  return "";
}

/// Run a short command to completion (output discarded); its exit code.
inline int run_command(std::vector<std::string> argv) {
  dds::ChildProcess child(std::move(argv));
  const auto code = child.wait_for(10s);
  child.read_lines();
  return code.value_or(-1);
}

/// Network namespaces for one test: a "ground" namespace with a bridge (the planner's host)
/// and one namespace per UAV joined to it by a veth pair (the radio link). Deleted with the
/// object; nothing is created outside them.
class NetLab {
 public:
  /// Why namespaces cannot be used here (not root, no `ip`, `ip netns add` refused), or nullopt.
  static std::optional<std::string> unavailable() {
    if (::geteuid() != 0) return "needs root (ip netns, veth)";
    if (ip().empty()) return "no ip command (iproute2)";
    const std::string probe = "lcprobe" + std::to_string(::getpid());
    if (run_command({ip(), "netns", "add", probe}) != 0) return "ip netns add is refused here";
    run_command({ip(), "netns", "del", probe});
    return std::nullopt;
  }
  static const std::string& ip() {
    static const std::string path = find_tool({"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip"});
    return path;
  }

  explicit NetLab(int uavs) : tag_("lc" + std::to_string(::getpid() % 100000)) {
    ok_ = sh({"netns", "add", ground()}) && sh({"-n", ground(), "link", "set", "lo", "up"}) &&
          sh({"-n", ground(), "link", "add", "br0", "type", "bridge"}) &&
          sh({"-n", ground(), "addr", "add", address(0) + "/24", "dev", "br0"}) &&
          sh({"-n", ground(), "link", "set", "br0", "up"});
    for (int k = 1; ok_ && k <= uavs; ++k) {
      ok_ = sh({"netns", "add", uav_ns(k)}) && sh({"-n", uav_ns(k), "link", "set", "lo", "up"}) &&
            sh({"-n", ground(), "link", "add", ground_if(k), "type", "veth", "peer", "name",
                uav_if(k), "netns", uav_ns(k)}) &&
            sh({"-n", ground(), "link", "set", ground_if(k), "master", "br0"}) &&
            sh({"-n", ground(), "link", "set", ground_if(k), "up"}) &&
            sh({"-n", uav_ns(k), "addr", "add", address(k) + "/24", "dev", uav_if(k)}) &&
            sh({"-n", uav_ns(k), "link", "set", uav_if(k), "up"});
      uavs_ = k;
    }
  }
  ~NetLab() {
    for (int k = 1; k <= uavs_; ++k) run_command({ip(), "netns", "del", uav_ns(k)});
    run_command({ip(), "netns", "del", ground()});
  }
  bool ok() const { return ok_; }

  std::string ground() const { return tag_ + "g"; }
  std::string uav_ns(int k) const { return tag_ + "u" + std::to_string(k); }
  std::string ground_if(int k) const { return "vg" + std::to_string(k); }
  std::string uav_if(int k) const { return "vu" + std::to_string(k); }
  std::string address(int k) const { return "10.77.0." + std::to_string(k == 0 ? 1 : 10 + k); }

  /// Cyclone on the node's own interface, unicast to every address of the test network.
  std::string config(int k) const {
    std::vector<std::string> peers;
    for (int i = 0; i <= uavs_; ++i) peers.push_back(address(i));
    return dds::unicast_config(k == 0 ? "br0" : uav_if(k), peers, 8);
  }
  /// `ip netns exec NS` before a command run in namespace k (0: ground).
  std::vector<std::string> exec_prefix(int k) const {
    return {ip(), "netns", "exec", k == 0 ? ground() : uav_ns(k)};
  }

  /// The UAV's radio: `ip link set dev vuK up|down` in its namespace.
  bool set_link(int k, bool up) {
    return sh({"-n", uav_ns(k), "link", "set", "dev", uav_if(k), up ? "up" : "down"});
  }

  /// Random loss and duplication on every radio link, both ways. netem when the kernel has it,
  /// else nftables (numgen random drop / dup on each veth end's egress). Returns what was used,
  /// or nullopt when neither works here.
  std::optional<std::string> impair(int loss_percent, int duplicate_percent) {
    const std::string tc = find_tool({"/usr/sbin/tc", "/sbin/tc"});
    bool netem = !tc.empty();
    for (int k = 1; netem && k <= uavs_; ++k)
      netem = netem_on(tc, uav_ns(k), uav_if(k), loss_percent, duplicate_percent) &&
              netem_on(tc, ground(), ground_if(k), loss_percent, duplicate_percent);
    if (netem) return "tc netem";
    const std::string nft = find_tool({"/usr/sbin/nft", "/sbin/nft"});
    if (nft.empty()) return std::nullopt;
    for (int k = 1; k <= uavs_; ++k)
      if (!nft_on(nft, uav_ns(k), uav_if(k), loss_percent, duplicate_percent) ||
          !nft_on(nft, ground(), ground_if(k), loss_percent, duplicate_percent))
        return std::nullopt;
    return "nftables (numgen random drop + dup on egress)";
  }

 private:
  bool sh(std::vector<std::string> args) const {
    args.insert(args.begin(), ip());
    return run_command(std::move(args)) == 0;
  }
  static bool netem_on(const std::string& tc, const std::string& ns, const std::string& dev,
                       int loss, int dup) {
    return run_command({tc, "-n", ns, "qdisc", "add", "dev", dev, "root", "netem", "loss",
                        std::to_string(loss) + "%", "duplicate", std::to_string(dup) + "%"}) == 0;
  }
  static bool nft_on(const std::string& nft, const std::string& ns, const std::string& dev,
                     int loss, int dup) {
    const std::string table = "table netdev lcfault_" + dev + " {\n  chain egress {\n" +
                              "    type filter hook egress device \"" + dev +
                              "\" priority 0; policy accept;\n    numgen random mod 100 < " +
                              std::to_string(loss) + " drop\n    numgen random mod 100 < " +
                              std::to_string(dup) + " dup to \"" + dev + "\"\n  }\n}";
    const fs::path rules = fs::temp_directory_path() / ("lcfault-" + ns + "-" + dev + ".nft");
    std::ofstream(rules) << table << "\n";
    const int code = run_command({NetLab::ip(), "netns", "exec", ns, nft, "-f", rules.string()});
    fs::remove(rules);
    return code == 0;
  }

  std::string tag_;
  int uavs_ = 0;
  bool ok_ = false;
};

/// One node: its process and everything it printed (also in <dir>/<name>.log).
struct Node {
  std::string name;
  std::unique_ptr<dds::ChildProcess> process;
  std::vector<std::string> lines;
  std::ofstream log;
};

/// A deployment of nodes for one test.
class Deployment : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* enabled = std::getenv("LINECREW_DDS_TESTS");
    if (enabled == nullptr || std::string(enabled) != "1")
      GTEST_SKIP() << "multi-process DDS test: set LINECREW_DDS_TESTS=1 to run it (the dds "
                      "stage of .ci/run does: ctest -L dds)";
    dir = fs::path(::testing::TempDir()) /
          ("dds_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    // A domain of our own: runs of other tests or developers on this host do not meet ours.
    domain = std::to_string(1 + (::getpid() * 7 + counter()++) % 200);
  }

  void TearDown() override {
    pump();
    // A node built with the sanitizers reports there (a launch relays its children's lines); a
    // report fails the test even when the mission came out right.
    for (const auto& n : nodes_)
      for (const auto& line : n->lines)
        if (line.find("ERROR: AddressSanitizer") != std::string::npos ||
            line.find("ERROR: LeakSanitizer") != std::string::npos ||
            line.find("runtime error:") != std::string::npos)
          ADD_FAILURE() << n->name << " reported a sanitizer error: " << line;
    if (HasFailure()) {
      for (const auto& n : nodes_) {
        std::cerr << "---- last lines of " << n->name << "\n";
        const std::size_t from = n->lines.size() > 40 ? n->lines.size() - 40 : 0;
        for (std::size_t i = from; i < n->lines.size(); ++i) std::cerr << n->lines[i] << "\n";
      }
    }
    nodes_.clear();  // each child is killed by its pid and reaped
    lab.reset();
  }

  /// Start `linecrew ARGS...` as `name`, in namespace `ns` of the lab (0: ground) when there is
  /// one, else on loopback.
  Node& start(const std::string& name, std::vector<std::string> args, int ns = 0) {
    std::vector<std::string> argv;
    std::string config = dds::loopback_config(16);
    if (lab) {
      argv = lab->exec_prefix(ns);
      config = lab->config(ns);
    }
    argv.push_back(LINECREW_CLI_PATH);
    argv.insert(argv.end(), args.begin(), args.end());
    auto node = std::make_unique<Node>();
    node->name = name;
    node->log.open(dir / (name + "-" + std::to_string(nodes_.size()) + ".log"));
    node->process = std::make_unique<dds::ChildProcess>(
        argv, std::vector<std::pair<std::string, std::string>>{{"CYCLONEDDS_URI", config}});
    nodes_.push_back(std::move(node));
    return *nodes_.back();
  }

  /// `planner-node` with the test's domain, time scale, trace and JSON summary files (suffix
  /// `tag` keeps a restarted planner's files apart).
  Node& start_planner(const fs::path& scenario, double scale, std::vector<std::string> extra = {},
                      const std::string& tag = "") {
    std::vector<std::string> args{"planner-node",
                                  scenario.string(),
                                  "--domain",
                                  domain,
                                  "--time-scale",
                                  number(scale),
                                  "-o",
                                  (dir / ("trace" + tag + ".jsonl")).string(),
                                  "--summary",
                                  "--summary-file",
                                  (dir / ("summary" + tag + ".json")).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return start("planner" + tag, args, 0);
  }
  /// `agent-node` for UAV `uav`, its on-board state in <dir>/<uav>.state.
  Node& start_agent(const fs::path& scenario, const std::string& uav, double scale, int ns = 0) {
    return start(uav,
                 {"agent-node", scenario.string(), "--uav", uav, "--domain", domain, "--time-scale",
                  number(scale), "--state", (dir / (uav + ".state")).string()},
                 ns);
  }

  /// Read every node's new output.
  void pump() {
    for (auto& n : nodes_) {
      for (auto& line : n->process->read_lines()) {
        n->log << line << "\n";
        n->lines.push_back(std::move(line));
      }
      n->log.flush();
    }
  }

  /// Wait until a line of `node` (from line `from` on) matches `pattern`; the index of the
  /// line, or nullopt after `timeout` seconds.
  std::optional<std::size_t> wait_for(Node& node, const std::string& pattern, double timeout,
                                      std::size_t from = 0) {
    const std::regex re(pattern);
    const double until = seconds_now() + timeout;
    for (;;) {
      pump();
      for (std::size_t i = from; i < node.lines.size(); ++i)
        if (std::regex_search(node.lines[i], re)) return i;
      if (seconds_now() > until || node.process->poll_exit()) {
        pump();
        for (std::size_t i = from; i < node.lines.size(); ++i)
          if (std::regex_search(node.lines[i], re)) return i;
        return std::nullopt;
      }
      std::this_thread::sleep_for(20ms);
    }
  }

  /// Wait for the node to exit (pumping its output); its exit code.
  std::optional<int> wait_exit(Node& node, double timeout) {
    const double until = seconds_now() + timeout;
    while (!node.process->poll_exit() && seconds_now() < until) {
      pump();
      std::this_thread::sleep_for(20ms);
    }
    pump();
    return node.process->poll_exit();
  }

  /// SIGKILL `node` and wait until it is gone.
  void kill_node(Node& node) {
    node.process->signal(SIGKILL);
    node.process->wait_for(10s);
    pump();
  }

  /// Sleep `seconds` while reading output.
  void idle(double seconds) {
    const double until = seconds_now() + seconds;
    while (seconds_now() < until) {
      pump();
      std::this_thread::sleep_for(20ms);
    }
  }

  nlohmann::json summary(const std::string& tag = "") const {
    std::ifstream in(dir / ("summary" + tag + ".json"));
    if (!in) return nlohmann::json();
    return nlohmann::json::parse(in, nullptr, false);
  }
  std::vector<nlohmann::json> trace(const std::string& tag = "") const {
    std::vector<nlohmann::json> lines;
    std::ifstream in(dir / ("trace" + tag + ".jsonl"));
    for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
    return lines;
  }
  /// Every trigger of every replan in a trace.
  static std::multiset<std::string> triggers(const std::vector<nlohmann::json>& trace) {
    std::multiset<std::string> out;
    for (const auto& line : trace)
      if (line["type"] == "replan")
        for (const auto& t : line["triggers"]) out.insert(t.get<std::string>());
    return out;
  }

  /// Successful execute steps agents reported, per task: "task" → count (from their logs).
  std::map<std::string, int> successes() const {
    std::map<std::string, int> count;
    const std::regex re(R"(: v\d+ step \d+ execute (\S+) success)");
    for (const auto& n : nodes_)
      for (const auto& line : n->lines) {
        std::smatch m;
        if (std::regex_search(line, m, re)) ++count[m[1]];
      }
    return count;
  }

  static std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  fs::path dir;
  std::string domain;
  std::unique_ptr<NetLab> lab;

 private:
  static int& counter() {
    static int c = 0;
    return c;
  }
  std::vector<std::unique_ptr<Node>> nodes_;
};

/// Tasks of a JSON summary: task → fate.
inline std::map<std::string, std::string> fates(const nlohmann::json& summary) {
  std::map<std::string, std::string> out;
  for (const auto& t : summary["tasks"]) out[t["task"]] = t["fate"];
  return out;
}

}  // namespace linecrew::testing
