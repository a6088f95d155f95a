// Binary Bottle codec (bottle_codec.h).
#include "plugins/yarp/wire/bottle_codec.h"

#include <algorithm>

#include "engine/core/error.h"
#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

namespace {

// The tag of a unit (non-list) value.
std::int32_t unit_tag(const Value& v, const FloatTags& ft) {
  switch (v.type()) {
    case ValueType::kInt8: return tag::kInt8;
    case ValueType::kInt16: return tag::kInt16;
    case ValueType::kInt32: return tag::kInt32;
    case ValueType::kInt64: return tag::kInt64;
    case ValueType::kVocab32: return tag::kVocab32;
    case ValueType::kVocab64:
      if (ft.vocab64 == 0) throw core::InputError("yarp: VOCAB64 does not exist in YARP 3");
      return ft.vocab64;
    case ValueType::kFloat32: return ft.float32;
    case ValueType::kFloat64: return ft.float64;
    case ValueType::kString: return tag::kString;
    case ValueType::kBlob: return tag::kBlob;
    case ValueType::kList: return 0;
  }
  return 0;
}

// Specialization S of a list: the common unit tag, or 0.
std::int32_t specialization(const Bottle& b, const FloatTags& ft) {
  if (b.empty()) return 0;
  const std::int32_t first = unit_tag(b[0], ft);
  if (first == 0) return 0;
  for (std::size_t i = 1; i < b.size(); ++i) {
    if (b[i].type() == ValueType::kList || unit_tag(b[i], ft) != first) return 0;
  }
  return first;
}

void append_payload(Bytes& out, const Value& v, const FloatTags& ft);

// count, then the elements (tagged unless specialized); the caller wrote the code.
void append_list_body(Bytes& out, const Bottle& b, std::int32_t spec, const FloatTags& ft) {
  if (b.size() > 0x7fffffff) throw core::InputError("yarp: list too long to encode");
  put_i32(out, static_cast<std::int32_t>(b.size()));
  for (const auto& item : b) {
    if (spec == 0) {
      if (item.is_list()) {
        const std::int32_t child = specialization(item.as_list(), ft);
        put_i32(out, tag::kList | child);
        append_list_body(out, item.as_list(), child, ft);
        continue;
      }
      put_i32(out, unit_tag(item, ft));
    }
    append_payload(out, item, ft);
  }
}

void append_payload(Bytes& out, const Value& v, const FloatTags& ft) {
  switch (v.type()) {
    case ValueType::kInt8: put_u8(out, static_cast<std::uint8_t>(v.as_int())); break;
    case ValueType::kInt16: put_i16(out, static_cast<std::int16_t>(v.as_int())); break;
    case ValueType::kInt32:
    case ValueType::kVocab32: put_i32(out, static_cast<std::int32_t>(v.as_int())); break;
    case ValueType::kInt64:
    case ValueType::kVocab64: put_i64(out, v.as_int()); break;
    case ValueType::kFloat32: put_f32(out, static_cast<float>(v.as_double())); break;
    case ValueType::kFloat64: put_f64(out, v.as_double()); break;
    case ValueType::kString:
    case ValueType::kBlob: {
      const std::string& s = v.as_string();
      if (s.size() > 0x7fffffff) throw core::InputError("yarp: string too long to encode");
      put_i32(out, static_cast<std::int32_t>(s.size()));
      put_text(out, s);
      break;
    }
    case ValueType::kList: {
      // Only reached for a list inside a specialized list, which cannot happen.
      const std::int32_t child = specialization(v.as_list(), ft);
      append_list_body(out, v.as_list(), child, ft);
      break;
    }
  }
}

// --- decoding ---

class Decoder {
 public:
  Decoder(ByteSource& src, WireVersion version, const DecodeLimits& limits)
      : src_(src), ft_(float_tags(version)), version_(version), limits_(limits) {}

  Bottle list_with_code(std::int32_t code, std::size_t depth) {
    if ((code & ~0xff) != tag::kList) {
      if (code == tag::kDict) throw WireError("DICT (Property) Bottles are not supported");
      throw WireError("expected a list code (256|S), found " + std::to_string(code));
    }
    if (depth > limits_.max_depth) {
      throw WireError("lists nested deeper than " + std::to_string(limits_.max_depth));
    }
    const std::int32_t spec = code & 0xff;
    if (spec != 0) check_unit_tag(spec);
    const std::int32_t count = src_.read_i32();
    if (count < 0) throw WireError("negative list length " + std::to_string(count));
    const auto n = static_cast<std::size_t>(count);
    if (n > limits_.max_list_length) {
      throw WireError("list of " + std::to_string(n) + " elements exceeds the limit of " +
                      std::to_string(limits_.max_list_length));
    }
    // Every element takes at least min_size bytes; refuse counts the input cannot hold.
    const std::size_t min_size = spec == 0 ? 4 : unit_min_size(spec);
    const std::size_t left = src_.remaining();
    if (left != static_cast<std::size_t>(-1) && n > left / min_size) {
      throw WireError("list of " + std::to_string(n) + " elements but only " +
                      std::to_string(left) + " bytes left");
    }
    Bottle b;
    b.reserve(std::min<std::size_t>(n, 4096));  // grow with the data, not the announced count
    for (std::size_t i = 0; i < n; ++i) {
      const std::int32_t t = spec != 0 ? spec : src_.read_i32();
      b.add(element(t, depth));
    }
    return b;
  }

 private:
  std::size_t unit_min_size(std::int32_t t) const {
    if (t == tag::kInt8) return 1;
    if (t == tag::kInt16) return 2;
    if (t == tag::kInt64 || t == ft_.float64 || (ft_.vocab64 && t == ft_.vocab64)) return 8;
    return 4;
  }

  void check_unit_tag(std::int32_t t) const {
    switch (t) {
      case tag::kInt8:
      case tag::kInt16:
      case tag::kInt32:
      case tag::kInt64:
      case tag::kVocab32:
      case tag::kString:
      case tag::kBlob: return;
      default:
        if (t == ft_.float32 || t == ft_.float64 || (ft_.vocab64 != 0 && t == ft_.vocab64)) return;
        throw WireError("unrecognized type tag " + std::to_string(t) + " for " +
                        to_string(version_));
    }
  }

  std::string text(const char* what) {
    const std::int32_t len = src_.read_i32();
    if (len < 0) throw WireError(std::string("negative ") + what + " length");
    if (static_cast<std::size_t>(len) > limits_.max_string_bytes) {
      throw WireError(std::string(what) + " of " + std::to_string(len) +
                      " bytes exceeds the limit");
    }
    return src_.read_string(static_cast<std::size_t>(len));
  }

  Value element(std::int32_t t, std::size_t depth) {
    switch (t) {
      case tag::kInt8: return Value::int8(static_cast<std::int8_t>(src_.read_u8()));
      case tag::kInt16: return Value::int16(src_.read_i16());
      case tag::kInt32: return Value::int32(src_.read_i32());
      case tag::kInt64: return Value::int64(src_.read_i64());
      case tag::kVocab32: return Value::vocab32_code(src_.read_i32());
      case tag::kString: return Value::string(text("string"));
      case tag::kBlob: return Value::blob(text("blob"));
      default: break;
    }
    if (t == ft_.float64) return Value::float64(src_.read_f64());
    if (t == ft_.float32) return Value::float32(src_.read_f32());
    if (ft_.vocab64 != 0 && t == ft_.vocab64) return Value::vocab64_code(src_.read_i64());
    if ((t & ~0xff) == tag::kList) return Value::list(list_with_code(t, depth + 1));
    throw WireError("unrecognized type tag " + std::to_string(t) + " for " + to_string(version_));
  }

  ByteSource& src_;
  FloatTags ft_;
  WireVersion version_;
  const DecodeLimits& limits_;
};

}  // namespace

const char* to_string(WireVersion v) { return v == WireVersion::kYarp4 ? "YARP 4" : "YARP 3"; }

WireVersion parse_wire_version(const char* text) {
  const std::string s = text ? text : "";
  if (s == "3" || s == "yarp3" || s == "YARP3") return WireVersion::kYarp3;
  if (s == "4" || s == "yarp4" || s == "YARP4") return WireVersion::kYarp4;
  throw core::InputError("yarp: unknown wire version '" + s + "' (expected 3 or 4)");
}

std::int32_t value_tag(const Value& v, WireVersion version) {
  const FloatTags ft = float_tags(version);
  if (v.is_list()) return tag::kList | specialization(v.as_list(), ft);
  return unit_tag(v, ft);
}

void append_bottle(Bytes& out, const Bottle& b, WireVersion version) {
  const FloatTags ft = float_tags(version);
  const std::int32_t spec = specialization(b, ft);
  put_i32(out, tag::kList | spec);
  append_list_body(out, b, spec, ft);
}

Bytes encode_bottle(const Bottle& b, WireVersion version) {
  Bytes out;
  append_bottle(out, b, version);
  return out;
}

void append_vector(Bytes& out, const double* values, std::size_t n, WireVersion version) {
  if (n == 0) throw core::InputError("yarp: YARP's Vector reader rejects an empty Vector");
  if (n > 0x7fffffff) throw core::InputError("yarp: Vector too long to encode");
  put_i32(out, tag::kList | float_tags(version).float64);
  put_i32(out, static_cast<std::int32_t>(n));
  out.reserve(out.size() + 8 * n);
  for (std::size_t i = 0; i < n; ++i) put_f64(out, values[i]);
}

Bottle decode_bottle(ByteSource& src, WireVersion version, const DecodeLimits& limits) {
  BoundedSource bounded(src, limits.max_message_bytes);
  Decoder d(bounded, version, limits);
  const std::int32_t code = bounded.read_i32();
  return d.list_with_code(code, 1);
}

Bottle decode_bottle(const std::uint8_t* data, std::size_t size, WireVersion version,
                     const DecodeLimits& limits) {
  BufferSource src(data, size);
  Bottle b = decode_bottle(src, version, limits);
  if (src.remaining() != 0) {
    throw WireError(std::to_string(src.remaining()) + " unexpected bytes after the Bottle");
  }
  return b;
}

}  // namespace periskin::yarp
