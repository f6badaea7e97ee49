// The scripting language: grammar (precedence, associativity, statements), types and
// conversions, blackboard binding, and parse / runtime errors with their columns.
#include <gtest/gtest.h>

#include <any>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "linecrew/bt/blackboard.hpp"
#include "linecrew/bt/script.hpp"

namespace bt = linecrew::bt;
using Type = bt::ScriptValue::Type;

namespace {
struct Env {
  bt::Blackboard::Ptr bb = bt::Blackboard::create();
  std::shared_ptr<bt::ScriptingEnums> enums =
      std::make_shared<bt::ScriptingEnums>(bt::ScriptingEnums{{"RED", 1}, {"BLUE", 2}});

  bt::ScriptValue run(const std::string& code) {
    scripts.push_back(std::make_unique<bt::Script>(bt::Script::compile(code, bb, enums)));
    return scripts.back()->evaluate();
  }
  double num(const std::string& code) {
    const bt::ScriptValue v = run(code);
    EXPECT_TRUE(v.is_number()) << code;
    return v.number;
  }
  std::string str(const std::string& code) {
    const bt::ScriptValue v = run(code);
    EXPECT_EQ(v.type, Type::String) << code;
    return std::string(v.text);
  }
  bool cond(const std::string& code) {
    scripts.push_back(std::make_unique<bt::Script>(bt::Script::compile(code, bb, enums)));
    return scripts.back()->evaluate_bool();
  }
  // Scripts are kept alive: string results point into their buffers.
  std::vector<std::unique_ptr<bt::Script>> scripts;
};

std::string parse_error(const std::string& code) {
  try {
    bt::parse_script(code);
  } catch (const bt::ScriptParseError& e) {
    return e.what();
  }
  return "(parsed)";
}

std::string runtime_error(Env& env, const std::string& code) {
  try {
    env.run(code);
  } catch (const bt::ScriptRuntimeError& e) {
    return e.what();
  }
  return "(ran)";
}
}  // namespace

TEST(ScriptGrammar, ArithmeticPrecedenceAndAssociativity) {
  Env env;
  EXPECT_EQ(env.num("1 + 2 * 3"), 7);
  EXPECT_EQ(env.num("(1 + 2) * 3"), 9);
  EXPECT_EQ(env.num("2 - 3 - 4"), -5);  // left-associative
  EXPECT_EQ(env.num("8 / 4 / 2"), 1);
  EXPECT_EQ(env.num("-2 * 3"), -6);  // prefix binds tightest
  EXPECT_EQ(env.num("- -2"), 2);
  EXPECT_EQ(env.num("10 - 2 * 3 + 1"), 5);
  EXPECT_EQ(env.num("1 | 2 & 3"), 3);   // & before |
  EXPECT_EQ(env.num("6 ^ 3 | 8"), 13);  // ^ and | share a level, left to right
  EXPECT_EQ(env.num("1 + 2 & 3"), 3);   // arithmetic before bitwise
  EXPECT_EQ(env.num("~0"), -1);
  EXPECT_EQ(env.num("5 & 3"), 1);
  EXPECT_EQ(env.num("0x1F + 0X10"), 47);
  EXPECT_EQ(env.num("1e3 + 2.5e-1"), 1000.25);
  EXPECT_TRUE(std::isinf(env.num("1 / 0")));
}

TEST(ScriptGrammar, LogicComparisonAndTernaryPrecedence) {
  Env env;
  EXPECT_TRUE(env.cond("1 + 2 < 4 && 3 > 2 || false"));
  EXPECT_TRUE(env.cond("false && false || true"));  // && before ||
  EXPECT_TRUE(env.cond("true || false && false == true"));
  EXPECT_TRUE(env.cond("!true == false"));  // (!true) == false
  EXPECT_TRUE(env.cond("1 < 2 < 3"));       // chained: 1<2 and 2<3
  EXPECT_FALSE(env.cond("1 < 2 == true"));  // chained: 1<2 and 2==true (2 != 1)
  EXPECT_FALSE(env.cond("3 > 2 > 1 == false"));
  EXPECT_EQ(env.num("true ? 1 : 2"), 1);
  EXPECT_EQ(env.num("false ? 1 : true ? 2 : 3"), 2);  // right-associative else branch
  EXPECT_EQ(env.num("1 > 2 ? 10 : 20 + 1"), 21);      // ?: below arithmetic
  EXPECT_EQ(env.str("'' ? 'non-empty' : 'empty'"), "empty");
  EXPECT_EQ(env.str("'x' ? 'non-empty' : 'empty'"), "non-empty");
}

TEST(ScriptGrammar, StatementsAndAssignments) {
  Env env;
  EXPECT_EQ(env.num("a := 1; b := a + 2; b"), 3);
  EXPECT_EQ(env.num("c := 1 d := c * 10"), 10);  // ';' is optional between statements
  EXPECT_EQ(env.num("e := 1;; e += 4;"), 5);
  EXPECT_EQ(env.num("f := g := 7; f + g"), 14);  // assignment is right-associative
  EXPECT_EQ(env.num("h := 2.0; h *= 3; h -= 1; h /= 2"), 2.5);
  EXPECT_EQ(env.num("k := 2; k *= 3; k -= 1"), 5);  // an integer entry stays an integer
  EXPECT_NE(runtime_error(env, "k /= 2").find("column 3: cannot store 2.5 in the integer entry"),
            std::string::npos);
  EXPECT_EQ(env.num("x := 5; y := x > 3 ? x * 2 : 0"), 10);
  EXPECT_EQ(env.str("s := 'ab'; s += 'cd'; s"), "abcd");
  EXPECT_EQ(env.bb->get<std::string>("s"), "abcd");
}

TEST(ScriptGrammar, StringsConcatAndComparisons) {
  Env env;
  EXPECT_EQ(env.str("'a' .. \"b\""), "ab");
  EXPECT_EQ(env.str("'s' + 't'"), "st");
  EXPECT_EQ(env.str("'n=' .. 3 .. ' x=' .. 1.5"), "n=3 x=1.5");
  EXPECT_EQ(env.str("'flag ' .. true"), "flag true");
  EXPECT_EQ(env.str("'a b;c'"), "a b;c");
  EXPECT_TRUE(env.cond("'abc' < 'abd'"));
  EXPECT_TRUE(env.cond("'10' < '9'"));  // strings compare as text
  EXPECT_FALSE(env.cond("'10' < 9"));   // string vs number compares as numbers
  EXPECT_TRUE(env.cond("'true' == 1"));
  EXPECT_TRUE(env.cond("'RED' == 1"));        // an enum name in a string
  EXPECT_TRUE(env.cond("0.1 + 0.2 == 0.3"));  // equality within float epsilon
  EXPECT_TRUE(env.cond("1.0000001 == 1"));
  EXPECT_FALSE(env.cond("1.001 == 1"));
  // Only == and != use the epsilon; the orderings compare plainly (as BT.CPP).
  EXPECT_TRUE(env.cond("1.00000001 < 1.0000001 && 1.0000001 == 1.00000001"));
  EXPECT_FALSE(env.cond("0 / 0 < 1 || 0 / 0 >= 1 || 0 / 0 == 0 / 0"));  // nan
  EXPECT_TRUE(env.cond("0 / 0 != 0 / 0"));
  EXPECT_TRUE(env.cond("'a' != 'b'"));
}

TEST(ScriptTypes, StoredTypesFollowTheValue) {
  Env env;
  env.run("i := 1; r := 1.5; s := 'q'; b := true; sum := 1 + 1; half := 1 / 2; neg := -3");
  const auto holds = [&](const char* key) -> const std::any& {
    return env.bb->find_entry(key)->value;
  };
  EXPECT_NE(std::any_cast<std::int64_t>(&holds("i")), nullptr);
  EXPECT_NE(std::any_cast<double>(&holds("r")), nullptr);
  EXPECT_NE(std::any_cast<std::string>(&holds("s")), nullptr);
  EXPECT_NE(std::any_cast<bool>(&holds("b")), nullptr);
  EXPECT_NE(std::any_cast<std::int64_t>(&holds("sum")), nullptr);  // integers stay integers
  EXPECT_NE(std::any_cast<double>(&holds("half")), nullptr);       // division gives a real
  EXPECT_EQ(env.bb->get<int>("neg"), -3);
  EXPECT_EQ(env.bb->get<std::string>("sum"), "2");
}

TEST(ScriptTypes, ExistingEntriesKeepTheirType) {
  Env env;
  env.bb->set("n", 5);
  env.bb->set("f", 1.5f);
  env.run("n += 1; f = 2");
  EXPECT_EQ(*std::any_cast<int>(&env.bb->find_entry("n")->value), 6);
  EXPECT_EQ(*std::any_cast<float>(&env.bb->find_entry("f")->value), 2.0f);
  EXPECT_EQ(runtime_error(env, "n = 2.5"), "column 3: cannot store 2.5 in the integer entry 'n'");
  env.bb->set("text", std::string("3"));
  EXPECT_EQ(env.num("text * 2"), 6);  // a numeric string is a number where one is needed
  env.run("text = 4");                // a string entry given a number takes the number
  EXPECT_NE(std::any_cast<std::int64_t>(&env.bb->find_entry("text")->value), nullptr);
  env.bb->set("n", 5);
  env.run("n = '7'");  // ... and a number entry given a numeric string
  EXPECT_EQ(env.bb->get<int>("n"), 7);
}

TEST(ScriptTypes, EnumsAndRootKeys) {
  Env env;
  EXPECT_TRUE(env.cond("c := BLUE; c == BLUE && c != RED && RED == 1"));
  EXPECT_EQ(env.bb->get<int>("c"), 2);
  auto child = bt::Blackboard::create(env.bb);
  auto s = bt::Script::compile("@g := 3; local := @g + 1", child, env.enums);
  s.evaluate();
  EXPECT_EQ(env.bb->get<int>("g"), 3);
  EXPECT_EQ(child->get<int>("local"), 4);
  EXPECT_FALSE(env.bb->contains("local"));
}

TEST(ScriptSemantics, LogicEvaluatesBothSidesComparisonChainsStopEarly) {
  Env env;
  EXPECT_FALSE(env.cond("false && (x := 1)"));
  EXPECT_EQ(env.bb->get<int>("x"), 1);  // no short circuit, as BT.CPP
  EXPECT_FALSE(env.cond("1 > 2 > (y := 5)"));
  EXPECT_FALSE(env.bb->contains("y"));  // a false link ends the chain
  EXPECT_EQ(env.num("false ? (z := 1) : 2"), 2);
  EXPECT_FALSE(env.bb->contains("z"));  // only the chosen branch runs
}

TEST(ScriptSemantics, StringOperandSurvivesAnAssignmentOnTheRight) {
  Env env;
  env.run("s := 'a fairly long string to be replaced'");
  // The left operand points into s; the right side overwrites s before the concatenation.
  EXPECT_EQ(env.str("s .. (s := 'tiny')"), "a fairly long string to be replacedtiny");
  EXPECT_TRUE(env.cond("s == (s := 'other') || s == 'other'"));
}

TEST(ScriptSemantics, ConditionsReadStringsAsBooleans) {
  Env env;
  env.bb->set("yes", std::string("true"));
  env.bb->set("no", std::string("FALSE"));
  env.bb->set("one", std::string("1"));
  env.bb->set("word", std::string("maybe"));
  EXPECT_TRUE(env.cond("yes"));
  EXPECT_FALSE(env.cond("no"));
  EXPECT_TRUE(env.cond("one"));
  EXPECT_TRUE(env.cond("!no"));
  EXPECT_THROW(env.cond("word"), bt::ScriptRuntimeError);
}

TEST(ScriptErrors, RuntimeErrorsNameTheColumn) {
  Env env;
  EXPECT_EQ(runtime_error(env, "1 + v"), "column 5: 'v' is not set");
  EXPECT_EQ(runtime_error(env, "w = 1"), "column 3: 'w' does not exist yet: use ':=' to create it");
  EXPECT_EQ(runtime_error(env, "u += 1"), "column 3: 'u' is not set");
  env.bb->set("word", std::string("abc"));
  EXPECT_EQ(runtime_error(env, "word * 2"), "column 6: the string 'abc' is not a number");
  EXPECT_EQ(runtime_error(env, "1.5 | 1"), "column 5: bitwise operators need integers");
  env.bb->set("odd", std::make_shared<int>(1));
  EXPECT_EQ(runtime_error(env, "odd == 1"),
            "column 1: 'odd' holds a value that is neither a number nor a string");
}

TEST(ScriptErrors, ParseErrorsNameTheColumn) {
  EXPECT_EQ(parse_error("1 +"), "column 4: expected an operand, got the end of the script");
  EXPECT_EQ(parse_error("(1 + 2"), "column 7: expected ')', got the end of the script");
  EXPECT_EQ(parse_error("a + b := 3"), "column 7: the left side of ':=' must be a blackboard key");
  EXPECT_EQ(parse_error("x = 'abc"), "column 5: unterminated string");
  EXPECT_EQ(parse_error("3x"), "column 1: invalid number '3x'");
  EXPECT_EQ(parse_error("1."), "column 1: invalid number '1.'");
  EXPECT_EQ(parse_error("a $ b"), "column 3: unexpected character '$'");
  EXPECT_EQ(parse_error("   "), "column 1: empty script");
  EXPECT_EQ(parse_error("; a := 1"), "column 1: expected an operand, got ';'");
  EXPECT_EQ(parse_error("x ? 1"), "column 6: expected ':' of '?', got the end of the script");
  EXPECT_EQ(parse_error("@ := 1"), "column 1: '@' must be followed by a name");
  EXPECT_EQ(parse_error("a := 1\nb := )"), "line 2, column 6: expected an operand, got ')'");
  EXPECT_EQ(parse_error("1 == == 2"), "column 6: expected an operand, got '=='");
}

TEST(ScriptErrors, DepthIsBounded) {
  EXPECT_EQ(parse_error(std::string(300, '(') + "1" + std::string(300, ')')),
            "column 201: expression nested deeper than 200 levels");
  std::string sum = "1";
  for (int i = 0; i < 500; ++i) sum += "+1";
  EXPECT_NE(parse_error(sum).find("expression nested deeper than 200 levels"), std::string::npos);
  std::string chain = "a";
  for (int i = 0; i < 500; ++i) chain += " := a";
  EXPECT_NE(parse_error(chain).find("nested deeper than 200 levels"), std::string::npos);
}

TEST(ScriptErrors, AssigningAnEnumIsRefused) {
  Env env;
  try {
    env.run("x := 1; RED := 2");
    FAIL() << "no error";
  } catch (const bt::ScriptParseError& e) {
    EXPECT_STREQ(e.what(), "column 13: cannot assign to 'RED': it is a registered enum");
    EXPECT_EQ(e.column(), 13);
  }
}
