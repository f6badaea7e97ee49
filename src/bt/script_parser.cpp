// Lexer and Pratt parser of the scripting language (binding powers as BT.CPP 4.x, tightest
// first: prefix - ~ !, then * /, + - .., &, | ^, comparisons (chained), &&, ||, ?:, assignment).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "script_ast.hpp"

namespace linecrew::bt {

ScriptParseError::ScriptParseError(std::size_t offset, int line, int column,
                                   const std::string& message)
    : std::runtime_error(message), offset_(offset), line_(line), column_(column) {}

std::string script_location(std::string_view code, std::size_t offset, int& line, int& column) {
  line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset && i < code.size(); ++i) {
    if (code[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  column = static_cast<int>(offset - line_start) + 1;
  const bool multi_line = code.find('\n') != std::string_view::npos;
  return (multi_line ? "line " + std::to_string(line) + ", " : std::string()) + "column " +
         std::to_string(column);
}

namespace {

enum class Tok : std::uint8_t {
  End,
  Identifier,
  True,
  False,
  Integer,
  Real,
  String,
  LParen,
  RParen,
  Semicolon,
  Plus,
  Minus,
  Star,
  Slash,
  DotDot,
  Amp,
  AmpAmp,
  Pipe,
  PipePipe,
  Caret,
  Tilde,
  Bang,
  BangEqual,
  EqualEqual,
  Less,
  Greater,
  LessEqual,
  GreaterEqual,
  ColonEqual,
  Equal,
  PlusEqual,
  MinusEqual,
  StarEqual,
  SlashEqual,
  Question,
  Colon
};

struct Token {
  Tok type = Tok::End;
  std::size_t pos = 0;
  std::size_t len = 0;
  double number = 0.0;
};

[[noreturn]] void fail_at(std::string_view code, std::size_t pos, const std::string& what) {
  int line = 0;
  int column = 0;
  const std::string where = script_location(code, pos, line, column);
  throw ScriptParseError(pos, line, column, where + ": " + what);
}

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_name_start(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || c == '_' || u >= 0x80;
}
bool is_name_char(char c) {
  return is_name_start(c) || is_digit(c);
}

class Lexer {
 public:
  explicit Lexer(std::string_view code) : code_(code) {}

  std::vector<Token> tokens() {
    std::vector<Token> out;
    for (;;) {
      while (pos_ < code_.size() && (code_[pos_] == ' ' || code_[pos_] == '\t' ||
                                     code_[pos_] == '\n' || code_[pos_] == '\r')) {
        ++pos_;
      }
      if (pos_ >= code_.size()) break;
      out.push_back(next());
    }
    out.push_back(Token{Tok::End, code_.size(), 0, 0.0});
    return out;
  }

 private:
  char at(std::size_t i) const { return i < code_.size() ? code_[i] : '\0'; }

  Token next() {
    const char c = code_[pos_];
    if (is_name_start(c) || c == '@') return identifier();
    if (is_digit(c)) return number();
    if (c == '\'' || c == '"') return string_literal();
    return punctuation();
  }

  Token identifier() {
    const std::size_t start = pos_;
    if (code_[pos_] == '@') {
      ++pos_;
      if (!is_name_start(at(pos_))) fail_at(code_, start, "'@' must be followed by a name");
    }
    while (pos_ < code_.size() && is_name_char(code_[pos_])) ++pos_;
    const std::string_view word = code_.substr(start, pos_ - start);
    const Tok type = word == "true" ? Tok::True : word == "false" ? Tok::False : Tok::Identifier;
    return Token{type, start, pos_ - start, 0.0};
  }

  Token number() {
    const std::size_t start = pos_;
    Token t{Tok::Integer, start, 0, 0.0};
    if (code_[pos_] == '0' && (at(pos_ + 1) == 'x' || at(pos_ + 1) == 'X')) {
      pos_ += 2;
      const std::size_t digits = pos_;
      while (std::isxdigit(static_cast<unsigned char>(at(pos_))) != 0) ++pos_;
      std::uint64_t value = 0;
      auto [ptr, ec] = std::from_chars(code_.data() + digits, code_.data() + pos_, value, 16);
      if (pos_ == digits || ec != std::errc() || value > (std::uint64_t{1} << 53)) {
        fail_at(code_, start, "invalid hexadecimal number");
      }
      t.number = static_cast<double>(value);
    } else {
      while (is_digit(at(pos_))) ++pos_;
      if (at(pos_) == '.' && is_digit(at(pos_ + 1))) {
        t.type = Tok::Real;
        ++pos_;
        while (is_digit(at(pos_))) ++pos_;
      }
      if ((at(pos_) == 'e' || at(pos_) == 'E') &&
          (is_digit(at(pos_ + 1)) ||
           ((at(pos_ + 1) == '+' || at(pos_ + 1) == '-') && is_digit(at(pos_ + 2))))) {
        t.type = Tok::Real;
        pos_ += 2;
        while (is_digit(at(pos_))) ++pos_;
      }
      auto [ptr, ec] = std::from_chars(code_.data() + start, code_.data() + pos_, t.number);
      if (ec != std::errc() || !std::isfinite(t.number))
        fail_at(code_, start, "number out of range");
      if (t.type == Tok::Integer && t.number > 9007199254740992.0) t.type = Tok::Real;
    }
    if (is_name_char(at(pos_)) || (at(pos_) == '.' && at(pos_ + 1) != '.')) {
      fail_at(code_, start,
              "invalid number '" + std::string(code_.substr(start, pos_ + 1 - start)) + "'");
    }
    t.len = pos_ - start;
    return t;
  }

  Token string_literal() {
    const std::size_t start = pos_;
    const std::size_t end = code_.find(code_[pos_], pos_ + 1);
    if (end == std::string_view::npos) fail_at(code_, start, "unterminated string");
    pos_ = end + 1;
    return Token{Tok::String, start, pos_ - start, 0.0};
  }

  Token punctuation() {
    struct Symbol {
      std::string_view text;
      Tok type;
    };
    // Longest first, so that ":=" wins over ":" and "==" over "=".
    static constexpr Symbol kSymbols[] = {
        {"&&", Tok::AmpAmp},     {"||", Tok::PipePipe},   {"==", Tok::EqualEqual},
        {"!=", Tok::BangEqual},  {"<=", Tok::LessEqual},  {">=", Tok::GreaterEqual},
        {":=", Tok::ColonEqual}, {"+=", Tok::PlusEqual},  {"-=", Tok::MinusEqual},
        {"*=", Tok::StarEqual},  {"/=", Tok::SlashEqual}, {"..", Tok::DotDot},
        {"(", Tok::LParen},      {")", Tok::RParen},      {";", Tok::Semicolon},
        {"+", Tok::Plus},        {"-", Tok::Minus},       {"*", Tok::Star},
        {"/", Tok::Slash},       {"&", Tok::Amp},         {"|", Tok::Pipe},
        {"^", Tok::Caret},       {"~", Tok::Tilde},       {"!", Tok::Bang},
        {"<", Tok::Less},        {">", Tok::Greater},     {"=", Tok::Equal},
        {"?", Tok::Question},    {":", Tok::Colon},
    };
    for (const Symbol& s : kSymbols) {
      if (code_.substr(pos_, s.text.size()) == s.text) {
        const Token t{s.type, pos_, s.text.size(), 0.0};
        pos_ += s.text.size();
        return t;
      }
    }
    fail_at(code_, pos_, "unexpected character '" + std::string(1, code_[pos_]) + "'");
  }

  std::string_view code_;
  std::size_t pos_ = 0;
};

int left_binding_power(Tok t) {
  switch (t) {
    case Tok::ColonEqual:
    case Tok::Equal:
    case Tok::PlusEqual:
    case Tok::MinusEqual:
    case Tok::StarEqual:
    case Tok::SlashEqual:
      return 2;
    case Tok::Question:
      return 4;
    case Tok::PipePipe:
      return 6;
    case Tok::AmpAmp:
      return 8;
    case Tok::EqualEqual:
    case Tok::BangEqual:
    case Tok::Less:
    case Tok::Greater:
    case Tok::LessEqual:
    case Tok::GreaterEqual:
      return 10;
    case Tok::Pipe:
    case Tok::Caret:
      return 12;
    case Tok::Amp:
      return 14;
    case Tok::Plus:
    case Tok::Minus:
    case Tok::DotDot:
      return 16;
    case Tok::Star:
    case Tok::Slash:
      return 18;
    default:
      return -1;
  }
}
constexpr int kPrefixPower = 20;
constexpr int kComparisonPower = 10;
constexpr int kTernaryPower = 4;

std::optional<CompareOp> comparison(Tok t) {
  switch (t) {
    case Tok::EqualEqual:
      return CompareOp::Equal;
    case Tok::BangEqual:
      return CompareOp::NotEqual;
    case Tok::Less:
      return CompareOp::Less;
    case Tok::Greater:
      return CompareOp::Greater;
    case Tok::LessEqual:
      return CompareOp::LessEqual;
    case Tok::GreaterEqual:
      return CompareOp::GreaterEqual;
    default:
      return std::nullopt;
  }
}

std::optional<AssignOp> assignment(Tok t) {
  switch (t) {
    case Tok::ColonEqual:
      return AssignOp::Create;
    case Tok::Equal:
      return AssignOp::Existing;
    case Tok::PlusEqual:
      return AssignOp::Add;
    case Tok::MinusEqual:
      return AssignOp::Subtract;
    case Tok::StarEqual:
      return AssignOp::Multiply;
    case Tok::SlashEqual:
      return AssignOp::Divide;
    default:
      return std::nullopt;
  }
}

ScriptOp binary(Tok t) {
  switch (t) {
    case Tok::Plus:
      return ScriptOp::Add;
    case Tok::Minus:
      return ScriptOp::Subtract;
    case Tok::Star:
      return ScriptOp::Multiply;
    case Tok::Slash:
      return ScriptOp::Divide;
    case Tok::DotDot:
      return ScriptOp::Concat;
    case Tok::Amp:
      return ScriptOp::BitAnd;
    case Tok::Pipe:
      return ScriptOp::BitOr;
    case Tok::Caret:
      return ScriptOp::BitXor;
    case Tok::AmpAmp:
      return ScriptOp::And;
    default:
      return ScriptOp::Or;
  }
}

class Parser {
 public:
  Parser(std::string_view code, std::vector<Token> tokens, ScriptAst& ast)
      : code_(code), tokens_(std::move(tokens)), ast_(ast) {}

  void statements() {
    while (peek().type != Tok::End) {
      ast_.statements.push_back(expression(0));
      while (peek().type == Tok::Semicolon) advance();
    }
    if (ast_.statements.empty()) fail_at(code_, 0, "empty script");
  }

 private:
  const Token& peek() const { return tokens_[index_]; }
  const Token& advance() {
    const Token& t = tokens_[index_];
    if (t.type != Tok::End) ++index_;
    return t;
  }
  std::string_view text(const Token& t) const { return code_.substr(t.pos, t.len); }
  std::string describe(const Token& t) const {
    if (t.type == Tok::End) return "the end of the script";
    std::string out(1, '\'');  // (appends: GCC 12 warns falsely on "'" + string)
    out.append(text(t));
    out += '\'';
    return out;
  }

  std::uint32_t add(ScriptNode node, std::initializer_list<std::uint32_t> children) {
    for (std::uint32_t child : children) {
      node.depth = std::max(node.depth, ast_.nodes[child].depth + 1);
      node.assigns = node.assigns || ast_.nodes[child].assigns;
    }
    if (node.depth > kMaxScriptDepth) {
      fail_at(code_, node.offset,
              "expression nested deeper than " + std::to_string(kMaxScriptDepth) + " levels");
    }
    ast_.nodes.push_back(node);
    return static_cast<std::uint32_t>(ast_.nodes.size() - 1);
  }

  std::uint32_t name_index(std::string_view name, std::size_t offset) {
    for (std::size_t i = 0; i < ast_.names.size(); ++i) {
      if (ast_.names[i] == name) return static_cast<std::uint32_t>(i);
    }
    ast_.names.emplace_back(name);
    ast_.name_offsets.push_back(static_cast<std::uint32_t>(offset));
    return static_cast<std::uint32_t>(ast_.names.size() - 1);
  }

  std::uint32_t literal(ScriptLiteral value, std::size_t offset) {
    ast_.literals.push_back(std::move(value));
    ScriptNode n;
    n.op = ScriptOp::Literal;
    n.a = static_cast<std::uint32_t>(ast_.literals.size() - 1);
    n.offset = static_cast<std::uint32_t>(offset);
    return add(n, {});
  }

  std::uint32_t prefix() {
    const Token t = advance();
    ScriptNode n;
    n.offset = static_cast<std::uint32_t>(t.pos);
    switch (t.type) {
      case Tok::Minus:
      case Tok::Tilde:
      case Tok::Bang:
        n.op = t.type == Tok::Minus   ? ScriptOp::Negate
               : t.type == Tok::Tilde ? ScriptOp::Complement
                                      : ScriptOp::Not;
        n.a = expression(kPrefixPower);
        return add(n, {n.a});
      case Tok::LParen: {
        const std::uint32_t inner = expression(0);
        if (peek().type != Tok::RParen) {
          fail_at(code_, peek().pos, "expected ')', got " + describe(peek()));
        }
        advance();
        return inner;
      }
      case Tok::True:
      case Tok::False:
        return literal({ScriptValue::Type::Bool, t.type == Tok::True ? 1.0 : 0.0, {}}, t.pos);
      case Tok::Integer:
        return literal({ScriptValue::Type::Int, t.number, {}}, t.pos);
      case Tok::Real:
        return literal({ScriptValue::Type::Real, t.number, {}}, t.pos);
      case Tok::String:
        return literal({ScriptValue::Type::String, 0.0, std::string(text(t).substr(1, t.len - 2))},
                       t.pos);
      case Tok::Identifier:
        n.op = ScriptOp::Name;
        n.a = name_index(text(t), t.pos);
        return add(n, {});
      default:
        fail_at(code_, t.pos, "expected an operand, got " + describe(t));
    }
  }

  /// Every recursion passes here: its depth is bounded before the stack could be exhausted.
  std::uint32_t expression(int min_power) {
    if (++nesting_ > kMaxScriptDepth) {
      fail_at(code_, peek().pos,
              "expression nested deeper than " + std::to_string(kMaxScriptDepth) + " levels");
    }
    const std::uint32_t result = expression_inner(min_power);
    --nesting_;
    return result;
  }

  std::uint32_t expression_inner(int min_power) {
    std::uint32_t left = prefix();
    for (;;) {
      const Token& op = peek();
      const int power = left_binding_power(op.type);
      if (power < 0 || power < min_power) break;
      if (auto assign = assignment(op.type)) return assignment_of(left, *assign);
      if (op.type == Tok::Question) return ternary(left);
      if (comparison(op.type)) {
        left = chain(left);
        continue;
      }
      const Token token = advance();
      ScriptNode n;
      n.op = binary(token.type);
      n.offset = static_cast<std::uint32_t>(token.pos);
      n.a = left;
      n.b = expression(power + 1);
      n.rhs_assigns = ast_.nodes[n.b].assigns;
      n.scratch = ast_.scratch_buffers;  // the result (Add/Concat), then a stashed left string
      ast_.scratch_buffers += 2;
      left = add(n, {n.a, n.b});
    }
    return left;
  }

  std::uint32_t assignment_of(std::uint32_t target, AssignOp op) {
    const Token token = advance();
    const ScriptNode& lhs = ast_.nodes[target];
    if (lhs.op != ScriptOp::Name) {
      fail_at(code_, token.pos,
              "the left side of '" + std::string(text(token)) + "' must be a blackboard key");
    }
    ScriptNode n;
    n.op = ScriptOp::Assign;
    n.assign = op;
    n.offset = static_cast<std::uint32_t>(token.pos);
    n.a = lhs.a;
    n.b = expression(0);
    n.assigns = true;
    return add(n, {n.b});
  }

  std::uint32_t ternary(std::uint32_t condition) {
    const Token question = advance();
    ScriptNode n;
    n.op = ScriptOp::Ternary;
    n.offset = static_cast<std::uint32_t>(question.pos);
    n.a = condition;
    n.b = expression(0);
    if (peek().type != Tok::Colon) {
      fail_at(code_, peek().pos, "expected ':' of '?', got " + describe(peek()));
    }
    advance();
    n.c = expression(kTernaryPower);
    return add(n, {n.a, n.b, n.c});
  }

  std::uint32_t chain(std::uint32_t first) {
    ScriptNode n;
    n.op = ScriptOp::Compare;
    n.offset = static_cast<std::uint32_t>(peek().pos);
    n.a = first;
    n.b = static_cast<std::uint32_t>(ast_.links.size());
    n.scratch = ast_.scratch_buffers++;
    std::vector<std::uint32_t> operands{first};
    std::vector<CompareLink> links;
    while (auto op = comparison(peek().type)) {
      advance();
      const std::uint32_t operand = expression(kComparisonPower + 1);
      links.push_back({*op, operand});
      operands.push_back(operand);
      n.rhs_assigns = n.rhs_assigns || ast_.nodes[operand].assigns;
    }
    ast_.links.insert(ast_.links.end(), links.begin(), links.end());
    n.c = static_cast<std::uint32_t>(links.size());
    for (std::uint32_t o : operands) {
      n.depth = std::max(n.depth, ast_.nodes[o].depth + 1);
      n.assigns = n.assigns || ast_.nodes[o].assigns;
    }
    return add(n, {});
  }

  std::string_view code_;
  std::vector<Token> tokens_;
  std::size_t index_ = 0;
  std::uint32_t nesting_ = 0;
  ScriptAst& ast_;
};

}  // namespace

std::shared_ptr<const ScriptAst> parse_script(std::string_view code) {
  auto ast = std::make_shared<ScriptAst>();
  ast->code = std::string(code);
  Parser parser(ast->code, Lexer(ast->code).tokens(), *ast);
  parser.statements();
  return ast;
}

}  // namespace linecrew::bt
