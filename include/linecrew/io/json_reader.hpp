#pragma once
/// \file A strict, pointer-tracking reader over nlohmann::json values. Every loader of
/// linecrew (scenarios, plans, fleet states, event timelines) reads through it so that all
/// errors are InputErrors naming the exact RFC 6901 pointer and why.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "linecrew/io/input_error.hpp"
#include "linecrew/model/geometry.hpp"

namespace linecrew::io {

/// `base` extended by one reference token, escaped per RFC 6901 (`~` → `~0`, `/` → `~1`).
std::string append_pointer(std::string_view base, std::string_view token);
/// `base` extended by an array index.
std::string append_pointer(std::string_view base, std::size_t index);

/// A cursor on one JSON value plus its pointer. Object cursors remember which keys were asked
/// for (present or not), so finish() can reject the rest as unknown fields and list the
/// allowed ones. Cursors are cheap values; the json they point to must outlive them.
class JsonCursor {
 public:
  explicit JsonCursor(const nlohmann::json& value, std::string pointer = "");

  const nlohmann::json& value() const { return *value_; }
  const std::string& pointer() const { return pointer_; }

  /// Throw an InputError at this value.
  [[noreturn]] void fail(const std::string& reason) const;

  // --- type checks on this value -----------------------------------------------------------
  /// Throws "expected object, got <type>" unless this is an object.
  const JsonCursor& expect_object() const;
  /// Throws "expected array, got <type>" unless this is an array.
  const JsonCursor& expect_array() const;

  // --- conversions of this value -----------------------------------------------------------
  std::string as_string() const;
  /// A non-empty string (ids, references).
  std::string as_id() const;
  bool as_bool() const;
  /// A finite number (NaN/inf cannot be written in JSON text, but can be put in a json in code).
  double as_number() const;
  double positive() const;      ///< finite and > 0
  double non_negative() const;  ///< finite and >= 0
  /// In [lo, hi]: "must be >= lo" / "must be <= hi" (bounds printed as 1e9, 0.001, ...).
  double number_in(double lo, double hi) const;
  /// In (0, hi]: "must be > 0" / "must be <= hi".
  double positive(double hi) const;
  /// In [lo, hi] with lo > 0: "must be > 0" for values <= 0, then as number_in.
  double positive(double lo, double hi) const;
  /// In [0, hi]: "must be >= 0" / "must be <= hi".
  double non_negative(double hi) const;
  /// An absolute time: within ±limits::kMaxTime (linecrew/io/limits.hpp).
  double time() const;
  /// A duration: in [0, limits::kMaxTime].
  double duration() const;
  /// A duration > 0: in (0, limits::kMaxTime].
  double positive_duration() const;
  /// An integer in [lo, hi]; integral floats such as 2.0 are accepted, as JSON Schema does.
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const;
  std::uint64_t unsigned_integer() const;
  /// `[x, y, z]`: exactly three finite numbers.
  model::Vec3 as_vec3() const;
  /// A position: as_vec3 with every coordinate within ±limits::kMaxCoordinate.
  model::Vec3 position() const;

  /// Generic conversion: T is one of std::string, bool, double, int, std::int64_t,
  /// std::uint64_t, model::Vec3.
  template <typename T>
  T as() const;

  // --- object access -----------------------------------------------------------------------
  /// True when the object has `key` (also marks the key as known).
  bool has(std::string_view key) const;
  /// The value at `key`; "missing required field" when absent.
  JsonCursor at(std::string_view key) const;
  /// The value at `key` when present.
  std::optional<JsonCursor> find(std::string_view key) const;
  /// A required object member that must itself be an object.
  JsonCursor object(std::string_view key) const;
  /// The elements of a required array member (empty arrays allowed).
  std::vector<JsonCursor> array(std::string_view key) const;
  /// The elements of an optional array member (empty when absent).
  std::vector<JsonCursor> optional_array(std::string_view key) const;
  /// The elements of this array value.
  std::vector<JsonCursor> items() const;
  /// The members of this object value, as (key, cursor) pairs in key order. Marks all known.
  std::vector<std::pair<std::string, JsonCursor>> members() const;

  template <typename T>
  T required(std::string_view key) const {
    return at(key).as<T>();
  }
  template <typename T>
  T optional(std::string_view key, T fallback) const {
    const auto found = find(key);
    return found ? found->as<T>() : fallback;
  }
  template <typename T>
  std::optional<T> maybe(std::string_view key) const {
    const auto found = find(key);
    return found ? std::optional<T>(found->as<T>()) : std::nullopt;
  }

  /// Reject every member that was never asked for: `unknown field "colour" (allowed: ...)`,
  /// at the field's own pointer. Call once all fields are read.
  void finish() const;

 private:
  const nlohmann::json* value_;
  std::string pointer_;
  // Keys asked for, present or not. Shared by copies is not needed: cursors of one object are
  // used through one variable; mutable because asking is logically const.
  mutable std::vector<std::string> known_;

  void note(std::string_view key) const;
  [[noreturn]] void type_error(std::string_view expected) const;
};

template <>
inline std::string JsonCursor::as<std::string>() const {
  return as_string();
}
template <>
inline bool JsonCursor::as<bool>() const {
  return as_bool();
}
template <>
inline double JsonCursor::as<double>() const {
  return as_number();
}
template <>
inline int JsonCursor::as<int>() const {
  return static_cast<int>(integer(INT32_MIN, INT32_MAX));
}
template <>
inline std::int64_t JsonCursor::as<std::int64_t>() const {
  return integer(INT64_MIN, INT64_MAX);
}
template <>
inline std::uint64_t JsonCursor::as<std::uint64_t>() const {
  return unsigned_integer();
}
template <>
inline model::Vec3 JsonCursor::as<model::Vec3>() const {
  return as_vec3();
}

/// Format a number for messages: shortest round-trip text, no trailing zeros.
std::string format_number(double value);
/// Format a bound for messages: powers of ten from 1e4 up and down to 1e-4 as "1e9" / "1e-6",
/// everything else as format_number.
std::string format_bound(double value);

/// Tracks ids of one kind (e.g. UAVs) with where each was first declared, for
/// `duplicate id "U1" (first at /uavs/0)` errors.
class IdRegistry {
 public:
  /// Record `id` of the object at `object_pointer`; when the id is already known, throws an
  /// InputError at `<object_pointer>/id` naming where it was first declared.
  void add(const std::string& id, const std::string& object_pointer);
  /// Where `id` was declared, or nullptr.
  const std::string* where(const std::string& id) const;
  bool contains(const std::string& id) const { return where(id) != nullptr; }

 private:
  std::map<std::string, std::string, std::less<>> ids_;  // id -> pointer of its first declaration
};

}  // namespace linecrew::io
