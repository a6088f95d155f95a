// Binary Bottle codec: exact bytes from PROTOCOL.md's worked examples, round trips,
// both wire versions, and the decoder's limits.
#include <gtest/gtest.h>

#include "plugins/yarp/wire/bottle_codec.h"
#include "plugins/yarp/wire/wire_error.h"

using namespace periskin::yarp;

namespace {
Bytes hex(const char* s) {
  Bytes out;
  unsigned v = 0;
  int n = 0;
  for (; *s; ++s) {
    const char c = *s;
    int d = -1;
    if (c >= '0' && c <= '9') d = c - '0';
    else if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
    if (d < 0) continue;
    v = v * 16 + static_cast<unsigned>(d);
    if (++n == 2) { out.push_back(static_cast<std::uint8_t>(v)); v = 0; n = 0; }
  }
  return out;
}
}  // namespace

TEST(yarpBottleCodec, EncodesEmptyBottle) {
  EXPECT_EQ(encode_bottle(Bottle{}), hex("00 01 00 00 00 00 00 00"));
}

TEST(yarpBottleCodec, EncodesSpecializedIntList) {
  Bottle b;
  b.add(Value::list(Bottle{Value::int32(1), Value::int32(2), Value::int32(3)}));
  // Top level holds one list: not specialized; the child is LIST|INT32.
  EXPECT_EQ(encode_bottle(b), hex("00 01 00 00 01 00 00 00 01 01 00 00 03 00 00 00 "
                                  "01 00 00 00 02 00 00 00 03 00 00 00"));
}

TEST(yarpBottleCodec, EncodesVocabCommandWithFloat) {
  // [set] [vel] 0 10.0 (PROTOCOL.md §7)
  Bottle b{Value::vocab32("set"), Value::vocab32("vel"), Value::int32(0), Value::float64(10.0)};
  EXPECT_EQ(encode_bottle(b), hex("00 01 00 00 04 00 00 00 09 00 00 00 73 65 74 00 09 00 00 00 "
                                  "76 65 6c 00 01 00 00 00 00 00 00 00 0a 00 00 00 00 00 00 00 "
                                  "00 00 24 40"));
  Bytes v4 = encode_bottle(b, WireVersion::kYarp4);
  EXPECT_EQ(v4[32], 0x14);  // FLOAT64 is 20 in YARP 4
  EXPECT_EQ(decode_bottle(v4, WireVersion::kYarp4), b);
}

TEST(yarpBottleCodec, FloatTagsDifferBetweenVersions) {
  const Bottle b = Bottle::from_doubles({1.5, 2.5});
  EXPECT_EQ(encode_bottle(b, WireVersion::kYarp3)[0], 0x0a);
  EXPECT_EQ(encode_bottle(b, WireVersion::kYarp4)[0], 0x14);
  // A YARP 4 float64 list is not readable as YARP 3 (tag 20 unknown) ...
  EXPECT_THROW(decode_bottle(encode_bottle(b, WireVersion::kYarp4), WireVersion::kYarp3), WireError);
  // ... and a YARP 3 one reads as float32 in YARP 4, with the wrong byte count.
  EXPECT_THROW(decode_bottle(encode_bottle(b, WireVersion::kYarp3), WireVersion::kYarp4), WireError);
  Bottle f{Value::float32(0.5f)};
  EXPECT_EQ(encode_bottle(f, WireVersion::kYarp3), hex("80 01 00 00 01 00 00 00 00 00 00 3f"));
  EXPECT_EQ(encode_bottle(f, WireVersion::kYarp4), hex("0a 01 00 00 01 00 00 00 00 00 00 3f"));
  EXPECT_THROW(encode_bottle(Bottle{Value::vocab64("abcdef")}, WireVersion::kYarp3),
               periskin::core::InputError);
}

TEST(yarpBottleCodec, RoundTripsEveryType) {
  Bottle inner{Value::string("x"), Value::int8(-3)};
  Bottle b{Value::int8(-1),           Value::int16(-300),      Value::int32(42),
           Value::int64(1LL << 40),   Value::vocab32("ok"),    Value::float32(1.25f),
           Value::float64(-2.5),      Value::string("hello"),  Value::blob(std::string("\0\1\xff", 3)),
           Value::list(inner),        Value::list(Bottle{})};
  for (auto v : {WireVersion::kYarp3, WireVersion::kYarp4}) {
    const Bytes bytes = encode_bottle(b, v);
    EXPECT_EQ(decode_bottle(bytes, v), b);
    EXPECT_EQ(encode_bottle(decode_bottle(bytes, v), v), bytes);
  }
  Bottle v64{Value::vocab64("abcdefgh"), Value::int32(1)};
  EXPECT_EQ(decode_bottle(encode_bottle(v64, WireVersion::kYarp4), WireVersion::kYarp4), v64);
}

TEST(yarpBottleCodec, RejectsMalformedInput) {
  // Truncated, bad code, unknown tag, negative length, trailing bytes.
  EXPECT_THROW(decode_bottle(hex("00 01 00")), WireError);
  EXPECT_THROW(decode_bottle(hex("01 00 00 00 00 00 00 00")), WireError);
  EXPECT_THROW(decode_bottle(hex("00 01 00 00 01 00 00 00 63 00 00 00 00")), WireError);
  EXPECT_THROW(decode_bottle(hex("00 01 00 00 01 00 00 00 04 00 00 00 ff ff ff ff")), WireError);
  EXPECT_THROW(decode_bottle(hex("00 01 00 00 00 00 00 00 00")), WireError);
  // A count the buffer cannot hold is refused before allocating.
  EXPECT_THROW(decode_bottle(hex("01 01 00 00 ff ff ff 7f 01 00 00 00")), WireError);
  // DICT is not supported.
  EXPECT_THROW(decode_bottle(hex("00 02 00 00 00 00 00 00")), WireError);
}

TEST(yarpBottleCodec, EnforcesLimits) {
  DecodeLimits limits;
  limits.max_depth = 3;
  Bottle deep;
  Bottle* cur = &deep;
  for (int i = 0; i < 3; ++i) cur = &cur->add_list();
  cur->add_int32(1);
  const Bytes bytes = encode_bottle(deep);  // depth 4
  EXPECT_THROW(decode_bottle(bytes, WireVersion::kYarp3, limits), WireError);
  limits.max_depth = 4;
  EXPECT_EQ(decode_bottle(bytes, WireVersion::kYarp3, limits), deep);

  limits.max_list_length = 3;
  EXPECT_THROW(decode_bottle(encode_bottle(Bottle::from_doubles({1, 2, 3, 4})), WireVersion::kYarp3, limits),
               WireError);
  limits.max_string_bytes = 4;
  EXPECT_THROW(decode_bottle(encode_bottle(Bottle{Value::string("hello")}), WireVersion::kYarp3, limits),
               WireError);
  limits = DecodeLimits{};
  limits.max_message_bytes = 16;
  EXPECT_THROW(decode_bottle(encode_bottle(Bottle::from_doubles({1, 2, 3})), WireVersion::kYarp3, limits),
               WireError);
}

TEST(yarpBottleCodec, VectorIsAFloat64Bottle) {
  const double v[3] = {0.0, 1.5, 3.0};
  Bytes out;
  append_vector(out, v, 3);
  EXPECT_EQ(out, encode_bottle(Bottle::from_doubles({0.0, 1.5, 3.0})));
  EXPECT_EQ(decode_bottle(out).to_doubles(), (std::vector<double>{0.0, 1.5, 3.0}));
  Bytes empty;
  EXPECT_THROW(append_vector(empty, v, 0), periskin::core::InputError);
}
