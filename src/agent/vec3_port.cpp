// "x;y;z" port literals for positions.
#include "linecrew/agent/vec3_port.hpp"

#include <array>
#include <charconv>
#include <stdexcept>
#include <string>

namespace linecrew::bt {

model::Vec3 Convert<model::Vec3>::from_string(std::string_view text) {
  std::array<double, 3> v{};
  std::size_t n = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find_first_of(";,", pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view part = text.substr(pos, end - pos);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    if (n == 3 || part.empty()) throw std::invalid_argument("not a position: " + std::string(text));
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v[n]);
    if (ec != std::errc() || ptr != part.data() + part.size()) {
      throw std::invalid_argument("not a position: " + std::string(text));
    }
    ++n;
    pos = end + 1;
  }
  if (n != 3) throw std::invalid_argument("not a position: " + std::string(text));
  return model::Vec3(v[0], v[1], v[2]);
}

}  // namespace linecrew::bt
