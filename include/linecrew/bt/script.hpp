#pragma once
/// \file The BT.CPP v4 scripting language: parsed once (parse_script), bound to a blackboard
/// (Script), evaluated without allocating. Grammar, types and every rule: docs/bt.md, section 4.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "linecrew/bt/blackboard.hpp"
#include "linecrew/bt/scripting_enums.hpp"

namespace linecrew::bt {

/// Script text that does not parse. what() is "column C: reason" ("line L, column C: reason"
/// for multi-line scripts); offset() is the 0-based byte offset of the problem.
class ScriptParseError : public std::runtime_error {
 public:
  ScriptParseError(std::size_t offset, int line, int column, const std::string& message);
  std::size_t offset() const noexcept { return offset_; }
  int line() const noexcept { return line_; }
  int column() const noexcept { return column_; }

 private:
  std::size_t offset_;
  int line_;
  int column_;
};

/// A script that fails while it runs: an unset variable, a value of the wrong type, an
/// assignment with `=` to an entry that does not exist yet, ...
class ScriptRuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The value of an expression. `text` (strings) points into the script, a blackboard entry or
/// a buffer of the Script: valid until the next evaluation or the next blackboard write.
struct ScriptValue {
  enum class Type : std::uint8_t { Empty, Bool, Int, Real, String };
  Type type = Type::Empty;
  double number = 0.0;  ///< Bool (0/1), Int and Real
  std::string_view text;

  bool is_number() const noexcept {
    return type == Type::Bool || type == Type::Int || type == Type::Real;
  }
};

/// A parsed script (statements, literals, variable names); immutable and shareable.
class ScriptAst;

/// Parses `code` (statements separated by optional ';'); throws ScriptParseError.
std::shared_ptr<const ScriptAst> parse_script(std::string_view code);

/// A parsed script bound to a blackboard scope: every variable name is resolved once to its
/// entry (or to a registered enum). Evaluation allocates nothing once the buffers of string
/// results have grown to their size. Movable, not copyable; single-threaded.
class Script {
 public:
  /// Binds `ast` to `blackboard`; throws ScriptParseError when a script assigns to an enum.
  Script(std::shared_ptr<const ScriptAst> ast, const Blackboard::Ptr& blackboard,
         std::shared_ptr<const ScriptingEnums> enums);
  /// parse_script + bind.
  static Script compile(std::string_view code, const Blackboard::Ptr& blackboard,
                        std::shared_ptr<const ScriptingEnums> enums = nullptr);
  Script(Script&&) noexcept;
  Script& operator=(Script&&) noexcept;
  ~Script();

  /// Runs every statement; returns the value of the last. Throws ScriptRuntimeError.
  ScriptValue evaluate();
  /// Runs it as a condition: numbers are true when non-zero, strings must read as a boolean
  /// ("true"/"false", a number, or an enum name). Throws ScriptRuntimeError otherwise.
  bool evaluate_bool();
  /// The script text.
  const std::string& code() const noexcept;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace linecrew::bt
