// The `linecrew` application (see app.hpp).
#include "app.hpp"

#include <sstream>
#include <vector>

#include "commands.hpp"
#include "common.hpp"

namespace linecrew::cli {
namespace {

// terminal_safe() of each line of `text`, keeping its line breaks (CLI11's messages quote the
// user's arguments and span lines).
std::string safe_lines(const std::string& text) {
  std::string out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    out += io::terminal_safe(std::string_view(text).substr(begin, end - begin));
    if (end < text.size()) out += '\n';
    begin = end + 1;
  }
  return out;
}

std::vector<const CLI::App*> commands_of(const CLI::App& level) {
  return level.get_subcommands([](const CLI::App*) { return true; });
}

}  // namespace

void configure_app(CLI::App& app, int& exit_code) {
  app.require_subcommand(1);
  add_validate_command(app, exit_code);
  add_bt_command(app, exit_code);
  add_gantt_command(app, exit_code);
  add_map_command(app, exit_code);
  add_plan_command(app, exit_code);
  add_generate_command(app, exit_code);
  add_simulate_command(app, exit_code);
  add_view_command(app, exit_code);
}

std::optional<std::string> unknown_command(const CLI::App& app, int argc, const char* const* argv) {
  const CLI::App* level = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string token = argv[i] == nullptr ? "" : argv[i];
    if (token.empty() || token[0] == '-') return std::nullopt;  // options: CLI11's business
    const std::vector<const CLI::App*> commands = commands_of(*level);
    if (commands.empty()) return std::nullopt;
    const CLI::App* next = nullptr;
    for (const CLI::App* command : commands) {
      if (command->check_name(token)) next = command;
    }
    if (next == nullptr) {
      // A level that takes positional arguments may be given one here.
      if (!level->get_options([](const CLI::Option* o) { return o->get_positional(); }).empty())
        return std::nullopt;
      std::string names;
      for (const CLI::App* command : commands)
        names += (names.empty() ? "" : ", ") + command->get_name();
      const std::string of = level == &app ? "" : " of \"" + level->get_name() + "\"";
      return "unknown command \"" + token + "\"" + of + " (commands: " + names + ")";
    }
    level = next;
  }
  return std::nullopt;
}

int run_app(CLI::App& app, const int& exit_code, int argc, const char* const* argv,
            std::ostream& out, std::ostream& err) {
  if (const auto message = unknown_command(app, argc, argv)) {
    print_error(err, *message);
    err << "Run with --help for the list of commands.\n";
    return kBadInput;
  }
  int code = kOk;
  std::string help;  // our own text, printed as is
  try {
    app.parse(argc, argv);
    code = exit_code;
  } catch (const CLI::ParseError& e) {
    std::ostringstream parse_out, parse_err;
    code = app.exit(e, parse_out, parse_err) == 0 ? int{kOk} : int{kBadInput};
    help = parse_out.str();
    err << safe_lines(parse_err.str());
  } catch (const std::exception& e) {
    // Last resort: a failure no subcommand anticipated is reported, never a crash.
    err << "linecrew: internal error: " << io::terminal_safe(e.what()) << '\n';
    return kInternalError;
  }
  try {
    if (&out == &std::cout) {
      if (!help.empty()) io::write_output("-", help);  // checked, with the system's reason
      io::flush_standard_output();  // whatever a command wrote to std::cout directly
    } else if (!(out << help).flush()) {
      throw io::OutputError("-", "cannot write");
    }
  } catch (const io::OutputError& e) {
    print_error(err, e.what());
    return kBadInput;
  }
  return code;
}

}  // namespace linecrew::cli
