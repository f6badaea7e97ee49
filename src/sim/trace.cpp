// Deterministic JSON-lines formatting and the stock sinks.
#include "linecrew/sim/trace.hpp"

#include <charconv>
#include <cmath>
#include <ostream>
#include <stdexcept>
#include <string>

namespace linecrew::sim {

void StreamTraceSink::write_line(std::string_view line) {
  out_->write(line.data(), static_cast<std::streamsize>(line.size()));
  out_->put('\n');
}

void StringTraceSink::write_line(std::string_view line) {
  text_.append(line);
  text_.push_back('\n');
}

void HashTraceSink::write_line(std::string_view line) {
  auto mix = [this](unsigned char c) {
    hash_ ^= c;
    hash_ *= 0x100000001b3ULL;
  };
  for (char c : line) mix(static_cast<unsigned char>(c));
  mix('\n');
  ++lines_;
}

void TraceLine::append_number(std::string& out, double value) {
  // Inputs are bounded (io/limits.hpp, checked at load and by io::check_scenario), so every
  // number a mission derives is finite; a non-finite one is a defect, never written as null.
  if (!std::isfinite(value)) {
    throw std::logic_error("trace: non-finite number " +
                           std::string(std::isnan(value) ? "nan"
                                       : value > 0       ? "inf"
                                                         : "-inf") +
                           " after \"" + out.substr(out.size() > 60 ? out.size() - 60 : 0) +
                           "\" (a defect: please report it)");
  }
  if (value == 0.0) value = 0.0;  // no "-0"
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void TraceLine::append_string(std::string& out, std::string_view value) {
  out.push_back('"');
  for (char c : value) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          static const char* hex = "0123456789abcdef";
          out += "\\u00";
          out.push_back(hex[(c >> 4) & 0xf]);
          out.push_back(hex[c & 0xf]);
        } else {
          out.push_back(c);
        }
    }
  }
  out.push_back('"');
}

double round6(double v) {
  return std::round(v * 1e6) / 1e6;
}
double round3(double v) {
  return std::round(v * 1e3) / 1e3;
}

TraceLine::TraceLine(double time, std::string_view type) {
  text_.reserve(96);
  text_ += "{\"t\":";
  append_number(text_, round6(time));
  text_ += ",\"type\":";
  append_string(text_, type);
}

void TraceLine::begin_member(std::string_view name) {
  text_.push_back(',');
  append_string(text_, name);
  text_.push_back(':');
}

TraceLine& TraceLine::field(std::string_view name, std::string_view value) {
  begin_member(name);
  append_string(text_, value);
  return *this;
}

TraceLine& TraceLine::field(std::string_view name, double value) {
  begin_member(name);
  append_number(text_, value);
  return *this;
}

TraceLine& TraceLine::field(std::string_view name, std::int64_t value) {
  begin_member(name);
  text_ += std::to_string(value);
  return *this;
}

TraceLine& TraceLine::field(std::string_view name, std::uint64_t value) {
  begin_member(name);
  text_ += std::to_string(value);
  return *this;
}

TraceLine& TraceLine::field(std::string_view name, bool value) {
  begin_member(name);
  text_ += value ? "true" : "false";
  return *this;
}

TraceLine& TraceLine::vec3(std::string_view name, double x, double y, double z) {
  begin_member(name);
  text_.push_back('[');
  append_number(text_, x);
  text_.push_back(',');
  append_number(text_, y);
  text_.push_back(',');
  append_number(text_, z);
  text_.push_back(']');
  return *this;
}

TraceLine& TraceLine::raw(std::string_view name, std::string_view json) {
  begin_member(name);
  text_.append(json);
  return *this;
}

std::string TraceLine::finish() && {
  text_.push_back('}');
  return std::move(text_);
}

}  // namespace linecrew::sim
