#include "sextic/support/expression.hpp"

#include <cctype>
#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sextic {
namespace {

// Recursive descent over:  sum := product (('+'|'-') product)*
//                          product := unary (('*'|'/') unary)*
//                          unary := ('-'|'+') unary | power
//                          power := atom ('^' unary)?
//                          atom := number | name | name '(' sum ')' | '(' sum ')'
class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  double parse() {
    skip_space();
    if (pos_ == text_.size()) throw std::invalid_argument("empty value");
    const double value = sum();
    skip_space();
    if (pos_ != text_.size()) fail("unexpected " + character_at(pos_));
    if (!std::isfinite(value)) throw std::invalid_argument("value is not finite");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(what + " in '" + std::string(text_) + "'");
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double sum() {
    double value = product();
    for (;;) {
      if (accept('+'))
        value += product();
      else if (accept('-'))
        value -= product();
      else
        return value;
    }
  }
  double product() {
    double value = unary();
    for (;;) {
      if (accept('*'))
        value *= unary();
      else if (accept('/')) {
        const double divisor = unary();
        if (divisor == 0.0) fail("division by zero");
        value /= divisor;
      } else
        return value;
    }
  }
  double unary() {
    if (accept('-')) return -unary();
    if (accept('+')) return unary();
    return power();
  }
  double power() {
    const double base = atom();
    if (accept('^')) return std::pow(base, unary());
    return base;
  }
  double atom() {
    skip_space();
    if (pos_ == text_.size()) fail("missing operand");
    if (accept('(')) {
      const double value = sum();
      if (!accept(')')) fail("missing ')'");
      return value;
    }
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c))) return named();
    fail("unexpected " + character_at(pos_));
  }
  // The character at `at`, quoted: a whole UTF-8 sequence rather than its first byte, with a hint
  // for the look-alikes of '-' that word processors and web pages write.
  std::string character_at(std::size_t at) const {
    const auto lead = static_cast<unsigned char>(text_[at]);
    if (lead < 0x80) return "'" + std::string(1, text_[at]) + "'";
    const std::size_t length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 1;
    const std::string character(text_.substr(at, std::min(length, text_.size() - at)));
    if (character == "\u2212" || character == "\u2013" || character == "\u2014")
      return "'" + character + "' (a Unicode dash: write the ASCII minus '-')";
    return "'" + character + "' (not an ASCII character)";
  }
  double number() {
    // strtod wants a terminated string; copy only the number's characters.
    std::size_t end = pos_;
    while (end < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[end])) || text_[end] == '.' ||
                                  text_[end] == 'e' || text_[end] == 'E' ||
                                  ((text_[end] == '-' || text_[end] == '+') && end > pos_ &&
                                   (text_[end - 1] == 'e' || text_[end - 1] == 'E'))))
      ++end;
    const std::string digits(text_.substr(pos_, end - pos_));
    char* stop = nullptr;
    const double value = std::strtod(digits.c_str(), &stop);
    if (stop != digits.c_str() + digits.size()) fail("malformed number '" + digits + "'");
    pos_ = end;
    return value;
  }
  double named() {
    std::size_t end = pos_;
    while (end < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[end])) || text_[end] == '_')) ++end;
    const std::string name(text_.substr(pos_, end - pos_));
    pos_ = end;
    if (name == "pi") return std::numbers::pi;
    if (name == "e") return std::numbers::e;
    if (name == "deg") {
      if (!accept('(')) fail("deg needs '('");
      const double value = sum();
      if (!accept(')')) fail("missing ')'");
      return value * std::numbers::pi / 180.0;
    }
    fail("unknown name '" + name + "' (known: pi, e, deg(x))");
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

double evaluate_expression(std::string_view text) { return Parser(text).parse(); }

}  // namespace sextic
