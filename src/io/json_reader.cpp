// The strict JSON cursor every loader reads through.
#include "linecrew/io/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "linecrew/io/limits.hpp"

namespace linecrew::io {

using nlohmann::json;

std::string append_pointer(std::string_view base, std::string_view token) {
  std::string out(base);
  out.reserve(base.size() + token.size() + 1);
  out += '/';
  for (const char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string append_pointer(std::string_view base, std::size_t index) {
  return std::string(base) + '/' + std::to_string(index);
}

std::string format_number(double value) {
  // nlohmann's serializer prints the shortest text that reads back to the same double.
  std::string text = json(value).dump();
  // "600.0" reads better as "600" in messages; keep exponents and other fractions as printed.
  if (text.size() > 2 && text.compare(text.size() - 2, 2, ".0") == 0) text.resize(text.size() - 2);
  return text;
}

std::string format_bound(double value) {
  const double magnitude = std::fabs(value);
  if (magnitude >= 1e4 || (magnitude > 0 && magnitude <= 1e-4)) {
    const int exponent = static_cast<int>(std::lround(std::log10(magnitude)));
    if (std::pow(10.0, exponent) == magnitude) {
      return std::string(value < 0 ? "-" : "") + "1e" + std::to_string(exponent);
    }
  }
  return format_number(value);
}

JsonCursor::JsonCursor(const json& value, std::string pointer)
    : value_(&value), pointer_(std::move(pointer)) {}

void JsonCursor::fail(const std::string& reason) const {
  throw InputError(pointer_, reason);
}

void JsonCursor::type_error(std::string_view expected) const {
  fail("expected " + std::string(expected) + ", got " + value_->type_name());
}

const JsonCursor& JsonCursor::expect_object() const {
  if (!value_->is_object()) type_error("object");
  return *this;
}

const JsonCursor& JsonCursor::expect_array() const {
  if (!value_->is_array()) type_error("array");
  return *this;
}

std::string JsonCursor::as_string() const {
  if (!value_->is_string()) type_error("string");
  return value_->get<std::string>();
}

std::string JsonCursor::as_id() const {
  std::string id = as_string();
  if (id.empty()) fail("must not be empty");
  return id;
}

bool JsonCursor::as_bool() const {
  if (!value_->is_boolean()) type_error("boolean");
  return value_->get<bool>();
}

double JsonCursor::as_number() const {
  if (!value_->is_number()) type_error("number");
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("must be finite");
  return v;
}

double JsonCursor::positive() const {
  const double v = as_number();
  if (!(v > 0.0)) fail("must be > 0");
  return v;
}

double JsonCursor::non_negative() const {
  const double v = as_number();
  if (!(v >= 0.0)) fail("must be >= 0");
  return v;
}

double JsonCursor::number_in(double lo, double hi) const {
  const double v = as_number();
  if (v < lo) fail("must be >= " + format_bound(lo));
  if (v > hi) fail("must be <= " + format_bound(hi));
  return v;
}

double JsonCursor::positive(double hi) const {
  const double v = positive();
  if (v > hi) fail("must be <= " + format_bound(hi));
  return v;
}

double JsonCursor::positive(double lo, double hi) const {
  positive();
  return number_in(lo, hi);
}

double JsonCursor::non_negative(double hi) const {
  const double v = non_negative();
  if (v > hi) fail("must be <= " + format_bound(hi));
  return v;
}

double JsonCursor::time() const {
  return number_in(-limits::kMaxTime, limits::kMaxTime);
}

double JsonCursor::duration() const {
  return non_negative(limits::kMaxTime);
}

double JsonCursor::positive_duration() const {
  return positive(limits::kMaxTime);
}

std::int64_t JsonCursor::integer(std::int64_t lo, std::int64_t hi) const {
  std::int64_t v = 0;
  if (value_->is_number_unsigned()) {
    const auto u = value_->get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      fail("must be <= " + std::to_string(hi));
    }
    v = static_cast<std::int64_t>(u);
  } else if (value_->is_number_integer()) {
    v = value_->get<std::int64_t>();
  } else if (value_->is_number_float()) {
    const double d = value_->get<double>();
    if (!std::isfinite(d)) fail("must be finite");
    // 2^63 is exactly representable; anything at or beyond it cannot be an int64.
    if (d != std::floor(d) || d < -9.2233720368547758e18 || d >= 9.2233720368547758e18) {
      fail("expected integer, got " + format_number(d));
    }
    v = static_cast<std::int64_t>(d);
  } else {
    type_error("integer");
  }
  if (v < lo) fail("must be >= " + std::to_string(lo));
  if (v > hi) fail("must be <= " + std::to_string(hi));
  return v;
}

std::uint64_t JsonCursor::unsigned_integer() const {
  if (value_->is_number_unsigned()) return value_->get<std::uint64_t>();
  return static_cast<std::uint64_t>(integer(0, std::numeric_limits<std::int64_t>::max()));
}

model::Vec3 JsonCursor::as_vec3() const {
  if (!value_->is_array()) type_error("array [x, y, z]");
  if (value_->size() != 3) {
    fail("expected 3 coordinates [x, y, z], got " + std::to_string(value_->size()));
  }
  model::Vec3 v;
  for (std::size_t i = 0; i < 3; ++i) {
    v[static_cast<Eigen::Index>(i)] =
        JsonCursor((*value_)[i], append_pointer(pointer_, i)).as_number();
  }
  return v;
}

model::Vec3 JsonCursor::position() const {
  const model::Vec3 v = as_vec3();
  for (std::size_t i = 0; i < 3; ++i) {
    const double c = v[static_cast<Eigen::Index>(i)];
    if (std::fabs(c) > limits::kMaxCoordinate) {
      throw InputError(append_pointer(pointer_, i),
                       std::string(c < 0 ? "must be >= -" : "must be <= ") +
                           format_bound(limits::kMaxCoordinate));
    }
  }
  return v;
}

void JsonCursor::note(std::string_view key) const {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
}

bool JsonCursor::has(std::string_view key) const {
  expect_object();
  note(key);
  return value_->find(key) != value_->end();
}

std::optional<JsonCursor> JsonCursor::find(std::string_view key) const {
  expect_object();
  note(key);
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return JsonCursor(*it, append_pointer(pointer_, key));
}

JsonCursor JsonCursor::at(std::string_view key) const {
  auto found = find(key);
  if (!found) throw InputError(append_pointer(pointer_, key), "missing required field");
  return *found;
}

JsonCursor JsonCursor::object(std::string_view key) const {
  JsonCursor child = at(key);
  child.expect_object();
  return child;
}

std::vector<JsonCursor> JsonCursor::items() const {
  expect_array();
  std::vector<JsonCursor> out;
  out.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i)
    out.emplace_back((*value_)[i], append_pointer(pointer_, i));
  return out;
}

std::vector<JsonCursor> JsonCursor::array(std::string_view key) const {
  return at(key).items();
}

std::vector<JsonCursor> JsonCursor::optional_array(std::string_view key) const {
  const auto found = find(key);
  return found ? found->items() : std::vector<JsonCursor>{};
}

std::vector<std::pair<std::string, JsonCursor>> JsonCursor::members() const {
  expect_object();
  std::vector<std::pair<std::string, JsonCursor>> out;
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    note(it.key());
    out.emplace_back(it.key(), JsonCursor(it.value(), append_pointer(pointer_, it.key())));
  }
  return out;
}

void JsonCursor::finish() const {
  expect_object();
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    if (std::find(known_.begin(), known_.end(), it.key()) != known_.end()) continue;
    std::string allowed;
    for (const auto& k : known_) allowed += (allowed.empty() ? "" : ", ") + k;
    throw InputError(append_pointer(pointer_, it.key()),
                     "unknown field \"" + it.key() + "\"" +
                         (allowed.empty() ? std::string(" (no fields allowed)")
                                          : " (allowed: " + allowed + ")"));
  }
}

void IdRegistry::add(const std::string& id, const std::string& object_pointer) {
  const auto [it, inserted] = ids_.emplace(id, object_pointer);
  if (!inserted) {
    throw InputError(append_pointer(object_pointer, "id"),
                     "duplicate id \"" + id + "\" (first at " + it->second + ")");
  }
}

const std::string* IdRegistry::where(const std::string& id) const {
  const auto it = ids_.find(id);
  return it == ids_.end() ? nullptr : &it->second;
}

}  // namespace linecrew::io
