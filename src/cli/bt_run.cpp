// `linecrew bt run TREE.xml --script SCRIPT.json [--ticks N]`: dry run with scripted leaves.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "linecrew/bt/dry_run.hpp"
#include "linecrew/bt/load_error.hpp"

namespace linecrew::cli {

namespace {
struct BtRunOptions {
  std::string tree;
  std::string script;
  std::optional<std::uint64_t> ticks;
};

int run_bt(const BtRunOptions& options) {
  try {
    bt::DryRun run(bt::Factory{}, bt::DryRunScript::parse_file(options.script));
    run.load_file(options.tree);
    for (const bt::TickRecord& record : run.run(options.ticks)) {
      std::cout << record.to_json_line() << '\n';
    }
    std::cout.flush();
    return 0;
  } catch (const bt::LoadError& e) {
    std::cerr << "linecrew bt run: " << e.what() << '\n';
  } catch (const bt::ScriptError& e) {
    std::cerr << "linecrew bt run: " << e.what() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "linecrew bt run: " << options.tree << ": " << e.what() << '\n';
  }
  return 2;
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
                  "number of root ticks (default: until the root is not RUNNING, at most 1000)");
  run->callback([options, &exit_code] { exit_code = run_bt(*options); });
}

}  // namespace linecrew::cli
