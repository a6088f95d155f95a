// Text Bottle parser and printer (bottle_text.h).
#include "plugins/yarp/wire/bottle_text.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool ends_bare(char c) {
  return is_space(c) || c == '(' || c == ')' || c == '[' || c == ']' || c == '{' || c == '}' ||
         c == '"';
}

// A bare token that looks like an integer: [+-]digits, or 0x with 1..8 hex digits.
bool parse_integer(const std::string& tok, Value& out) {
  std::size_t i = 0;
  if (tok.size() > 2 && tok[0] == '0' && (tok[1] == 'x' || tok[1] == 'X')) {
    if (tok.size() > 10) return false;
    std::uint64_t v = 0;
    for (i = 2; i < tok.size(); ++i) {
      const char c = tok[i];
      int d;
      if (is_digit(c)) d = c - '0';
      else if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
      else if (c >= 'A' && c <= 'F') d = c - 'A' + 10;
      else return false;
      v = v * 16 + static_cast<std::uint64_t>(d);
    }
    out = Value::integer(static_cast<std::int64_t>(v));
    return true;
  }
  if (tok[0] == '-' || tok[0] == '+') i = 1;
  if (i == tok.size()) return false;
  for (std::size_t j = i; j < tok.size(); ++j) {
    if (!is_digit(tok[j])) return false;
  }
  errno = 0;
  const long long v = std::strtoll(tok.c_str(), nullptr, 10);
  if (errno == ERANGE) {
    out = Value::float64(std::strtod(tok.c_str(), nullptr));
  } else {
    out = Value::integer(v);
  }
  return true;
}

// A bare token that looks like a float: a full strtod parse containing '.' or 'e'.
bool parse_float(const std::string& tok, Value& out) {
  if (tok == "inf" || tok == "+inf") { out = Value::float64(std::numeric_limits<double>::infinity()); return true; }
  if (tok == "-inf") { out = Value::float64(-std::numeric_limits<double>::infinity()); return true; }
  if (tok == "nan") { out = Value::float64(std::numeric_limits<double>::quiet_NaN()); return true; }
  const char c0 = tok[0];
  if (!(is_digit(c0) || c0 == '-' || c0 == '+' || c0 == '.')) return false;
  if (tok.find_first_of(".eE") == std::string::npos) return false;
  if (tok.find_first_of("xXnN") != std::string::npos) return false;  // no hex floats, inf, nan
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (end != tok.c_str() + tok.size()) return false;
  out = Value::float64(v);
  return true;
}

class TextParser {
 public:
  TextParser(std::string_view text, WireVersion version, const DecodeLimits& limits)
      : s_(text), version_(version), limits_(limits) {}

  Bottle parse_top() {
    Bottle b = parse_list('\0', 1);
    return b;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw WireError("text Bottle, column " + std::to_string(pos_ + 1) + ": " + what);
  }

  void skip_space() {
    while (pos_ < s_.size() && is_space(s_[pos_])) ++pos_;
  }

  Bottle parse_list(char close, std::size_t depth) {
    if (depth > limits_.max_depth) fail("lists nested deeper than " + std::to_string(limits_.max_depth));
    Bottle b;
    for (;;) {
      skip_space();
      if (pos_ >= s_.size()) {
        if (close != '\0') fail(std::string("missing '") + close + "'");
        return b;
      }
      const char c = s_[pos_];
      if (c == close) {
        ++pos_;
        return b;
      }
      if (b.size() >= limits_.max_list_length) fail("list longer than the limit");
      if (c == ')' || c == ']' || c == '}') fail(std::string("unexpected '") + c + "'");
      if (c == '(') {
        ++pos_;
        b.add(Value::list(parse_list(')', depth + 1)));
      } else if (c == '[') {
        b.add(parse_vocab());
      } else if (c == '{') {
        b.add(parse_blob());
      } else if (c == '"') {
        b.add(Value::string(parse_quoted()));
      } else {
        b.add(parse_bare());
      }
    }
  }

  Value parse_vocab() {
    const std::size_t start = ++pos_;
    while (pos_ < s_.size() && s_[pos_] != ']') ++pos_;
    if (pos_ >= s_.size()) fail("missing ']'");
    const std::string_view text = s_.substr(start, pos_ - start);
    ++pos_;
    if (text.size() <= 4) return Value::vocab32(text);
    if (version_ == WireVersion::kYarp4 && text.size() <= 8) return Value::vocab64(text);
    fail("vocab [" + std::string(text) + "] is longer than " +
         (version_ == WireVersion::kYarp4 ? "8" : "4") + " chars");
  }

  Value parse_blob() {
    ++pos_;
    std::string bytes;
    for (;;) {
      skip_space();
      if (pos_ >= s_.size()) fail("missing '}'");
      if (s_[pos_] == '}') {
        ++pos_;
        return Value::blob(std::move(bytes));
      }
      const std::size_t start = pos_;
      while (pos_ < s_.size() && is_digit(s_[pos_])) ++pos_;
      if (pos_ == start || pos_ - start > 3) fail("blob bytes must be decimal 0..255");
      const int v = std::atoi(std::string(s_.substr(start, pos_ - start)).c_str());
      if (v > 255) fail("blob byte " + std::to_string(v) + " out of range");
      if (bytes.size() >= limits_.max_string_bytes) fail("blob longer than the limit");
      bytes.push_back(static_cast<char>(v));
    }
  }

  std::string parse_quoted() {
    ++pos_;
    std::string out;
    for (;;) {
      if (pos_ >= s_.size()) fail("missing closing '\"'");
      const char c = s_[pos_++];
      if (c == '"') return out;
      if (out.size() >= limits_.max_string_bytes) fail("string longer than the limit");
      if (c != '\\') {
        out.push_back(c);
        continue;
      }
      if (pos_ >= s_.size()) fail("dangling '\\'");
      const char e = s_[pos_++];
      switch (e) {
        case 'n': out.push_back('\n'); break;
        case 'r': out.push_back('\r'); break;
        case 't': out.push_back('\t'); break;
        case '0': out.push_back('\0'); break;
        case '\\': out.push_back('\\'); break;
        case '"': out.push_back('"'); break;
        default: out.push_back('\\'); out.push_back(e); break;
      }
    }
  }

  Value parse_bare() {
    const std::size_t start = pos_;
    while (pos_ < s_.size() && !ends_bare(s_[pos_])) ++pos_;
    const std::string tok(s_.substr(start, pos_ - start));
    if (tok == "true") return Value::vocab32_code('1');
    if (tok == "false") return Value::vocab32_code(0);
    Value v;
    if (parse_integer(tok, v)) return v;
    if (parse_float(tok, v)) return v;
    return Value::string(tok);
  }

  std::string_view s_;
  WireVersion version_;
  const DecodeLimits& limits_;
  std::size_t pos_ = 0;
};

bool bare_string_ok(const std::string& s) {
  if (s.empty() || s == "true" || s == "false") return false;
  if (!is_alpha(s[0]) && s[0] != '_') return false;
  for (char c : s) {
    if (!(is_alpha(c) || is_digit(c) || c == '_' || c == '.' || c == '-')) return false;
  }
  return true;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\0': out += "\\0"; break;
      case '\\': out += "\\\\"; break;
      case '"': out += "\\\""; break;
      default: out.push_back(c);
    }
  }
  out.push_back('"');
  return out;
}

std::string format_float(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.21g", v);
  std::string s = buf;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

Bottle parse_text(std::string_view text, WireVersion version, const DecodeLimits& limits) {
  if (text.size() > limits.max_message_bytes) throw WireError("text Bottle larger than the limit");
  return TextParser(text, version, limits).parse_top();
}

std::string format_value(const Value& v) {
  switch (v.type()) {
    case ValueType::kInt8:
    case ValueType::kInt16:
    case ValueType::kInt32:
    case ValueType::kInt64: return std::to_string(v.as_int());
    case ValueType::kVocab32:
    case ValueType::kVocab64: return "[" + v.as_vocab() + "]";
    case ValueType::kFloat32:
    case ValueType::kFloat64: return format_float(v.as_double());
    case ValueType::kString: {
      const std::string& s = v.as_string();
      return bare_string_ok(s) ? s : quote(s);
    }
    case ValueType::kBlob: {
      std::string out = "{";
      const std::string& s = v.as_string();
      for (std::size_t i = 0; i < s.size(); ++i) {
        if (i) out.push_back(' ');
        out += std::to_string(static_cast<unsigned char>(s[i]));
      }
      return out + "}";
    }
    case ValueType::kList: return "(" + format_text(v.as_list()) + ")";
  }
  return "";
}

std::string format_text(const Bottle& b) {
  std::string out;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (i) out.push_back(' ');
    out += format_value(b[i]);
  }
  return out;
}

}  // namespace periskin::yarp
