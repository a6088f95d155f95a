// The Bottle value model: a Bottle is a list of Values; a Value is one typed element
// (the integer widths, vocabs, float32/float64, string, blob, or a nested list). The type
// is kept exactly, so that a decoded message re-encodes to the same bytes.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace periskin::yarp {

class Bottle;

enum class ValueType {
  kInt8,
  kInt16,
  kInt32,
  kInt64,
  kVocab32,
  kVocab64,  // YARP 4.0 only
  kFloat32,
  kFloat64,
  kString,
  kBlob,
  kList,
};

const char* to_string(ValueType t);

/// Pack up to 4 (Vocab32) or 8 (Vocab64) chars, first char in the lowest byte.
std::int64_t vocab_encode(std::string_view text);
/// The chars of a vocab code, stopping at the first NUL byte.
std::string vocab_decode(std::int64_t code);

/// One Bottle element.
class Value {
 public:
  Value();  // an empty list
  Value(const Value& other);
  Value(Value&&) noexcept = default;
  Value& operator=(const Value& other);
  Value& operator=(Value&&) noexcept = default;
  ~Value();

  // --- factories ---
  static Value int8(std::int8_t v);
  static Value int16(std::int16_t v);
  static Value int32(std::int32_t v);
  static Value int64(std::int64_t v);
  /// INT32 if v fits, otherwise INT64 (what YARP does for text integers).
  static Value integer(std::int64_t v);
  static Value vocab32(std::string_view text);
  static Value vocab32_code(std::int32_t code);
  static Value vocab64(std::string_view text);
  static Value vocab64_code(std::int64_t code);
  static Value float32(float v);
  static Value float64(double v);
  static Value string(std::string v);
  static Value blob(std::string bytes);
  static Value list(Bottle b);

  ValueType type() const { return type_; }
  bool is_int() const;    ///< any integer width
  bool is_float() const;  ///< float32 or float64
  bool is_vocab() const;
  bool is_string() const { return type_ == ValueType::kString; }
  bool is_blob() const { return type_ == ValueType::kBlob; }
  bool is_list() const { return type_ == ValueType::kList; }

  /// The integer (ints and vocab codes). Throws core::InputError for other types.
  std::int64_t as_int() const;
  /// The number: float or int converted. Throws core::InputError for non-numbers.
  double as_double() const;
  /// The string or blob bytes, or a vocab's chars. Throws for other types.
  const std::string& as_string() const;
  std::string as_vocab() const;
  const Bottle& as_list() const;
  Bottle& as_list();

  bool operator==(const Value& other) const;
  bool operator!=(const Value& other) const { return !(*this == other); }

 private:
  explicit Value(ValueType t) : type_(t) {}

  ValueType type_;
  std::int64_t int_ = 0;
  double float_ = 0.0;
  std::string text_;
  std::unique_ptr<Bottle> list_;
};

/// A list of Values (a YARP Bottle). Also the value model of yarp::sig::Vector: a Bottle
/// whose elements are all float64.
class Bottle {
 public:
  Bottle() = default;
  Bottle(std::initializer_list<Value> values) : items_(values) {}

  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  const Value& operator[](std::size_t i) const { return items_[i]; }
  Value& operator[](std::size_t i) { return items_[i]; }
  /// Element i; throws core::InputError when out of range.
  const Value& at(std::size_t i) const;
  const std::vector<Value>& items() const { return items_; }
  std::vector<Value>::const_iterator begin() const { return items_.begin(); }
  std::vector<Value>::const_iterator end() const { return items_.end(); }

  Bottle& add(Value v);
  Bottle& add_int32(std::int32_t v) { return add(Value::int32(v)); }
  Bottle& add_int64(std::int64_t v) { return add(Value::int64(v)); }
  Bottle& add_float64(double v) { return add(Value::float64(v)); }
  Bottle& add_string(std::string v) { return add(Value::string(std::move(v))); }
  Bottle& add_vocab32(std::string_view v) { return add(Value::vocab32(v)); }
  /// Appends an empty nested list and returns it.
  Bottle& add_list();
  void clear() { items_.clear(); }
  void reserve(std::size_t n) { items_.reserve(n); }

  /// A Bottle of float64 values (the yarp::sig::Vector layout).
  static Bottle from_doubles(const std::vector<double>& values);
  /// Every element as a double (throws core::InputError on a non-number).
  std::vector<double> to_doubles() const;

  /// The value following the first element whose string/vocab equals key, or nullptr
  /// (YARP's Bottle::find, used for "(key value)" replies).
  const Value* find(std::string_view key) const;

  bool operator==(const Bottle& other) const { return items_ == other.items_; }
  bool operator!=(const Bottle& other) const { return !(*this == other); }

  /// The text form (bottle_text.h).
  std::string to_string() const;

 private:
  std::vector<Value> items_;
};

/// The text form, for logs and test failure messages.
std::ostream& operator<<(std::ostream& os, const Bottle& b);
std::ostream& operator<<(std::ostream& os, const Value& v);

}  // namespace periskin::yarp
