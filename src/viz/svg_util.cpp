// Locale-free formatting and escaping shared by the SVG writers.
#include "svg_util.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>

#include "linecrew/io/utf8.hpp"

namespace linecrew::viz::detail {

std::string num(double value, int decimals) {
  if (!std::isfinite(value)) value = 0.0;
  std::array<char, 400> buffer{};  // fixed notation of any finite double with 2 decimals fits
  auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                              std::chars_format::fixed, decimals);
  if (result.ec != std::errc()) {  // more decimals than the buffer holds: shortest text instead
    result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  }
  std::string out(buffer.data(), result.ptr);
  // A tiny negative rounds to "-0.00"; print it as zero so equal pictures have equal bytes.
  if (!out.empty() && out[0] == '-' && out.find_first_not_of("-0.") == std::string::npos) {
    out.erase(0, 1);
  }
  return out;
}

namespace {
// U+FFFD REPLACEMENT CHARACTER, for what XML 1.0 cannot carry.
constexpr std::string_view kReplacement = "\xEF\xBF\xBD";

// XML 1.0 Char: #x9 | #xA | #xD | [#x20-#xD7FF] | [#xE000-#xFFFD] | [#x10000-#x10FFFF].
bool xml_char(std::uint32_t cp) {
  return cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) ||
         (cp >= 0xE000 && cp <= 0xFFFD) || (cp >= 0x10000 && cp <= 0x10FFFF);
}
}  // namespace

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const io::Utf8Char c = io::decode_utf8(text, i);
    if (c.length == 0) {  // not UTF-8: one replacement per bad byte
      out += kReplacement;
      ++i;
      continue;
    }
    switch (c.code_point) {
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
      case '\r':
        out += "&#13;";  // kept: a raw CR would be normalised away by XML parsers
        break;
      default:
        if (xml_char(c.code_point)) {
          out += text.substr(i, c.length);
        } else {
          out += kReplacement;  // other C0 controls, U+FFFE, U+FFFF
        }
    }
    i += c.length;
  }
  return out;
}

std::vector<double> axis_ticks(double t0, double t1, double step, int max_ticks) {
  std::vector<double> ticks;
  if (!(step > 0.0) || !std::isfinite(t0) || !std::isfinite(t1)) return ticks;
  const double first = std::ceil(t0 / step - 1e-9);
  // Bounded by count, not by k * step <= t1: once k is beyond 2^53, k + 1 == k.
  const int limit = 2 * std::max(1, max_ticks) + 2;
  for (int i = 0; i < limit; ++i) {
    const double t = (first + i) * step;
    if (t > t1 + 1e-9 * step) break;
    if (!ticks.empty() && !(t > ticks.back())) break;  // no progress at this magnitude
    ticks.push_back(t);
  }
  return ticks;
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
