// libFuzzer target: arbitrary bytes through the scenario loader. Anything other than an
// InputError or std::invalid_argument escaping, a crash, or a failed round trip is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "linecrew/io/json.hpp"
#include "linecrew/model/problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const nlohmann::json json = linecrew::io::parse_json_text(text);
    const linecrew::model::Scenario scenario = linecrew::io::scenario_from_json(json);
    const nlohmann::json written = linecrew::io::to_json(scenario);
    // A loaded scenario must write and reload to itself, through text as files do.
    if (!(linecrew::io::scenario_from_json(linecrew::io::parse_json_text(written.dump())) ==
          scenario))
      std::abort();
    (void)linecrew::model::lower_tasks(scenario);
  } catch (const linecrew::io::InputError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
