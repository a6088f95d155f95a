// The small protocol pieces: Stamp text, PortCommand bytes, carrier headers, message
// framing, name-server lines.
#include <gtest/gtest.h>

#include "plugins/yarp/wire/carrier.h"
#include "plugins/yarp/wire/message.h"
#include "plugins/yarp/wire/name_protocol.h"
#include "plugins/yarp/wire/wire_error.h"

using namespace periskin::yarp;

namespace {
Bytes text(const std::string& s) { return Bytes(s.begin(), s.end()); }
}  // namespace

TEST(yarpProtocolPieces, StampTextHasFifteenDigits) {
  EXPECT_EQ(format_stamp(Stamp{0, 1797060668.45712}), "0 1797060668.45712");
  EXPECT_EQ(format_stamp(Stamp{-3, 0.25}), "-3 0.25");
  const auto s = parse_stamp("12 1797060668.45712");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->count, 12);
  EXPECT_DOUBLE_EQ(s->time, 1797060668.45712);
  EXPECT_FALSE(parse_stamp("x 1.0"));
  EXPECT_FALSE(parse_stamp("1"));
}

TEST(yarpProtocolPieces, PortCommandForms) {
  EXPECT_EQ(encode_port_command(PortCommand::data(false)), (Bytes{0, 0, 0, 0, '~', 'D', 0, 1}));
  EXPECT_EQ(encode_port_command(PortCommand::data(true)), (Bytes{0, 0, 0, 0, '~', 'd', 0, 1}));
  EXPECT_EQ(encode_port_command(PortCommand::close()), (Bytes{2, 0, 0, 0, '~', 0, 0, 1, 'q', 0}));
  const Bytes env = encode_port_command(PortCommand::data_with_stamp(false, Stamp{0, 1797060668.45712}));
  EXPECT_EQ(env.size(), 8u + 21u);
  BufferSource src(env);
  const PortCommand c = decode_port_command(src);
  EXPECT_EQ(c.ch, 'D');
  EXPECT_EQ(c.stamp()->count, 0);
  // Bad marker, string with a char command, missing NUL.
  for (const Bytes& bad : {Bytes{0, 0, 0, 0, '!', 'D', 0, 1}, Bytes{1, 0, 0, 0, '~', 'D', 0, 1, 'x'},
                           Bytes{2, 0, 0, 0, '~', 0, 0, 1, 'q', 'q'}, Bytes{0xff, 0xff, 0xff, 0x7f, '~', 0, 0, 1}}) {
    BufferSource b(bad);
    EXPECT_THROW(decode_port_command(b), WireError);
  }
}

TEST(yarpProtocolPieces, ConnectionHeaderRejectsBadInput) {
  for (const Bytes& bad : {text("HELLO!!!"), text("YA\x01\x02\x00\x00RP"),  // unknown YA number
                           Bytes{'Y', 'A', 0xe4, 0x1e, 0, 0, 'R', 'P', 0xe9, 0x03, 0, 0},  // name of 1001
                           Bytes{'Y', 'A', 0xe4, 0x1e, 0, 0, 'R', 'P', 2, 0, 0, 0, '/', 'w'}}) {  // no NUL
    BufferSource b(bad);
    EXPECT_THROW(decode_connection_header(b), WireError);
  }
  const Bytes with_modifiers = encode_connection_header(Carrier::kTcp, "/w (recv.portmonitor)");
  BufferSource mod(with_modifiers);
  const ConnectionHeader h = decode_connection_header(mod);
  EXPECT_EQ(h.sender, "/w");
  EXPECT_EQ(h.modifiers, "(recv.portmonitor)");
}

TEST(yarpProtocolPieces, FramingSumsBlocksAndEnforcesTheLimit) {
  const Bytes m = frame_message({Bytes{1, 2}, Bytes{3}, Bytes{}});
  EXPECT_EQ(m.size(), 8u + 10u + 3u * 4u + 4u + 3u);
  BufferSource src(m);
  EXPECT_EQ(read_framed_payload(src), (Bytes{1, 2, 3}));
  DecodeLimits small;
  small.max_message_bytes = 2;
  BufferSource again(m);
  EXPECT_THROW(read_framed_payload(again, small), WireError);
}

TEST(yarpProtocolPieces, RegistrationLines) {
  const auto c = parse_registration("registration name /r ip 127.0.0.1 port 10002 type tcp");
  ASSERT_TRUE(c);
  EXPECT_EQ(format_registration(*c), "registration name /r ip 127.0.0.1 port 10002 type tcp");
  EXPECT_FALSE(parse_registration("*** end of message"));
  EXPECT_FALSE(parse_registration("registration name /r ip 127.0.0.1 port 99999 type tcp"));
  EXPECT_FALSE(parse_registration("registration name /r ip 127.0.0.1 port x type tcp"));
  const Bytes short_command = text("NAME_SERVER");
  BufferSource bad(short_command);
  std::uint8_t magic[8];
  bad.read(magic, 8);
  EXPECT_THROW(read_name_command(bad), WireError);
}
