// Locale-free formatting and escaping shared by the SVG writers.
#include "svg_util.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace linecrew::viz::detail {

std::string num(double value, int decimals) {
  if (!std::isfinite(value)) value = 0.0;
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::fixed, decimals);
  std::string out(buffer.data(), result.ptr);
  // A tiny negative rounds to "-0.00"; print it as zero so equal pictures have equal bytes.
  if (!out.empty() && out[0] == '-' && out.find_first_not_of("-0.") == std::string::npos) {
    out.erase(0, 1);
  }
  return out;
}

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') break;
        out += c;
    }
  }
  return out;
}

double nice_step(double span, int max_ticks) {
  if (!(span > 0.0) || max_ticks < 1) return 1.0;
  const double raw = span / max_ticks;
  double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (;;) {
    for (const double m : {1.0, 2.0, 5.0}) {
      if (m * magnitude >= raw * (1.0 - 1e-9)) return m * magnitude;
    }
    magnitude *= 10.0;
  }
}

double time_step(double span, int max_ticks) {
  if (span <= 600.0) return nice_step(span, max_ticks);
  static constexpr std::array<double, 12> kSteps = {30,   60,   120,  300,   600,   900,
                                                    1800, 3600, 7200, 10800, 21600, 43200};
  const double raw = span / std::max(1, max_ticks);
  for (const double s : kSteps) {
    if (s >= raw) return s;
  }
  return nice_step(span, max_ticks);
}

std::string time_label(double seconds, double step, bool clock) {
  if (!clock) {
    const int decimals = step >= 1.0 ? 0 : (step >= 0.1 ? 1 : 2);
    return num(seconds, decimals);
  }
  const bool negative = seconds < 0;
  long total = std::lround(std::fabs(seconds));
  const long h = total / 3600;
  const long m = (total / 60) % 60;
  const long s = total % 60;
  auto two = [](long v) {
    std::string digits = std::to_string(v);
    if (v < 10) digits.insert(digits.begin(), '0');
    return digits;
  };
  std::string out = negative ? "-" : "";
  if (h > 0)
    out += std::to_string(h) + ":" + two(m) + ":" + two(s);
  else
    out += std::to_string(m) + ":" + two(s);
  return out;
}

std::string_view path_colour(std::size_t index) {
  constexpr std::array<std::string_view, 7> kPalette = {kBlue,   kVermillion, kGreen, kPurple,
                                                        kOrange, kSkyBlue,    kBlack};
  return kPalette[index % kPalette.size()];
}

double text_width(std::string_view text, double font_size) {
  return 0.62 * font_size * static_cast<double>(text.size());
}

}  // namespace linecrew::viz::detail
