// Dry run with scripted leaves (linecrew bt run).
#include "linecrew/bt/dry_run.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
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

namespace {
/// A JSON pointer token, escaped by nlohmann (RFC 6901: "~" -> "~0", "/" -> "~1").
std::string pointer_token(std::string_view key) {
  return (nlohmann::json::json_pointer() / std::string(key)).to_string().substr(1);
}

struct ScriptParser {
  const std::string& source;

  [[noreturn]] void fail(const std::string& pointer, const std::string& reason) const {
    throw ScriptError(source + ": " + (pointer.empty() ? "/" : pointer) + ": " + reason);
  }

  void only_fields(const nlohmann::json& object, const std::string& pointer,
                   std::initializer_list<std::string_view> known) const {
    for (const auto& [field, value] : object.items()) {
      if (std::find(known.begin(), known.end(), field) != known.end()) continue;
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      fail(pointer + "/" + pointer_token(field), "unknown field (known: " + list + ")");
    }
  }

  BlackboardWrite write(const nlohmann::json& w, const std::string& pointer) const {
    if (!w.is_object()) fail(pointer, "must be an object {\"tick\", \"key\", \"value\"}");
    only_fields(w, pointer, {"tick", "key", "value"});
    if (!w.contains("tick")) fail(pointer, "missing field \"tick\"");
    if (!w.contains("key")) fail(pointer, "missing field \"key\"");
    if (!w.contains("value")) fail(pointer, "missing field \"value\"");
    const auto& tick = w["tick"];
    if (!tick.is_number_integer() || (tick.is_number_unsigned() ? tick.get<std::uint64_t>() == 0
                                                                : tick.get<std::int64_t>() < 1)) {
      fail(pointer + "/tick", "must be an integer >= 1 (the root tick before which it is written)");
    }
    if (!w["key"].is_string() || w["key"].get<std::string>().empty()) {
      fail(pointer + "/key", "must be a non-empty string");
    }
    BlackboardWrite out;
    out.tick = tick.get<std::uint64_t>();
    out.key = w["key"].get<std::string>();
    out.value = w["value"].is_string() ? w["value"].get<std::string>() : w["value"].dump();
    return out;
  }

  LeafScript leaf(const nlohmann::json& value, const std::string& pointer) const {
    if (!value.is_object()) fail(pointer, "a scripted leaf must be an object");
    only_fields(value, pointer, {"kind", "returns"});
    LeafScript out;
    if (value.contains("kind")) {
      const auto& kind = value["kind"];
      if (!kind.is_string() || (kind != "action" && kind != "condition")) {
        fail(pointer + "/kind", "must be \"action\" or \"condition\"");
      }
      out.condition = kind == "condition";
    }
    if (!value.contains("returns")) fail(pointer, "missing field \"returns\"");
    const auto& returns = value["returns"];
    if (!returns.is_array() || returns.empty()) {
      fail(pointer + "/returns", "must be a non-empty array of statuses");
    }
    for (std::size_t i = 0; i < returns.size(); ++i) {
      const auto& r = returns[i];
      std::optional<Status> st =
          r.is_string() ? status_from_string(r.get<std::string>()) : std::nullopt;
      const bool ok = st && (*st == Status::Success || *st == Status::Failure ||
                             (*st == Status::Running && !out.condition));
      if (!ok) {
        fail(pointer + "/returns/" + std::to_string(i),
             "invalid status " + r.dump() +
                 (out.condition ? " (conditions: SUCCESS or FAILURE)"
                                : " (actions: RUNNING, SUCCESS or FAILURE)"));
      }
      out.returns.push_back(*st);
    }
    return out;
  }
};
}  // namespace

DryRunScript DryRunScript::parse(std::string_view json, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    throw ScriptError(source + ": invalid JSON: " + e.what());
  }
  const ScriptParser parser{source};
  if (!j.is_object()) parser.fail("", "the script must be a JSON object");
  DryRunScript script;
  script.source = source;
  for (const auto& [key, value] : j.items()) {
    std::string pointer(1, '/');  // (append: GCC 12 warns falsely on "/" + string)
    pointer += pointer_token(key);
    if (key == "blackboard") {
      if (!value.is_array()) parser.fail(pointer, "must be an array of {tick, key, value}");
      for (std::size_t i = 0; i < value.size(); ++i) {
        script.blackboard.push_back(parser.write(value[i], pointer + "/" + std::to_string(i)));
      }
    } else if (key == "tick_ms") {
      if (!value.is_number() || !(value.get<double>() >= 0.0) ||
          !std::isfinite(value.get<double>())) {
        parser.fail(pointer, "must be a finite number of milliseconds >= 0");
      }
      script.tick_ms = value.get<double>();
    } else {
      script.leaves.emplace(key, parser.leaf(value, pointer));
    }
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
        used_.insert(it->first);
        if (it->second.condition) {
          return std::make_unique<ScriptedCondition>(config, it->second, sink_);
        }
        return std::make_unique<ScriptedAction>(config, it->second, sink_);
      });
}

void DryRun::check_all_leaves_used() const {
  for (const auto& [name, leaf] : script_.leaves) {
    if (used_.count(name) == 0) {
      std::string pointer(1, '/');
      pointer += pointer_token(name);
      throw ScriptError(script_.source + ": " + pointer +
                        ": no leaf of the tree is scripted by this name (scripted leaves are the "
                        "unregistered ones, named by their name or type)");
    }
  }
}

void DryRun::load_text(std::string_view xml, std::string source) {
  used_.clear();
  tree_ = std::make_unique<Tree>(factory_.create_tree_from_text(xml, nullptr, std::move(source)));
  check_all_leaves_used();
}

void DryRun::load_file(const std::filesystem::path& path) {
  used_.clear();
  tree_ = std::make_unique<Tree>(factory_.create_tree_from_file(path));
  check_all_leaves_used();
}

Tree& DryRun::tree() {
  if (!tree_) throw std::logic_error("DryRun: no tree loaded");
  return *tree_;
}

TickRecord DryRun::tick() {
  Tree& t = tree();
  const std::uint64_t number = t.tick_count() + 1;
  if (script_.tick_ms) {
    t.clock().set_time(static_cast<double>(number - 1) * *script_.tick_ms / 1000.0);
  }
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

std::uint64_t DryRun::run(std::optional<std::uint64_t> max_ticks, const RecordSink& sink) {
  const std::uint64_t limit = max_ticks.value_or(kDefaultMaxTicks);
  std::uint64_t done = 0;
  while (done < limit) {
    const TickRecord record = tick();
    ++done;
    sink(record);
    if (!max_ticks && record.root != Status::Running) break;
  }
  return done;
}

std::vector<TickRecord> DryRun::run(std::optional<std::uint64_t> max_ticks) {
  std::vector<TickRecord> out;
  run(max_ticks, [&out](const TickRecord& r) { out.push_back(r); });
  return out;
}

}  // namespace linecrew::bt
