// The text Bottle format: parsing what `yarp rpc` users type, printing as YARP prints.
#include <gtest/gtest.h>

#include <cmath>

#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/wire_error.h"

using namespace periskin::yarp;

TEST(yarpBottleText, ParsesEveryKindOfToken) {
  const Bottle b = parse_text("hello \"a string\" 42 -7 3.14 (1 2 3) [ok] {1 2 255} /r 0x1F 5000000000 1e3 -inf");
  ASSERT_EQ(b.size(), 13u);
  EXPECT_EQ(b[0], Value::string("hello"));
  EXPECT_EQ(b[1], Value::string("a string"));
  EXPECT_EQ(b[2], Value::int32(42));
  EXPECT_EQ(b[3], Value::int32(-7));
  EXPECT_EQ(b[4], Value::float64(3.14));
  EXPECT_EQ(b[5], Value::list(Bottle{Value::int32(1), Value::int32(2), Value::int32(3)}));
  EXPECT_EQ(b[6], Value::vocab32("ok"));
  EXPECT_EQ(b[7], Value::blob(std::string("\x01\x02\xff", 3)));
  EXPECT_EQ(b[8], Value::string("/r"));
  EXPECT_EQ(b[9], Value::int32(31));
  EXPECT_EQ(b[10], Value::int64(5000000000LL));
  EXPECT_EQ(b[11], Value::float64(1000.0));
  EXPECT_TRUE(std::isinf(b[12].as_double()) && b[12].as_double() < 0);
}

TEST(yarpBottleText, TrueFalseEscapesAndNesting) {
  const Bottle b = parse_text("true false \"tab\\tq\\\"\\\\\\n\" ((a) ())");
  EXPECT_EQ(b[0], Value::vocab32_code('1'));
  EXPECT_EQ(b[1], Value::vocab32_code(0));
  EXPECT_EQ(b[2].as_string(), "tab\tq\"\\\n");
  EXPECT_EQ(b[3].as_list()[0].as_list()[0].as_string(), "a");
  EXPECT_TRUE(b[3].as_list()[1].as_list().empty());
}

TEST(yarpBottleText, PrintsAsYarpDoes) {
  Bottle b{Value::float64(3.14), Value::float64(10.0), Value::float64(1.5), Value::string("plain_word-1.x"),
           Value::string("/r"), Value::string("true"), Value::string("two words\r\n"), Value::int32(-5),
           Value::vocab32("set"), Value::blob("\x01\xff")};
  EXPECT_EQ(format_text(b),
            "3.14000000000000012434 10.0 1.5 plain_word-1.x \"/r\" \"true\" \"two words\\r\\n\" -5 [set] {1 255}");
  // Printing then parsing gives the Bottle back (floats are printed exactly).
  EXPECT_EQ(parse_text(format_text(b)), b);
}

TEST(yarpBottleText, LongVocabsNeedYarp4) {
  EXPECT_THROW(parse_text("[abcdef]", WireVersion::kYarp3), WireError);
  EXPECT_EQ(parse_text("[abcdef]", WireVersion::kYarp4)[0], Value::vocab64("abcdef"));
  EXPECT_THROW(parse_text("[abcdefghi]", WireVersion::kYarp4), WireError);
}

TEST(yarpBottleText, RejectsMalformedText) {
  for (const char* bad : {"(1 2", "1 2)", "\"open", "[ok", "{1 2", "{256}", "{x}", "\"ends with \\", "]"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_text(bad), WireError);
  }
  DecodeLimits limits;
  limits.max_depth = 2;
  EXPECT_NO_THROW(parse_text("(1)", WireVersion::kYarp3, limits));
  EXPECT_THROW(parse_text("((1))", WireVersion::kYarp3, limits), WireError);
}
