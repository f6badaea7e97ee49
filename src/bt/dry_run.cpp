// Dry run with scripted leaves (linecrew bt run).
#include "linecrew/bt/dry_run.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "linecrew/bt/actions/condition_node.hpp"
#include "linecrew/bt/actions/stateful_action_node.hpp"

namespace linecrew::bt {

namespace {
using Sink = std::vector<ScriptEvent>;

Status next_status(const LeafScript& script, std::size_t& cursor) {
  const Status s = script.returns[std::min(cursor, script.returns.size() - 1)];
  if (cursor < script.returns.size()) ++cursor;
  return s;
}

class ScriptedAction final : public StatefulActionNode {
 public:
  ScriptedAction(const NodeConfig& config, LeafScript script, std::shared_ptr<Sink> sink)
      : StatefulActionNode(config), script_(std::move(script)), sink_(std::move(sink)) {}

 protected:
  Status on_start() override { return record("start"); }
  Status on_running() override { return record("run"); }
  void on_halted() override { sink_->push_back(ScriptEvent{name(), "halt", std::nullopt}); }

 private:
  Status record(const char* event) {
    const Status s = next_status(script_, cursor_);
    sink_->push_back(ScriptEvent{name(), event, s});
    return s;
  }
  LeafScript script_;
  std::shared_ptr<Sink> sink_;
  std::size_t cursor_ = 0;
};

class ScriptedCondition final : public ConditionNode {
 public:
  ScriptedCondition(const NodeConfig& config, LeafScript script, std::shared_ptr<Sink> sink)
      : ConditionNode(config), script_(std::move(script)), sink_(std::move(sink)) {}

 protected:
  Status tick() override {
    const Status s = next_status(script_, cursor_);
    sink_->push_back(ScriptEvent{name(), "cond", s});
    return s;
  }

 private:
  LeafScript script_;
  std::shared_ptr<Sink> sink_;
  std::size_t cursor_ = 0;
};

std::string json_quote(std::string_view s) {
  return nlohmann::json(std::string(s)).dump();
}
}  // namespace

DryRunScript DryRunScript::parse(std::string_view json, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    throw ScriptError(source + ": invalid JSON: " + e.what());
  }
  if (!j.is_object()) throw ScriptError(source + ": the script must be a JSON object");
  DryRunScript script;
  for (const auto& [key, value] : j.items()) {
    if (key == "blackboard") {
      if (!value.is_array()) throw ScriptError(source + ": \"blackboard\" must be an array");
      for (const auto& w : value) {
        if (!w.is_object() || !w.contains("tick") || !w.contains("key") || !w.contains("value") ||
            !w["tick"].is_number_unsigned() || !w["key"].is_string()) {
          throw ScriptError(source +
                            ": each blackboard entry needs \"tick\" (>= 1), \"key\" (string) "
                            "and \"value\": " +
                            w.dump());
        }
        BlackboardWrite write;
        write.tick = w["tick"].get<std::uint64_t>();
        write.key = w["key"].get<std::string>();
        write.value = w["value"].is_string() ? w["value"].get<std::string>() : w["value"].dump();
        script.blackboard.push_back(std::move(write));
      }
      continue;
    }
    const std::string where = source + ": leaf \"" + key + "\"";
    if (!value.is_object()) throw ScriptError(where + ": must be an object");
    LeafScript leaf;
    const std::string kind = value.value("kind", std::string("action"));
    if (kind != "action" && kind != "condition") {
      throw ScriptError(where + ": \"kind\" must be \"action\" or \"condition\"");
    }
    leaf.condition = kind == "condition";
    if (!value.contains("returns") || !value["returns"].is_array() || value["returns"].empty()) {
      throw ScriptError(where + ": \"returns\" must be a non-empty array of statuses");
    }
    for (const auto& r : value["returns"]) {
      std::optional<Status> s =
          r.is_string() ? status_from_string(r.get<std::string>()) : std::nullopt;
      const bool ok = s && (*s == Status::Success || *s == Status::Failure ||
                            (*s == Status::Running && !leaf.condition));
      if (!ok) {
        throw ScriptError(where + ": invalid status " + r.dump() +
                          (leaf.condition ? " (conditions: SUCCESS or FAILURE)"
                                          : " (actions: RUNNING, SUCCESS or FAILURE)"));
      }
      leaf.returns.push_back(*s);
    }
    script.leaves.emplace(key, std::move(leaf));
  }
  return script;
}

DryRunScript DryRunScript::parse_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScriptError(path.string() + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string());
}

std::string TickRecord::to_json_line() const {
  std::string out = "{\"tick\": " + std::to_string(tick) +
                    ", \"root\": " + json_quote(to_string(root)) + ", \"events\": [";
  for (std::size_t i = 0; i < events.size(); ++i) {
    const ScriptEvent& e = events[i];
    if (i > 0) out += ", ";
    out += "{\"node\": " + json_quote(e.node) + ", \"event\": " + json_quote(e.event);
    if (e.status) out += ", \"status\": " + json_quote(to_string(*e.status));
    out += "}";
  }
  out += "]}";
  return out;
}

std::vector<std::string> TickRecord::event_strings() const {
  std::vector<std::string> out;
  for (const ScriptEvent& e : events) {
    std::string s(e.node);
    s.push_back(':');
    s.append(e.event);
    if (e.status) {
      s.push_back(':');
      s.append(to_string(*e.status));
    }
    out.push_back(std::move(s));
  }
  return out;
}

DryRun::DryRun(Factory factory, DryRunScript script)
    : factory_(std::move(factory)),
      script_(std::move(script)),
      sink_(std::make_shared<std::vector<ScriptEvent>>()) {
  factory_.set_unregistered_leaf_builder(
      [this](const NodeConfig& config) -> std::unique_ptr<TreeNode> {
        auto it = script_.leaves.find(config.name);
        if (it == script_.leaves.end()) {
          throw std::runtime_error("leaf '" + config.name +
                                   "' has an unregistered type and is not in the script");
        }
        if (it->second.condition) {
          return std::make_unique<ScriptedCondition>(config, it->second, sink_);
        }
        return std::make_unique<ScriptedAction>(config, it->second, sink_);
      });
}

void DryRun::load_text(std::string_view xml, std::string source) {
  tree_ = std::make_unique<Tree>(factory_.create_tree_from_text(xml, nullptr, std::move(source)));
}

void DryRun::load_file(const std::filesystem::path& path) {
  tree_ = std::make_unique<Tree>(factory_.create_tree_from_file(path));
}

Tree& DryRun::tree() {
  if (!tree_) throw std::logic_error("DryRun: no tree loaded");
  return *tree_;
}

TickRecord DryRun::tick() {
  Tree& t = tree();
  const std::uint64_t number = t.tick_count() + 1;
  for (const BlackboardWrite& w : script_.blackboard) {
    if (w.tick == number) t.root_blackboard()->set(w.key, w.value);
  }
  sink_->clear();
  TickRecord record;
  record.root = t.tick_once();
  record.tick = number;
  record.events = *sink_;
  return record;
}

std::vector<TickRecord> DryRun::run(std::optional<std::uint64_t> max_ticks) {
  std::vector<TickRecord> out;
  const std::uint64_t limit = max_ticks.value_or(1000);
  for (std::uint64_t i = 0; i < limit; ++i) {
    out.push_back(tick());
    if (!max_ticks && out.back().root != Status::Running) break;
  }
  return out;
}

}  // namespace linecrew::bt
