#pragma once
/// \file Trace output: JSON lines through a sink. Formatting is locale-free and deterministic
/// (shortest round-trip numbers), so equal runs give equal bytes.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>

namespace linecrew::sim {

/// Where trace lines go. Each call gets one complete JSON object without the newline.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void write_line(std::string_view line) = 0;
};

/// Writes lines to a stream, each followed by '\n'.
class StreamTraceSink final : public TraceSink {
 public:
  explicit StreamTraceSink(std::ostream& out) : out_(&out) {}
  void write_line(std::string_view line) override;

 private:
  std::ostream* out_;
};

/// Keeps the whole trace in memory (tests).
class StringTraceSink final : public TraceSink {
 public:
  void write_line(std::string_view line) override;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

/// Keeps only a 64-bit FNV-1a hash of the bytes (with newlines) and the line count: replay tests.
class HashTraceSink final : public TraceSink {
 public:
  void write_line(std::string_view line) override;
  std::uint64_t hash() const { return hash_; }
  std::uint64_t lines() const { return lines_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
  std::uint64_t lines_ = 0;
};

/// One trace line: `{"t":1.5,"type":"state",...}`, keys in call order. A line is built for one
/// record and consumed by finish(), so two records can never share (or corrupt) one text.
class TraceLine {
 public:
  /// Starts the line with its time (rounded to the microsecond) and its type.
  TraceLine(double time, std::string_view type);
  TraceLine& field(std::string_view name, std::string_view value);
  TraceLine& field(std::string_view name, const char* value) {
    return field(name, std::string_view(value));
  }
  TraceLine& field(std::string_view name, const std::string& value) {
    return field(name, std::string_view(value));
  }
  TraceLine& field(std::string_view name, double value);
  TraceLine& field(std::string_view name, std::int64_t value);
  TraceLine& field(std::string_view name, std::uint64_t value);
  TraceLine& field(std::string_view name, int value) {
    return field(name, static_cast<std::int64_t>(value));
  }
  TraceLine& field(std::string_view name, bool value);
  TraceLine& vec3(std::string_view name, double x, double y, double z);
  /// Append raw JSON (an array or object already formatted).
  TraceLine& raw(std::string_view name, std::string_view json);
  /// The finished line (without newline); the builder is spent.
  std::string finish() &&;

  /// Shortest round-trip text of a finite number. A non-finite number throws std::logic_error
  /// (never written as null): bounded inputs keep every derived number finite.
  static void append_number(std::string& out, double value);
  static void append_string(std::string& out, std::string_view value);

 private:
  void begin_member(std::string_view name);
  std::string text_;
};

/// Rounded to the microsecond / millimetre, as traces write times and states.
double round6(double value);
double round3(double value);

}  // namespace linecrew::sim
