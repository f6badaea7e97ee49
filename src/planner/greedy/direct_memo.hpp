// A small memo for answers that depend bit for bit on a key, kept in a table the caller
// indexes itself (the greedy engine: by UAV, slot and variant within one task's proposals).
// Two ways per index, the least recently used one replaced: a lookup compares at most two keys,
// nothing is hashed, nothing is allocated once the table has grown, and reset() is O(1).
// (A hash map of every key asked within one task's proposals grew to ~10^5 entries on 6-UAV
// missions; its lookups missed the cache lines and cost more than the answers they saved.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace linecrew::planner::greedy {

/// Two-way memo over caller-chosen indices 0..size-1. `Key` has operator==; find()'s pointer
/// is valid until the next put() or reset(). `Stamp`: an unsigned type, wiped when it wraps.
template <class Key, class Value, class Stamp = std::uint32_t>
class DirectMemo {
 public:
  /// Forgets every key and makes room for `size` indices.
  void reset(std::size_t size) {
    if (ways_.size() < 2 * size) ways_.resize(2 * size);
    size_ = size;
    if (++stamp_ == 0) {  // the stamp wrapped: wipe the table once
      for (Way& w : ways_) w.stamp = 0;
      stamp_ = 1;
    }
  }

  std::size_t size() const { return size_; }

  /// The value remembered for `key` at `index` (< size()), or nullptr.
  const Value* find(std::size_t index, const Key& key) {
    Way* w = &ways_[2 * index];
    for (int i = 0; i < 2; ++i) {
      if (w[i].stamp == stamp_ && w[i].key == key) {
        w[i].used = ++clock_;
        return &w[i].value;
      }
    }
    return nullptr;
  }

  /// Remembers `value` for `key` at `index`: in the way holding `key` already, else in a free
  /// one, else in the one used least recently.
  const Value& put(std::size_t index, const Key& key, Value value) {
    Value& slot = claim(index, key);
    slot = std::move(value);
    return slot;
  }
  /// The way put() would use for `key` at `index`, now holding `key`: the caller overwrites its
  /// value in place (an old value's buffers are reused, not freed and allocated again).
  Value& claim(std::size_t index, const Key& key) {
    Way* w = &ways_[2 * index];
    const auto holds = [&](const Way& x) { return x.stamp == stamp_ && x.key == key; };
    const bool first =
        holds(w[0]) || (!holds(w[1]) &&
                        (w[0].stamp != stamp_ || (w[1].stamp == stamp_ && w[0].used <= w[1].used)));
    Way& slot = first ? w[0] : w[1];
    slot.key = key;
    slot.stamp = stamp_;
    slot.used = ++clock_;
    return slot.value;
  }

 private:
  struct Way {
    Key key{};
    Value value{};
    std::uint64_t used = 0;  // clock_ at the last find() or put()
    Stamp stamp = 0;         // valid when equal to the memo's stamp
  };
  std::vector<Way> ways_;
  std::size_t size_ = 0;
  std::uint64_t clock_ = 0;
  Stamp stamp_ = 1;
};

}  // namespace linecrew::planner::greedy
