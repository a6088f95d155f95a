// The Bottle and Value classes (bottle.h).
#include "plugins/yarp/wire/bottle.h"

#include <cmath>
#include <limits>
#include <ostream>

#include "engine/core/error.h"
#include "plugins/yarp/wire/bottle_text.h"

namespace periskin::yarp {

const char* to_string(ValueType t) {
  switch (t) {
    case ValueType::kInt8: return "int8";
    case ValueType::kInt16: return "int16";
    case ValueType::kInt32: return "int32";
    case ValueType::kInt64: return "int64";
    case ValueType::kVocab32: return "vocab32";
    case ValueType::kVocab64: return "vocab64";
    case ValueType::kFloat32: return "float32";
    case ValueType::kFloat64: return "float64";
    case ValueType::kString: return "string";
    case ValueType::kBlob: return "blob";
    case ValueType::kList: return "list";
  }
  return "?";
}

std::int64_t vocab_encode(std::string_view text) {
  if (text.size() > 8) throw core::InputError("vocab longer than 8 chars: '" + std::string(text) + "'");
  std::uint64_t code = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    code |= static_cast<std::uint64_t>(static_cast<unsigned char>(text[i])) << (8 * i);
  }
  return static_cast<std::int64_t>(code);
}

std::string vocab_decode(std::int64_t code) {
  std::string s;
  auto u = static_cast<std::uint64_t>(code);
  for (int i = 0; i < 8; ++i) {
    const char c = static_cast<char>(u & 0xff);
    if (c == '\0') break;
    s.push_back(c);
    u >>= 8;
  }
  return s;
}

// --- Value ---

Value::Value() : type_(ValueType::kList), list_(std::make_unique<Bottle>()) {}

Value::Value(const Value& other)
    : type_(other.type_), int_(other.int_), float_(other.float_), text_(other.text_) {
  if (other.list_) list_ = std::make_unique<Bottle>(*other.list_);
}

Value& Value::operator=(const Value& other) {
  if (this != &other) {
    Value copy(other);
    *this = std::move(copy);
  }
  return *this;
}

Value::~Value() = default;

Value Value::int8(std::int8_t v) {
  Value x(ValueType::kInt8);
  x.int_ = v;
  return x;
}

Value Value::int16(std::int16_t v) {
  Value x = int8(0);
  x.type_ = ValueType::kInt16;
  x.int_ = v;
  return x;
}

Value Value::int32(std::int32_t v) {
  Value x = int8(0);
  x.type_ = ValueType::kInt32;
  x.int_ = v;
  return x;
}

Value Value::int64(std::int64_t v) {
  Value x = int8(0);
  x.type_ = ValueType::kInt64;
  x.int_ = v;
  return x;
}

Value Value::integer(std::int64_t v) {
  if (v >= std::numeric_limits<std::int32_t>::min() &&
      v <= std::numeric_limits<std::int32_t>::max()) {
    return int32(static_cast<std::int32_t>(v));
  }
  return int64(v);
}

Value Value::vocab32(std::string_view text) {
  if (text.size() > 4) throw core::InputError("vocab32 longer than 4 chars: '" + std::string(text) + "'");
  return vocab32_code(static_cast<std::int32_t>(vocab_encode(text)));
}

Value Value::vocab32_code(std::int32_t code) {
  Value x = int8(0);
  x.type_ = ValueType::kVocab32;
  x.int_ = static_cast<std::int64_t>(static_cast<std::uint32_t>(code));
  return x;
}

Value Value::vocab64(std::string_view text) { return vocab64_code(vocab_encode(text)); }

Value Value::vocab64_code(std::int64_t code) {
  Value x = int8(0);
  x.type_ = ValueType::kVocab64;
  x.int_ = code;
  return x;
}

Value Value::float32(float v) {
  Value x = int8(0);
  x.type_ = ValueType::kFloat32;
  x.float_ = v;
  return x;
}

Value Value::float64(double v) {
  Value x = int8(0);
  x.type_ = ValueType::kFloat64;
  x.float_ = v;
  return x;
}

Value Value::string(std::string v) {
  Value x = int8(0);
  x.type_ = ValueType::kString;
  x.text_ = std::move(v);
  return x;
}

Value Value::blob(std::string bytes) {
  Value x = string(std::move(bytes));
  x.type_ = ValueType::kBlob;
  return x;
}

Value Value::list(Bottle b) {
  Value x;
  *x.list_ = std::move(b);
  return x;
}

bool Value::is_int() const {
  return type_ == ValueType::kInt8 || type_ == ValueType::kInt16 || type_ == ValueType::kInt32 ||
         type_ == ValueType::kInt64;
}

bool Value::is_float() const { return type_ == ValueType::kFloat32 || type_ == ValueType::kFloat64; }

bool Value::is_vocab() const { return type_ == ValueType::kVocab32 || type_ == ValueType::kVocab64; }

std::int64_t Value::as_int() const {
  if (!is_int() && !is_vocab()) {
    throw core::InputError(std::string("yarp: expected an integer, found a ") + yarp::to_string(type_));
  }
  return int_;
}

double Value::as_double() const {
  if (is_float()) return float_;
  if (is_int()) return static_cast<double>(int_);
  throw core::InputError(std::string("yarp: expected a number, found a ") + yarp::to_string(type_));
}

const std::string& Value::as_string() const {
  if (type_ != ValueType::kString && type_ != ValueType::kBlob) {
    throw core::InputError(std::string("yarp: expected a string, found a ") + yarp::to_string(type_));
  }
  return text_;
}

std::string Value::as_vocab() const {
  if (!is_vocab()) {
    throw core::InputError(std::string("yarp: expected a vocab, found a ") + yarp::to_string(type_));
  }
  return vocab_decode(int_);
}

const Bottle& Value::as_list() const {
  if (!list_) {
    throw core::InputError(std::string("yarp: expected a list, found a ") + yarp::to_string(type_));
  }
  return *list_;
}

Bottle& Value::as_list() {
  if (!list_) {
    throw core::InputError(std::string("yarp: expected a list, found a ") + yarp::to_string(type_));
  }
  return *list_;
}

bool Value::operator==(const Value& other) const {
  if (type_ != other.type_) return false;
  switch (type_) {
    case ValueType::kFloat32:
    case ValueType::kFloat64:
      // Bitwise-equal NaNs compare equal, so decoded messages compare as expected.
      return float_ == other.float_ || (std::isnan(float_) && std::isnan(other.float_));
    case ValueType::kString:
    case ValueType::kBlob: return text_ == other.text_;
    case ValueType::kList: return *list_ == *other.list_;
    default: return int_ == other.int_;
  }
}

// --- Bottle ---

const Value& Bottle::at(std::size_t i) const {
  if (i >= items_.size()) {
    throw core::InputError("yarp: Bottle index " + std::to_string(i) + " out of range (size " +
                           std::to_string(items_.size()) + ")");
  }
  return items_[i];
}

Bottle& Bottle::add(Value v) {
  items_.push_back(std::move(v));
  return *this;
}

Bottle& Bottle::add_list() {
  items_.push_back(Value::list(Bottle{}));
  return items_.back().as_list();
}

Bottle Bottle::from_doubles(const std::vector<double>& values) {
  Bottle b;
  b.reserve(values.size());
  for (double v : values) b.add_float64(v);
  return b;
}

std::vector<double> Bottle::to_doubles() const {
  std::vector<double> out;
  out.reserve(items_.size());
  for (const auto& v : items_) out.push_back(v.as_double());
  return out;
}

const Value* Bottle::find(std::string_view key) const {
  for (std::size_t i = 0; i + 1 < items_.size(); ++i) {
    const Value& v = items_[i];
    if ((v.is_string() && v.as_string() == key) || (v.is_vocab() && v.as_vocab() == key)) {
      return &items_[i + 1];
    }
  }
  return nullptr;
}

std::string Bottle::to_string() const { return format_text(*this); }

std::ostream& operator<<(std::ostream& os, const Bottle& b) { return os << format_text(b); }
std::ostream& operator<<(std::ostream& os, const Value& v) { return os << format_value(v); }

}  // namespace periskin::yarp
