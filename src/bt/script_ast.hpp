#pragma once
// The parsed form of a script: a flat array of expression nodes referring to each other by
// index (no pointers, no per-node allocation), shared by every Script bound from it.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "linecrew/bt/script.hpp"

namespace linecrew::bt {

/// Expression kinds. Binary operators use a (left) and b (right).
enum class ScriptOp : std::uint8_t {
  Literal,  ///< a = index in literals
  Name,     ///< a = index in names
  Negate,
  Complement,
  Not,  ///< unary: a = operand
  Add,
  Subtract,
  Multiply,
  Divide,
  Concat,
  BitAnd,
  BitOr,
  BitXor,
  And,
  Or,
  Compare,  ///< a = first operand, b = first link in chain, c = number of links
  Ternary,  ///< a ? b : c
  Assign,   ///< a = index in names, b = value, assign = the operator
};

enum class CompareOp : std::uint8_t { Equal, NotEqual, Less, Greater, LessEqual, GreaterEqual };
enum class AssignOp : std::uint8_t { Create, Existing, Add, Subtract, Multiply, Divide };

struct ScriptNode {
  ScriptOp op = ScriptOp::Literal;
  AssignOp assign = AssignOp::Create;
  /// The right operand contains an assignment: a string on the left must be copied before it
  /// runs (the assignment may overwrite the entry the left value points into).
  bool rhs_assigns = false;
  bool assigns = false;  ///< this subtree contains an assignment
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  std::uint32_t c = 0;
  /// Buffers for string results: binary nodes own `scratch` (result) and `scratch + 1` (a
  /// stashed left operand); a comparison chain owns `scratch` (stash).
  std::uint32_t scratch = 0;
  std::uint32_t offset = 0;  ///< position in the code (for runtime error messages)
  std::uint32_t depth = 1;   ///< height of the subtree
};

/// One link of a comparison chain: `op` with the next operand.
struct CompareLink {
  CompareOp op = CompareOp::Equal;
  std::uint32_t operand = 0;
};

/// A literal's value; strings are kept in `text` (ScriptValue views point into it).
struct ScriptLiteral {
  ScriptValue::Type type = ScriptValue::Type::Int;
  double number = 0.0;
  std::string text;
};

class ScriptAst {
 public:
  std::string code;
  std::vector<ScriptNode> nodes;
  std::vector<ScriptLiteral> literals;
  std::vector<std::string> names;  ///< variable names, each once
  std::vector<std::uint32_t> name_offsets;
  std::vector<CompareLink> links;
  std::vector<std::uint32_t> statements;  ///< root node of each statement
  std::uint32_t scratch_buffers = 0;
};

/// "column C" (or "line L, column C" for multi-line code) of a byte offset; sets line/column.
std::string script_location(std::string_view code, std::size_t offset, int& line, int& column);

/// Deepest expression accepted: evaluation recurses once per level.
inline constexpr std::uint32_t kMaxScriptDepth = 200;

}  // namespace linecrew::bt
