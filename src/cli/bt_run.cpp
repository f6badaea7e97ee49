// `linecrew bt run TREE.xml --script SCRIPT.json [--ticks N]`: dry run with scripted leaves.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "commands.hpp"
#include "linecrew/bt/dry_run.hpp"
#include "linecrew/bt/load_error.hpp"
#include "linecrew/io/output.hpp"
#include "linecrew/io/terminal_text.hpp"

namespace linecrew::cli {

namespace {
/// The largest --ticks accepted: records are streamed, so this bounds the run time only.
constexpr std::uint64_t kMaxTicks = 10'000'000;

struct BtRunOptions {
  std::string tree;
  std::string script;
  std::string ticks;  ///< as typed: validated by parse_ticks (CLI11 would wrap "-1")
};

/// The tick count, or nullopt when --ticks is absent; throws CLI::ValidationError.
std::optional<std::uint64_t> parse_ticks(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || value < 1 || value > kMaxTicks) {
    throw CLI::ValidationError("--ticks", "must be a whole number from 1 to " +
                                              std::to_string(kMaxTicks) + ", got '" + text + "'");
  }
  return value;
}

/// Blackboard writes for ticks the run never reached would be lost silently: say so.
void warn_unapplied_writes(const bt::DryRunScript& script, std::uint64_t ticks_done) {
  for (std::size_t i = 0; i < script.blackboard.size(); ++i) {
    const bt::BlackboardWrite& w = script.blackboard[i];
    if (w.tick > ticks_done) {
      std::cerr << "warning: " << script.source << ": /blackboard/" << i << ": tick " << w.tick
                << " was not reached (the run ended after tick " << ticks_done
                << "); the write of '" << w.key << "' was not applied\n";
    }
  }
}

int run_bt(const BtRunOptions& options, std::optional<std::uint64_t> ticks) {
  try {
    bt::DryRun run(bt::Factory{}, bt::DryRunScript::parse_file(options.script));
    run.load_file(options.tree);
    // One line per tick, written as soon as the tick is done; a full disk or a closed pipe
    // stops the run at the next record (exit 2 with the system's reason, as every command).
    io::Output out("-");
    const std::uint64_t done = run.run(ticks, [&out](const bt::TickRecord& record) {
      out.write(record.to_json_line() + '\n');
      out.stream().flush();
    });
    out.commit();
    warn_unapplied_writes(run.script(), done);
    return kOk;
  } catch (const io::OutputError& e) {
    std::cerr << "error: " << io::terminal_safe(e.what()) << '\n';
  } catch (const bt::LoadError& e) {
    std::cerr << "error: " << e.what() << '\n';
  } catch (const bt::ScriptError& e) {
    std::cerr << "error: " << e.what() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "error: " << options.tree << ": " << e.what() << '\n';
  }
  return kBadInput;
}
}  // namespace

void add_bt_command(CLI::App& app, int& exit_code) {
  CLI::App* bt = app.add_subcommand("bt", "Behavior-tree tools");
  bt->require_subcommand(1);
  CLI::App* run = bt->add_subcommand(
      "run", "Tick a tree whose unregistered leaves are scripted; one JSON line per root tick");
  auto options = std::make_shared<BtRunOptions>();
  run->add_option("TREE", options->tree, "BehaviorTree.CPP v4 XML file")->required();
  run->add_option("--script", options->script, "JSON script of the leaves")->required();
  run->add_option("--ticks", options->ticks,
                  "number of root ticks, 1 to 10000000 (default: until the root is not "
                  "RUNNING, at most 1000)");
  run->callback(
      [options, &exit_code] { exit_code = run_bt(*options, parse_ticks(options->ticks)); });
}

}  // namespace linecrew::cli
