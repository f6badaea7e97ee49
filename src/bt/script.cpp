// Script: binding to a blackboard and allocation-free evaluation (rules: docs/bt.md, section 4).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <vector>

#include "linecrew/bt/ports.hpp"
#include "script_ast.hpp"

namespace linecrew::bt {

namespace {
using Type = ScriptValue::Type;

ScriptValue number(Type type, double value) {
  ScriptValue v;
  v.type = type;
  v.number = value;
  return v;
}
ScriptValue boolean(bool value) {
  return number(Type::Bool, value ? 1.0 : 0.0);
}
ScriptValue string_value(std::string_view text) {
  ScriptValue v;
  v.type = Type::String;
  v.text = text;
  return v;
}

/// Doubles that hold integers exactly (|x| <= 2^53).
constexpr double kExactInteger = 9007199254740992.0;
bool is_integral(double x) {
  return std::isfinite(x) && std::floor(x) == x && std::fabs(x) <= kExactInteger;
}

/// Appends the text of a number (shortest round-trip form) or a string.
void append_text(std::string& out, const ScriptValue& v) {
  if (v.type == Type::String) {
    out.append(v.text);
  } else if (v.type == Type::Bool) {
    out.append(v.number != 0.0 ? "true" : "false");
  } else {
    char buffer[32];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v.number);
    out.append(buffer, ec == std::errc() ? end : buffer);
  }
}

template <class T>
constexpr Type script_type_of = std::is_floating_point_v<T> ? Type::Real
                                : std::is_same_v<T, bool>   ? Type::Bool
                                                            : Type::Int;

/// Calls fn(value, kind) with the arithmetic value an entry holds; false for other types.
/// type() is asked once; type_info addresses are compared first (unique within a statically
/// linked program), == only when none matched (types from a shared library).
template <class... Ts>
struct ArithmeticTypes {
  template <bool Exact, class T, class AnyRef, class Fn>
  static bool try_one(AnyRef& value, const std::type_info& t, Fn& fn) {
    if constexpr (Exact) {
      if (&t != &typeid(T)) return false;
    } else {
      if (t != typeid(T)) return false;
    }
    fn(*std::any_cast<T>(&value), script_type_of<T>);
    return true;
  }
  template <class AnyRef, class Fn>
  static bool visit(AnyRef& value, const std::type_info& t, Fn& fn) {
    return (try_one<true, Ts>(value, t, fn) || ...) || (try_one<false, Ts>(value, t, fn) || ...);
  }
};
using Arithmetic = ArithmeticTypes<double, long, int, bool, float, unsigned, long long,
                                   unsigned long, unsigned long long, short, unsigned short>;

bool is_string(const std::type_info& t) {
  return &t == &typeid(std::string) || t == typeid(std::string);
}

enum class Stored : std::uint8_t { OtherType, Done, OutOfRange };

/// Stores a number into an entry holding an arithmetic type, keeping the type.
Stored store_number(std::any& slot, double x) {
  Stored result = Stored::OtherType;
  auto store = [&](auto& p, Type) {
    using T = std::remove_reference_t<decltype(p)>;
    if constexpr (std::is_same_v<T, bool>) {
      p = x != 0.0;
    } else if constexpr (std::is_integral_v<T>) {
      if (!is_integral(x) || x < static_cast<double>(std::numeric_limits<T>::lowest()) ||
          x > static_cast<double>(std::numeric_limits<T>::max())) {
        result = Stored::OutOfRange;
        return;
      }
      p = static_cast<T>(x);
    } else {
      p = static_cast<T>(x);
    }
    result = Stored::Done;
  };
  Arithmetic::visit(slot, slot.type(), store);
  return result;
}
}  // namespace

/// A variable: an enum constant or a blackboard entry.
/// Reads an entry known to hold T (false when it holds something else now).
using EntryReader = bool (*)(const std::any&, ScriptValue&);
template <class T>
bool read_as(const std::any& value, ScriptValue& out) {
  const T* p = std::any_cast<T>(&value);  // a function-pointer compare when the type matches
  if (p == nullptr) return false;
  if constexpr (std::is_same_v<T, std::string>) {
    out = string_value(*p);
  } else {
    out = number(script_type_of<T>, static_cast<double>(*p));
  }
  return true;
}

struct Binding {
  bool is_enum = false;
  double enum_value = 0.0;
  std::shared_ptr<Blackboard::Entry> entry;
  /// The reader for the type seen last: entries rarely change type, so the next read skips
  /// the type lookup.
  mutable EntryReader reader = nullptr;
};

struct Script::State {
  std::shared_ptr<const ScriptAst> ast;
  std::shared_ptr<const ScriptingEnums> enums;
  std::vector<Binding> vars;
  std::vector<std::string> scratch;  ///< one per string-producing node (capacity is kept)
  // The AST's arrays, fixed once parsed: read directly on the hot path.
  const ScriptNode* nodes = nullptr;
  const ScriptLiteral* literals = nullptr;
  const CompareLink* links = nullptr;

  [[noreturn]] void fail(std::uint32_t node, const std::string& what) const {
    int line = 0;
    int column = 0;
    throw ScriptRuntimeError(script_location(ast->code, ast->nodes[node].offset, line, column) +
                             ": " + what);
  }
  const std::string& name(std::uint32_t var) const { return ast->names[var]; }
  [[noreturn, gnu::noinline, gnu::cold]] void fail_unset(std::uint32_t node,
                                                         std::uint32_t var) const {
    fail(node, "'" + name(var) + "' is not set");
  }

  ScriptValue eval(std::uint32_t index);
  ScriptValue read(std::uint32_t node, std::uint32_t var) const;
  /// read() when the entry's type differs from the last read (or it is unset, or an enum).
  [[gnu::noinline]] ScriptValue read_new_type(std::uint32_t node, std::uint32_t var) const;
  // Numbers take the inline path; strings the out-of-line conversion.
  double to_number(std::uint32_t node, const ScriptValue& v) const {
    return v.type != Type::String ? v.number : string_to_number(node, v.text);
  }
  bool truthy(std::uint32_t node, const ScriptValue& v) const {
    return v.type != Type::String ? v.number != 0.0 : string_truthy(node, v.text);
  }
  double string_to_number(std::uint32_t node, std::string_view text) const;
  bool string_truthy(std::uint32_t node, std::string_view text) const;
  std::int64_t to_integer(std::uint32_t node, const ScriptValue& v) const;
  ScriptValue unary(const ScriptNode& n, std::uint32_t index);
  ScriptValue binary(const ScriptNode& n, std::uint32_t index);
  ScriptValue arithmetic(const ScriptNode& n, std::uint32_t index, const ScriptValue& l,
                         const ScriptValue& r);
  ScriptValue compare(const ScriptNode& n, std::uint32_t index);
  bool compare_pair(std::uint32_t index, CompareOp op, const ScriptValue& l,
                    const ScriptValue& r) const;
  ScriptValue assign(const ScriptNode& n, std::uint32_t index);
  void store(std::uint32_t index, Blackboard::Entry& entry, const std::string& key,
             const ScriptValue& v);
  /// A string operand about to be invalidated by an assignment is copied to `buffer`.
  ScriptValue stash(const ScriptValue& v, std::uint32_t buffer) {
    if (v.type != Type::String) return v;
    scratch[buffer].assign(v.text);
    return string_value(scratch[buffer]);
  }
};

ScriptValue Script::State::read(std::uint32_t node, std::uint32_t var) const {
  const Binding& b = vars[var];
  if (b.is_enum) return number(Type::Int, b.enum_value);
  ScriptValue out;
  if (b.reader != nullptr && b.reader(b.entry->value, out)) return out;
  return read_new_type(node, var);
}

ScriptValue Script::State::read_new_type(std::uint32_t node, std::uint32_t var) const {
  const Binding& b = vars[var];
  const std::any& value = b.entry->value;
  ScriptValue out;
  if (!value.has_value()) fail_unset(node, var);
  const std::type_info& t = value.type();
  if (is_string(t)) {
    b.reader = &read_as<std::string>;
    return string_value(*std::any_cast<std::string>(&value));
  }
  auto take = [&](const auto& x, Type kind) {
    b.reader = &read_as<std::remove_cv_t<std::remove_reference_t<decltype(x)>>>;
    out = number(kind, static_cast<double>(x));
  };
  if (Arithmetic::visit(value, t, take)) return out;
  fail(node, "'" + name(var) + "' holds a value that is neither a number nor a string");
}

double Script::State::string_to_number(std::uint32_t node, std::string_view text) const {
  // As BT.CPP compares a string with a number: true/false, an enum name, or a number.
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  if (enums) {
    if (auto it = enums->find(text); it != enums->end()) return it->second;
  }
  double x = 0.0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, x);
  if (text.empty() || ec != std::errc() || ptr != end) {
    fail(node, "the string '" + std::string(text) + "' is not a number");
  }
  return x;
}

bool Script::State::string_truthy(std::uint32_t node, std::string_view t) const {
  if (t == "true" || t == "True" || t == "TRUE") return true;
  if (t == "false" || t == "False" || t == "FALSE") return false;
  return string_to_number(node, t) != 0.0;
}

std::int64_t Script::State::to_integer(std::uint32_t node, const ScriptValue& v) const {
  const double x = to_number(node, v);
  if (!is_integral(x)) fail(node, "bitwise operators need integers");
  return static_cast<std::int64_t>(x);
}

ScriptValue Script::State::eval(std::uint32_t index) {
  const ScriptNode& n = nodes[index];
  switch (n.op) {
    case ScriptOp::Literal: {
      const ScriptLiteral& lit = literals[n.a];
      return lit.type == Type::String ? string_value(lit.text) : number(lit.type, lit.number);
    }
    case ScriptOp::Name:
      return read(index, n.a);
    case ScriptOp::Negate:
    case ScriptOp::Complement:
    case ScriptOp::Not:
      return unary(n, index);
    case ScriptOp::Compare:
      return compare(n, index);
    case ScriptOp::Ternary: {
      const ScriptValue c = eval(n.a);
      // As BT.CPP: a non-empty string or a non-zero number selects the first branch.
      const bool yes = c.type == Type::String ? !c.text.empty() : c.number != 0.0;
      return eval(yes ? n.b : n.c);
    }
    case ScriptOp::Assign:
      return assign(n, index);
    default:
      return binary(n, index);
  }
}

ScriptValue Script::State::unary(const ScriptNode& n, std::uint32_t index) {
  const ScriptValue v = eval(n.a);
  switch (n.op) {
    case ScriptOp::Negate: {
      const double x = to_number(index, v);
      return number(v.type == Type::Int ? Type::Int : Type::Real, -x);
    }
    case ScriptOp::Complement:
      return number(Type::Int, static_cast<double>(~to_integer(index, v)));
    default:
      return boolean(!truthy(index, v));
  }
}

ScriptValue Script::State::binary(const ScriptNode& n, std::uint32_t index) {
  ScriptValue l = eval(n.a);
  if (n.rhs_assigns) l = stash(l, n.scratch + 1);  // not the result buffer: that is rebuilt
  const ScriptValue r = eval(n.b);
  return arithmetic(n, index, l, r);
}

ScriptValue Script::State::arithmetic(const ScriptNode& n, std::uint32_t index,
                                      const ScriptValue& l, const ScriptValue& r) {
  const bool both_strings = l.type == Type::String && r.type == Type::String;
  if (n.op == ScriptOp::Concat || (n.op == ScriptOp::Add && both_strings)) {
    std::string& out = scratch[n.scratch];
    out.clear();  // never aliases l or r: they were made by other nodes
    append_text(out, l);
    append_text(out, r);
    return string_value(out);
  }
  if (n.op == ScriptOp::And || n.op == ScriptOp::Or) {
    // Both operands are evaluated, as BT.CPP (no short circuit).
    const bool a = truthy(index, l);
    const bool b = truthy(index, r);
    return boolean(n.op == ScriptOp::And ? a && b : a || b);
  }
  if (n.op == ScriptOp::BitAnd || n.op == ScriptOp::BitOr || n.op == ScriptOp::BitXor) {
    const std::int64_t a = to_integer(index, l);
    const std::int64_t b = to_integer(index, r);
    const std::int64_t x = n.op == ScriptOp::BitAnd  ? (a & b)
                           : n.op == ScriptOp::BitOr ? (a | b)
                                                     : (a ^ b);
    return number(Type::Int, static_cast<double>(x));
  }
  const double a = to_number(index, l);
  const double b = to_number(index, r);
  double x = 0.0;
  switch (n.op) {
    case ScriptOp::Add:
      x = a + b;
      break;
    case ScriptOp::Subtract:
      x = a - b;
      break;
    case ScriptOp::Multiply:
      x = a * b;
      break;
    default:
      return number(Type::Real, a / b);  // IEEE: x/0 is inf or nan
  }
  const bool integers = l.type == Type::Int && r.type == Type::Int && is_integral(x);
  return number(integers ? Type::Int : Type::Real, x);
}

bool Script::State::compare_pair(std::uint32_t index, CompareOp op, const ScriptValue& l,
                                 const ScriptValue& r) const {
  if (l.type == Type::String && r.type == Type::String) {
    const int c = l.text.compare(r.text);
    switch (op) {
      case CompareOp::Equal:
        return c == 0;
      case CompareOp::NotEqual:
        return c != 0;
      case CompareOp::Less:
        return c < 0;
      case CompareOp::Greater:
        return c > 0;
      case CompareOp::LessEqual:
        return c <= 0;
      default:
        return c >= 0;
    }
  }
  const double a = to_number(index, l);
  const double b = to_number(index, r);
  // As BT.CPP: == and != within float epsilon, the orderings plain (IEEE: false with nan).
  constexpr double kEpsilon = std::numeric_limits<float>::epsilon();
  switch (op) {
    case CompareOp::Equal:
      return std::fabs(a - b) <= kEpsilon;
    case CompareOp::NotEqual:
      return !(std::fabs(a - b) <= kEpsilon);
    case CompareOp::Less:
      return a < b;
    case CompareOp::Greater:
      return a > b;
    case CompareOp::LessEqual:
      return a <= b;
    default:
      return a >= b;
  }
}

ScriptValue Script::State::compare(const ScriptNode& n, std::uint32_t index) {
  if (n.c == 1 && !n.rhs_assigns) {  // the common `a OP b`
    const ScriptValue l = eval(n.a);
    const CompareLink& link = links[n.b];
    return boolean(compare_pair(index, link.op, l, eval(link.operand)));
  }
  ScriptValue l = eval(n.a);
  for (std::uint32_t i = 0; i < n.c; ++i) {
    const CompareLink& link = links[n.b + i];
    if (nodes[link.operand].assigns) l = stash(l, n.scratch);
    ScriptValue r = eval(link.operand);
    if (!compare_pair(index, link.op, l, r)) return boolean(false);  // later links not run
    l = r;
  }
  return boolean(true);
}

void Script::State::store(std::uint32_t index, Blackboard::Entry& entry, const std::string& key,
                          const ScriptValue& v) {
  std::any& slot = entry.value;
  auto* text =
      slot.has_value() && is_string(slot.type()) ? std::any_cast<std::string>(&slot) : nullptr;
  if (text != nullptr && v.type == Type::String) {
    text->assign(v.text);  // in place: no allocation once the capacity suffices
  } else if (text != nullptr || !slot.has_value()) {
    // An empty entry, or a string entry given a number, takes the value's own type.
    switch (v.type) {
      case Type::Bool:
        slot = v.number != 0.0;
        break;
      case Type::Int:
        slot = static_cast<std::int64_t>(v.number);
        break;
      case Type::Real:
        slot = v.number;
        break;
      case Type::String:
        slot = std::string(v.text);
        break;
      case Type::Empty:
        fail(index, "nothing to assign to '" + key + "'");
    }
  } else {
    // An entry of an arithmetic type keeps its type; a string must read as a number.
    const double x = to_number(index, v);
    const Stored r = store_number(slot, x);
    if (r == Stored::OtherType) {
      fail(index, "'" + key + "' holds a value that is neither a number nor a string");
    }
    if (r == Stored::OutOfRange) {
      std::string text;
      append_text(text, number(Type::Real, x));
      fail(index, "cannot store " + text + " in the integer entry '" + key + "'");
    }
  }
  ++entry.sequence;
}

ScriptValue Script::State::assign(const ScriptNode& n, std::uint32_t index) {
  const Binding& target = vars[n.a];
  Blackboard::Entry& entry = *target.entry;
  const std::string& key = name(n.a);
  if (n.assign != AssignOp::Create && !entry.value.has_value()) {
    fail(index, n.assign == AssignOp::Existing
                    ? "'" + key + "' does not exist yet: use ':=' to create it"
                    : "'" + key + "' is not set");
  }
  ScriptValue v = eval(n.b);
  if (n.assign == AssignOp::Create || n.assign == AssignOp::Existing) {
    store(index, entry, key, v);
    return read(index, n.a);
  }
  const ScriptValue current = read(index, n.a);
  if (n.assign == AssignOp::Add && current.type == Type::String && v.type == Type::String) {
    std::any_cast<std::string>(&entry.value)->append(v.text);  // s += 'text' appends
    ++entry.sequence;
    return read(index, n.a);
  }
  const double a = to_number(index, current);
  const double b = to_number(index, v);
  double x = n.assign == AssignOp::Add        ? a + b
             : n.assign == AssignOp::Subtract ? a - b
             : n.assign == AssignOp::Multiply ? a * b
                                              : a / b;
  const bool integers = current.type != Type::Real && current.type != Type::String &&
                        v.type == Type::Int && n.assign != AssignOp::Divide && is_integral(x);
  store(index, entry, key, number(integers ? Type::Int : Type::Real, x));
  return read(index, n.a);
}

// ---------------------------------------------------------------------------------------------
Script::Script(std::shared_ptr<const ScriptAst> ast, const Blackboard::Ptr& blackboard,
               std::shared_ptr<const ScriptingEnums> enums)
    : state_(std::make_unique<State>()) {
  state_->ast = std::move(ast);
  state_->enums = std::move(enums);
  const ScriptAst& a = *state_->ast;
  state_->scratch.resize(a.scratch_buffers);
  state_->nodes = a.nodes.data();
  state_->literals = a.literals.data();
  state_->links = a.links.data();
  state_->vars.resize(a.names.size());
  for (std::size_t i = 0; i < a.names.size(); ++i) {
    Binding& b = state_->vars[i];
    const ScriptingEnums* table = state_->enums.get();
    if (table != nullptr) {
      if (auto it = table->find(a.names[i]); it != table->end()) {
        b.is_enum = true;
        b.enum_value = it->second;
        continue;
      }
    }
    if (!blackboard)
      throw std::invalid_argument("Script: no blackboard to bind '" + a.names[i] + "'");
    b.entry = blackboard->get_or_create_entry(a.names[i]);
  }
  for (const ScriptNode& n : a.nodes) {
    if (n.op == ScriptOp::Assign && state_->vars[n.a].is_enum) {
      int line = 0;
      int column = 0;
      const std::string where = script_location(a.code, n.offset, line, column);
      throw ScriptParseError(
          n.offset, line, column,
          where + ": cannot assign to '" + a.names[n.a] + "': it is a registered enum");
    }
  }
}

Script Script::compile(std::string_view code, const Blackboard::Ptr& blackboard,
                       std::shared_ptr<const ScriptingEnums> enums) {
  return Script(parse_script(code), blackboard, std::move(enums));
}

Script::Script(Script&&) noexcept = default;
Script& Script::operator=(Script&&) noexcept = default;
Script::~Script() = default;

ScriptValue Script::evaluate() {
  const auto& statements = state_->ast->statements;
  for (std::size_t i = 0; i + 1 < statements.size(); ++i) state_->eval(statements[i]);
  return state_->eval(statements.back());
}

bool Script::evaluate_bool() {
  const ScriptValue v = evaluate();
  return state_->truthy(state_->ast->statements.back(), v);
}

const std::string& Script::code() const noexcept {
  return state_->ast->code;
}

}  // namespace linecrew::bt
