#pragma once
/// \file Typed, hierarchical blackboard with stable entries (nodes cache entry pointers).

#include <any>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "linecrew/bt/ports.hpp"

namespace linecrew::bt {

namespace detail {
/// Transparent string hash for heterogeneous lookup.
struct StringHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const noexcept {
    return std::hash<std::string_view>{}(s);
  }
};
/// Text form of arithmetic / string values held in an any; nullopt for other types.
std::optional<std::string> any_to_string(const std::any& value);
/// Numeric value of arithmetic values held in an any; nullopt for other types.
std::optional<double> any_to_double(const std::any& value);

/// Reads a T from an any: exact type, else string -> T via Convert, else value -> string,
/// else arithmetic -> arithmetic.
template <class T>
std::optional<T> read_any(const std::any& value) {
  if (!value.has_value()) return std::nullopt;
  if (const T* exact = std::any_cast<T>(&value)) return *exact;
  if constexpr (std::is_same_v<T, std::string>) {
    return any_to_string(value);
  } else {
    if constexpr (StringConvertible<T>) {
      if (const auto* text = std::any_cast<std::string>(&value)) {
        try {
          return T(Convert<T>::from_string(*text));
        } catch (const std::exception&) {
          return std::nullopt;
        }
      }
    }
    if constexpr (std::is_arithmetic_v<T>) {
      if (auto number = any_to_double(value)) return static_cast<T>(*number);
    }
    return std::nullopt;
  }
}

/// Writes v into an any, reusing the stored object when the type matches (no allocation).
template <class T>
void write_any(std::any& slot, T&& v) {
  using D = std::decay_t<T>;
  if constexpr (std::is_convertible_v<D, std::string_view> && !std::is_same_v<D, std::string>) {
    write_any(slot, std::string(std::string_view(v)));
  } else if (D* existing = std::any_cast<D>(&slot)) {
    *existing = std::forward<T>(v);
  } else {
    slot = D(std::forward<T>(v));
  }
}
}  // namespace detail

/// A scope of key -> value entries. A SubTree gets a child blackboard whose remapped keys
/// alias entries of the parent; with auto-remap every key not found locally aliases the
/// parent's, except private keys (starting with '_'), which stay local in both directions.
/// Keys starting with '@' always refer to the root blackboard.
class Blackboard : public std::enable_shared_from_this<Blackboard> {
 public:
  using Ptr = std::shared_ptr<Blackboard>;

  /// One value. Entries never move: nodes keep pointers to them (resolved at load time).
  struct Entry {
    std::any value;
    std::uint64_t sequence = 0;  ///< incremented on every write
  };

  /// A new blackboard, optionally a child scope of `parent`.
  static Ptr create(Ptr parent = nullptr);
  /// True for keys starting with '_': never auto-remapped (BT.CPP's private keys).
  static bool is_private_key(std::string_view key) noexcept {
    return !key.empty() && key.front() == '_';
  }

  /// The parent scope (null for a root).
  const Ptr& parent() const noexcept { return parent_; }
  /// The root of the scope chain.
  Blackboard& root() noexcept;
  /// Enables BT.CPP's `_autoremap`: unknown keys resolve in the parent.
  void set_auto_remap(bool enabled) noexcept { auto_remap_ = enabled; }
  bool auto_remap() const noexcept { return auto_remap_; }
  /// Makes local `key` an alias of the parent's `parent_key` (SubTree port remapping).
  void add_remap(std::string_view key, std::string_view parent_key);

  /// The entry for key (following '@', remaps and auto-remap), or null when absent.
  std::shared_ptr<Entry> find_entry(std::string_view key) const;
  /// The entry for key, created (empty) when absent.
  std::shared_ptr<Entry> get_or_create_entry(std::string_view key);

  /// True when key holds a value.
  bool contains(std::string_view key) const;
  /// Writes a value (string literals are stored as std::string).
  template <class T>
  void set(std::string_view key, T&& value) {
    auto entry = get_or_create_entry(key);
    detail::write_any(entry->value, std::forward<T>(value));
    ++entry->sequence;
  }
  /// Reads a value converted to T (see detail::read_any); nullopt when absent/not convertible.
  template <class T>
  std::optional<T> get(std::string_view key) const {
    auto entry = find_entry(key);
    if (!entry) return std::nullopt;
    return detail::read_any<T>(entry->value);
  }
  /// Local keys (including aliases), sorted.
  std::vector<std::string> keys() const;

 private:
  explicit Blackboard(Ptr parent);
  /// A new empty entry in entries_store_.
  std::shared_ptr<Entry> new_entry();
  Ptr parent_;
  // The entries this scope created, side by side (a deque never moves its elements); every
  // Entry pointer handed out shares ownership of the whole store, so an entry lives as long
  // as any scope or node that refers to it.
  std::shared_ptr<std::deque<Entry>> entries_store_;
  bool auto_remap_ = false;
  std::unordered_map<std::string, std::shared_ptr<Entry>, detail::StringHash, std::equal_to<>>
      entries_;
};

}  // namespace linecrew::bt
