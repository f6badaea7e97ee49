#pragma once
/// \file Typed ports: declarations (PortInfo), string conversion (Convert<T>) and helpers.

#include <any>
#include <concepts>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <utility>
#include <vector>

#include "linecrew/bt/status.hpp"

namespace linecrew::bt {

/// Direction of a port, as in BT.CPP (InputPort, OutputPort, BidirectionalPort).
enum class PortDirection : std::uint8_t { Input, Output, InOut };

/// String -> T conversion used for XML attribute literals and string blackboard values.
/// Specialize it for user types with `static T from_string(std::string_view)` (throwing
/// std::invalid_argument on bad text).
template <class T>
struct Convert {};

/// Identity conversion.
template <>
struct Convert<std::string> {
  static std::string from_string(std::string_view text) { return std::string(text); }
};
/// Decimal integer (whole text must parse).
template <>
struct Convert<int> {
  static int from_string(std::string_view text);
};
/// Decimal integer (whole text must parse).
template <>
struct Convert<long> {
  static long from_string(std::string_view text);
};
/// Decimal integer (whole text must parse).
template <>
struct Convert<long long> {
  static long long from_string(std::string_view text);
};
/// Non-negative decimal integer.
template <>
struct Convert<unsigned> {
  static unsigned from_string(std::string_view text);
};
/// Non-negative decimal integer.
template <>
struct Convert<unsigned long> {
  static unsigned long from_string(std::string_view text);
};
/// Floating-point number.
template <>
struct Convert<double> {
  static double from_string(std::string_view text);
};
/// Floating-point number.
template <>
struct Convert<float> {
  static float from_string(std::string_view text);
};
/// "true"/"false"/"1"/"0" (also "True", "FALSE", ...).
template <>
struct Convert<bool> {
  static bool from_string(std::string_view text);
};

/// "SUCCESS", "FAILURE", "SKIPPED" or "RUNNING" (port values such as Precondition's `else`).
template <>
struct Convert<Status> {
  static Status from_string(std::string_view text);
};

/// True when Convert<T> provides from_string.
template <class T>
concept StringConvertible = requires(std::string_view s) {
  { Convert<T>::from_string(s) } -> std::convertible_to<T>;
};

/// Declaration of one port of a node type.
struct PortInfo {
  std::string name;
  PortDirection direction = PortDirection::Input;
  std::type_index type = typeid(void);
  std::optional<std::string> default_value;  ///< text as in XML: a literal or "{key}"
  std::string description;
  bool required = true;  ///< a load error when neither attribute nor default is given
  /// Converts a literal attribute to the port's type (std::any holding T); throws on bad text.
  /// Empty when T has no Convert<T>: literals are then a load error.
  std::function<std::any(std::string_view)> parse;

  /// Gives the port a default (which makes it optional).
  PortInfo with_default(std::string text) && {
    default_value = std::move(text);
    required = false;
    return std::move(*this);
  }
  /// Makes the port optional without a default.
  PortInfo optional() && {
    required = false;
    return std::move(*this);
  }
};

/// The ports of a node type.
using PortsList = std::vector<PortInfo>;

namespace detail {
template <class T>
PortInfo make_port(std::string name, PortDirection direction, std::string description) {
  PortInfo info;
  info.name = std::move(name);
  info.direction = direction;
  info.type = typeid(T);
  info.description = std::move(description);
  info.required = direction != PortDirection::Output;
  if constexpr (StringConvertible<T>) {
    info.parse = [](std::string_view text) { return std::any(T(Convert<T>::from_string(text))); };
  }
  return info;
}
}  // namespace detail

/// A required input port of type T (add `.with_default("…")` or `.optional()`).
template <class T = std::string>
PortInfo input_port(std::string name, std::string description = {}) {
  return detail::make_port<T>(std::move(name), PortDirection::Input, std::move(description));
}
/// An output port of type T (optional: writing to an unbound output is a no-op).
template <class T = std::string>
PortInfo output_port(std::string name, std::string description = {}) {
  return detail::make_port<T>(std::move(name), PortDirection::Output, std::move(description));
}
/// A bidirectional port of type T (required unless given a default).
template <class T = std::string>
PortInfo inout_port(std::string name, std::string description = {}) {
  return detail::make_port<T>(std::move(name), PortDirection::InOut, std::move(description));
}

}  // namespace linecrew::bt
