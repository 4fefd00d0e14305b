#include <catch2/catch.hpp>

#include <numbers>
#include <stdexcept>

#include "sextic/support/expression.hpp"

using sextic::evaluate_expression;

TEST_CASE("expressions accept numbers and simple arithmetic with pi") {
  CHECK(evaluate_expression("144") == 144.0);
  CHECK(evaluate_expression("-264") == -264.0);
  CHECK(evaluate_expression("12e-5") == Approx(12e-5));
  CHECK(evaluate_expression("-0.3314e-4") == Approx(-0.3314e-4));
  CHECK(evaluate_expression("2*pi/5") == Approx(2.0 * std::numbers::pi / 5.0));
  CHECK(evaluate_expression("-pi/4") == Approx(-std::numbers::pi / 4.0));
  CHECK(evaluate_expression(" (1 + 2) * 3 ") == 9.0);
  CHECK(evaluate_expression("2^3^2") == 512.0);
  CHECK(evaluate_expression("-2^2") == -4.0);
  CHECK(evaluate_expression("deg(90)") == Approx(std::numbers::pi / 2.0));
  CHECK(evaluate_expression("1 - 2 - 3") == -4.0);
  CHECK(evaluate_expression("8 / 4 / 2") == 1.0);
}

TEST_CASE("malformed expressions are rejected with a reason") {
  CHECK_THROWS_WITH(evaluate_expression(""), Catch::Contains("empty"));
  CHECK_THROWS_WITH(evaluate_expression("abc"), Catch::Contains("unknown name 'abc'"));
  CHECK_THROWS_WITH(evaluate_expression("2*"), Catch::Contains("missing operand"));
  CHECK_THROWS_WITH(evaluate_expression("(1+2"), Catch::Contains("missing ')'"));
  CHECK_THROWS_WITH(evaluate_expression("1/0"), Catch::Contains("division by zero"));
  CHECK_THROWS_WITH(evaluate_expression("1 2"), Catch::Contains("unexpected '2'"));
  CHECK_THROWS_WITH(evaluate_expression("1e999"), Catch::Contains("not finite"));
  CHECK_THROWS_WITH(evaluate_expression("1.2.3"), Catch::Contains("malformed number"));
}

TEST_CASE("a non-ASCII character is quoted whole, and a Unicode minus says to write '-'") {
  // U+2212 MINUS SIGN, as a word processor writes it: before, only its first byte was quoted.
  CHECK_THROWS_WITH(evaluate_expression("\xE2\x88\x92" "0.2e-4"),
                    Catch::Contains("unexpected '\xE2\x88\x92' (a Unicode dash: write the ASCII minus '-')"));
  CHECK_THROWS_WITH(evaluate_expression("1 \xE2\x80\x93 2"), Catch::Contains("'\xE2\x80\x93' (a Unicode dash"));
  CHECK_THROWS_WITH(evaluate_expression("2\xC2\xB0"), Catch::Contains("unexpected '\xC2\xB0' (not an ASCII character)"));
  // A truncated sequence at the end is quoted as far as it goes, never past the text.
  CHECK_THROWS_WITH(evaluate_expression("1 \xE2\x88"), Catch::Contains("'\xE2\x88' (not an ASCII character)"));
}
