// libFuzzer target: the CLI's option parsing. The input is an argv, arguments separated by NUL
// bytes (seed corpus corpus/cli). The app is the tool's own (cli::configure_app); the main app's
// parse-complete callback, which CLI11 runs after every option is converted and validated and
// before any subcommand's callback, stops there, so nothing heavy runs (replacing the commands'
// callbacks would free the option storage they own). Nothing may throw but CLI11's
// ParseError; every numeric option a successful parse accepted is finite and within its stated
// range; an argv whose first word is not a command is reported by cli::unknown_command.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "app.hpp"

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "property violated: %s\n", what.c_str());
    std::abort();
  }
}

/// Thrown once parsing and validation are complete, before any subcommand runs.
struct Parsed {};

struct Range {
  const char* command;
  const char* option;
  double lo, hi;
};

// The ranges the options' help and docs promise (src/cli/*.cpp).
constexpr Range kRanges[] = {
    {"simulate", "--dt", 0.001, 10.0},
    {"simulate", "--max-time", 1.0, 1e9},
    {"simulate", "--fault-horizon", 2.0, 1e9},
    {"plan", "--time-limit", 0.0, 1e9},
    {"plan", "--gap", 0.0, 1e6},
    {"plan", "--node-limit", 0.0, 1e15},
    {"generate", "--uavs", 1.0, 10000.0},
    {"generate", "--tasks", 1.0, 1e6},
    {"generate", "--arrival-spread", 0.0, 1e9},
    {"gantt", "--width", 40.0, 1000.0},
    {"map", "--width", 300.0, 10000.0},
};

void check_ranges(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) {
    for (const Range& r : kRanges) {
      if (sub->get_name() != r.command) continue;
      const CLI::Option* option = sub->get_option_no_throw(r.option);
      if (option == nullptr || option->count() == 0) continue;
      const double value = option->as<double>();
      require(std::isfinite(value) && value >= r.lo && value <= r.hi,
              std::string(r.command) + " " + r.option + " accepted " + std::to_string(value));
    }
    if (sub->get_name() == "simulate" && sub->get_option("--seed")->count() > 0)
      require(sub->get_option("--random-faults")->count() > 0, "--seed without --random-faults");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  std::vector<std::string> words{"linecrew"};
  std::string word;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      words.push_back(word);
      word.clear();
    } else {
      word += static_cast<char>(data[i]);
    }
  }
  words.push_back(word);
  if (words.size() > 33) return 0;
  std::vector<const char*> argv;
  for (const auto& w : words) argv.push_back(w.c_str());
  const int argc = static_cast<int>(argv.size());

  CLI::App app{"linecrew"};
  int exit_code = 0;
  linecrew::cli::configure_app(app, exit_code);
  app.parse_complete_callback([&app] {
    check_ranges(app);
    throw Parsed{};
  });
  const auto unknown = linecrew::cli::unknown_command(app, argc, argv.data());
  if (!unknown && argc > 1 && !words[1].empty() && words[1][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
      known = known || sub->check_name(words[1]);
    require(known, "first word \"" + words[1] + "\" is not a command yet not reported");
  }
  try {
    app.parse(argc, argv.data());
    require(false, "parse returned without the parse-complete callback");
  } catch (const Parsed&) {
  } catch (const CLI::ParseError& e) {
    std::ostringstream out, err;
    (void)app.exit(e, out, err);
  }
  return 0;
}
