// Golden tests against the packet captures of real YARP 3.12 and 4.0 programs
// (../shared/reference/yarp-wire/captures, parsed at test time): our encoder produces
// the exact captured bytes, and our port answers captured client bytes byte for byte.
#include <gtest/gtest.h>

#include "plugins/yarp/test/support/capture_file.h"
#include "plugins/yarp/wire/bottle_codec.h"
#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/carrier.h"
#include "plugins/yarp/wire/input_port.h"
#include "plugins/yarp/wire/message.h"
#include "plugins/yarp/wire/name_protocol.h"
#include "plugins/yarp/wire/name_server.h"
#include "plugins/yarp/wire/output_port.h"
#include "plugins/yarp/wire/socket.h"
#include "plugins/yarp/wire/wire_error.h"
#include "tests/support/test_paths.h"

using namespace periskin::yarp;
using periskin::yarp::test::capture_stream;

namespace {

constexpr bool kC2S = true;
constexpr bool kS2C = false;

Bytes seg(const test::CaptureStream& s, bool dir, std::size_t n) { return s.segment(dir, n).bytes; }

Bytes text_bytes(const std::string& s) { return Bytes(s.begin(), s.end()); }

Bytes concat(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The skin test pattern of capture exp3: v[i] = seq + 1.5 i for the first 12 taxels.
std::vector<double> skin_pattern(double seq) {
  std::vector<double> v(384, 0.0);
  for (int i = 0; i < 12; ++i) v[i] = seq + 1.5 * i;
  return v;
}

}  // namespace

TEST(yarpGolden, NameServerCommands) {
  PERISKIN_REQUIRE_SHARED();
  EXPECT_EQ(seg(capture_stream("exp1", 2), kC2S, 0), encode_name_command(name_query_command("/r")));
  // register goes through the name_ser carrier: "NAME_SER" "VER " "register ...\r\n".
  EXPECT_EQ(capture_stream("exp1", 3).joined(kC2S),
            encode_name_command_crlf(name_register_command("/r", "...", "127.0.0.1", -1)));
  EXPECT_EQ(seg(capture_stream("exp1", 8), kC2S, 0), encode_name_command("announce /r"));
  EXPECT_EQ(seg(capture_stream("exp7", 10), kC2S, 0), encode_name_command(name_unregister_command("/srv")));

  // Our name server's replies are the captured ones.
  NameServer server;  // not started: handle() alone
  auto reply = [&](const std::vector<std::string>& words) {
    std::string out;
    for (const auto& line : server.handle(words, "127.0.0.1")) out += line + "\r\n";
    return text_bytes(out);
  };
  EXPECT_EQ(seg(capture_stream("exp1", 2), kS2C, 0), reply({"query", "/r"}));
  EXPECT_EQ(seg(capture_stream("exp1", 3), kS2C, 0), reply({"register", "/r", "...", "127.0.0.1", "10002"}));
  EXPECT_EQ(seg(capture_stream("exp1", 8), kS2C, 0), reply({"announce", "/r"}));
  EXPECT_EQ(seg(capture_stream("exp7", 10), kS2C, 0), reply({"unregister", "/srv"}));

  // And our client parses them.
  const Bytes r = seg(capture_stream("exp1", 3), kS2C, 0);
  BufferSource src(r);
  const auto lines = read_name_reply(src);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(*parse_registration(lines[0]), (Contact{"/r", "127.0.0.1", 10002, "tcp"}));
}

TEST(yarpGolden, ConnectionHeaders) {
  PERISKIN_REQUIRE_SHARED();
  struct Case {
    const char* capture;
    int stream;
    Carrier carrier;
    const char* sender;
    int reply_port;
  };
  const Case cases[] = {
      {"exp1", 21, Carrier::kTcp, "/w", 10002},
      {"exp3", 30, Carrier::kTcp, "/icub/skin/left_forearm_comp", 10003},
      {"exp3", 36, Carrier::kFastTcp, "/icub/skin/left_forearm_comp", 10002},
      {"exp7", 9, Carrier::kTcp, "anon_rpc", 10002},
      {"exp4", 77, Carrier::kTcp, "/py/rev", 10006},
      {"exp8", 23, Carrier::kTcp, "/w_v4v4", 10002},
      {"exp4", 38, Carrier::kTextAck, "admin", 0},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string(c.capture) + " stream " + std::to_string(c.stream));
    const auto s = capture_stream(c.capture, c.stream);
    const Bytes header = seg(s, kC2S, 0);
    EXPECT_EQ(header, encode_connection_header(c.carrier, c.sender));
    EXPECT_EQ(seg(s, kS2C, 0), encode_header_reply(c.carrier, c.reply_port, c.sender));
    BufferSource src(header);
    const ConnectionHeader h = decode_connection_header(src);
    EXPECT_EQ(h.carrier, c.carrier);
    EXPECT_EQ(h.sender, c.sender);
    EXPECT_EQ(src.remaining(), 0u);
  }
  // The text carrier header that opens a telnet-style session (exp2 stream 21).
  const Bytes text = seg(capture_stream("exp2", 21), kC2S, 0);
  const Bytes ours = encode_connection_header(Carrier::kText, "foo");
  EXPECT_EQ(Bytes(text.begin(), text.begin() + ours.size()), ours);
}

TEST(yarpGolden, MixedBottleAckAndClose) {
  PERISKIN_REQUIRE_SHARED();
  const auto s = capture_stream("exp1", 21);
  const Bottle b = parse_text("hello \"a string\" 42 -7 3.14 (1 2 3) [ok] {1 2 255}");
  EXPECT_EQ(seg(s, kC2S, 1), encode_bottle_message(b));
  EXPECT_EQ(seg(s, kS2C, 1), encode_ack());
  EXPECT_EQ(seg(s, kC2S, 3), encode_bottle_message(parse_text("short 1")));
  EXPECT_EQ(seg(s, kC2S, 4), encode_command_message(PortCommand::close()));

  const Bytes msg = seg(s, kC2S, 1);
  BufferSource src(msg);
  const Payload p = decode_payload(read_framed_payload(src));
  EXPECT_EQ(p.command.ch, 'D');
  ASSERT_TRUE(p.bottle);
  EXPECT_EQ(*p.bottle, b);
  EXPECT_EQ(p.bottle->to_string(), "hello \"a string\" 42 -7 3.14000000000000012434 (1 2 3) [ok] {1 2 255}");

  // 384 doubles typed into `yarp write` (the dump shows the first 400 of 3118 bytes).
  const auto& big = s.segment(kC2S, 2);
  ASSERT_TRUE(big.truncated());
  const Bytes ours = encode_bottle_message(Bottle::from_doubles(skin_pattern(0.0)));
  EXPECT_EQ(ours.size(), big.declared);
  EXPECT_EQ(Bytes(ours.begin(), ours.begin() + big.bytes.size()), big.bytes);
}

TEST(yarpGolden, SkinVectorWithStamp) {
  PERISKIN_REQUIRE_SHARED();
  // tcp (exp3 stream 30) and fast_tcp (stream 36): identical message bytes.
  const auto tcp = capture_stream("exp3", 30);
  const auto v0 = skin_pattern(0.0);
  EXPECT_EQ(seg(tcp, kC2S, 1), encode_vector_message(v0.data(), v0.size(), Stamp{0, 1797060693.24926}));
  EXPECT_EQ(seg(tcp, kS2C, 1), encode_ack());
  const auto fast = capture_stream("exp3", 36);
  const auto v1 = skin_pattern(1.0);
  EXPECT_EQ(seg(fast, kC2S, 1), encode_vector_message(v1.data(), v1.size(), Stamp{1, 1797060694.25775}));

  const Bytes msg = seg(tcp, kC2S, 1);
  BufferSource src(msg);
  const Payload p = decode_payload(read_framed_payload(src));
  ASSERT_TRUE(p.command.stamp());
  EXPECT_EQ(p.command.stamp()->count, 0);
  EXPECT_DOUBLE_EQ(p.command.stamp()->time, 1797060693.24926);
  EXPECT_EQ(p.bottle->to_doubles(), v0);
}

TEST(yarpGolden, RpcExchange) {
  PERISKIN_REQUIRE_SHARED();
  const auto s = capture_stream("exp2", 9);
  const Bottle request = parse_text("get pos 3 (1.5 2.5) \"quoted string\"");
  EXPECT_EQ(seg(s, kC2S, 1), encode_bottle_message(request, std::nullopt, true));
  // The echo server's reply: the raw Bottle, then the ack.
  EXPECT_EQ(seg(s, kS2C, 1), concat(encode_bottle(request), encode_ack()));
  const Bytes reply = seg(s, kS2C, 1);
  BufferSource src(reply);
  EXPECT_EQ(decode_bottle(src), request);
  decode_ack(src);
  EXPECT_EQ(src.remaining(), 0u);
}

TEST(yarpGolden, AdminExchangeAndReverseRequest) {
  PERISKIN_REQUIRE_SHARED();
  const auto s = capture_stream("exp7", 9);
  EXPECT_EQ(seg(s, kC2S, 1), encode_admin_message(parse_text("[ver]")));
  EXPECT_EQ(seg(s, kS2C, 1), concat(encode_bottle(parse_text("[ver] 1 2 3")), encode_ack()));
  EXPECT_EQ(seg(s, kC2S, 2), encode_admin_message(parse_text("[list] [in]")));
  EXPECT_EQ(seg(capture_stream("exp4", 77), kC2S, 1), encode_command_message(PortCommand::reverse()));
}

TEST(yarpGolden, Yarp4FloatTags) {
  PERISKIN_REQUIRE_SHARED();
  const Bottle b = parse_text("v 1.5 2.5 42");
  // exp8: 4.0 writer (stream 23) and 3.12 writer (stream 50), same line.
  EXPECT_EQ(seg(capture_stream("exp8", 23), kC2S, 1), encode_bottle_message(b, std::nullopt, false, WireVersion::kYarp4));
  EXPECT_EQ(seg(capture_stream("exp8", 50), kC2S, 1), encode_bottle_message(b, std::nullopt, false, WireVersion::kYarp3));
  // Each decodes only with its own version.
  for (auto [stream, good, bad] : {std::tuple{23, WireVersion::kYarp4, WireVersion::kYarp3},
                                   std::tuple{50, WireVersion::kYarp3, WireVersion::kYarp4}}) {
    const Bytes msg = seg(capture_stream("exp8", stream), kC2S, 1);
    BufferSource src(msg);
    const Bytes payload = read_framed_payload(src);
    EXPECT_EQ(*decode_payload(payload, good).bottle, b);
    EXPECT_THROW(decode_payload(payload, bad), WireError);
  }
}

// Replays the client's captured bytes to our port and compares its answer byte for byte
// (the header reply carries the listening port, which differs, and is skipped).
TEST(yarpGolden, OurPortAnswersCapturedAdminClientExactly) {
  PERISKIN_REQUIRE_SHARED();
  const auto s = capture_stream("exp7", 9);
  InputPort port("/srv");
  port.open();
  Socket sock = Socket::connect("127.0.0.1", port.port());
  sock.send_all(seg(s, kC2S, 0), 1000);
  SocketSource src(sock, 3000);
  EXPECT_EQ(decode_header_reply(src), port.port());
  for (std::size_t i = 1; i <= 3; ++i) {
    SCOPED_TRACE("message " + std::to_string(i));
    sock.send_all(seg(s, kC2S, i), 1000);
    const Bytes expected = seg(s, kS2C, i);
    Bytes got(expected.size());
    src.read(got.data(), got.size());
    EXPECT_EQ(got, expected);
  }

  // `yarp connect`'s first admin question over text_ack, to an output port (exp4 stream 37).
  const auto t = capture_stream("exp4", 37);
  OutputPort out("/w");
  out.open();
  Socket admin = Socket::connect("127.0.0.1", out.port());
  admin.send_all(t.joined(kC2S), 1000);
  const Bytes expected = t.joined(kS2C);
  Bytes got(expected.size());
  SocketSource asrc(admin, 3000);
  asrc.read(got.data(), got.size());
  EXPECT_EQ(got, expected);
}

// The captured clients of yarpserver-as-a-port (exp2: a binary `query` and `bot query`
// over tcp, a text `query` over CONNECT, an admin [ver] over CONNACK) get the captured
// answers from our name server, byte for byte.
TEST(yarpGolden, OurNameServerAnswersCapturedPortClientsExactly) {
  PERISKIN_REQUIRE_SHARED();
  NameServerOptions o;
  o.port = 0;
  NameServer server(o);
  server.start();
  server.handle({"register", "/srv", "tcp", "127.0.0.1", "10002"}, "127.0.0.1");

  for (int stream : {10, 13}) {
    SCOPED_TRACE("exp2 stream " + std::to_string(stream));
    const auto s = capture_stream("exp2", stream);
    Socket sock = Socket::connect("127.0.0.1", server.port());
    sock.send_all(seg(s, kC2S, 0), 1000);
    SocketSource src(sock, 3000);
    decode_header_reply(src);
    sock.send_all(seg(s, kC2S, 1), 1000);
    const Bytes expected = seg(s, kS2C, 1);
    Bytes got(expected.size());
    src.read(got.data(), got.size());
    EXPECT_EQ(got, expected);
  }
  for (int stream : {21, 22}) {
    SCOPED_TRACE("exp2 stream " + std::to_string(stream));
    const auto s = capture_stream("exp2", stream);
    Socket sock = Socket::connect("127.0.0.1", server.port());
    sock.send_all(s.joined(kC2S), 1000);
    const Bytes expected = s.joined(kS2C);
    Bytes got(expected.size());
    SocketSource src(sock, 3000);
    src.read(got.data(), got.size());
    EXPECT_EQ(got, expected);
  }
}

// A YARP writer connected over the text carrier (exp5 stream 27: `yarp connect /w
// /py/text text`) is read by our input port.
TEST(yarpGolden, OurInputPortReadsACapturedTextCarrierWriter) {
  PERISKIN_REQUIRE_SHARED();
  const auto s = capture_stream("exp5", 27);
  InputPort in("/py/text");
  in.open();
  Socket sock = Socket::connect("127.0.0.1", in.port());
  sock.send_all(s.joined(kC2S), 1000);
  const auto m = in.read_wait(3000);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->sender, "/w");
  EXPECT_EQ(m->bottle, parse_text("hello \"via text\" 1 2.5 [ok] (x y)"));
  // Only the welcome line comes back on the plain text carrier.
  SocketSource src(sock, 3000);
  EXPECT_EQ(src.read_line(100), "Welcome /w");
}

// `yarp connect /w /py/in`, `yarp disconnect /w /py/in` as captured (exp4 streams 37, 38,
// 43, 44: text_ack admin sessions to /w): our output port /w gives the same answers, and
// really connects and disconnects.
TEST(yarpGolden, YarpConnectAndDisconnectSessionsAgainstOurOutputPort) {
  PERISKIN_REQUIRE_SHARED();
  NameServerOptions nso;
  nso.port = 0;
  NameServer names(nso);
  names.start();
  PortOptions o;
  o.name_server = NameServerAddress{"127.0.0.1", names.port()};
  InputPort in("/py/in", o);
  in.open();
  OutputPort out("/w", o);
  out.open();
  auto session = [&](int stream) {
    SCOPED_TRACE("exp4 stream " + std::to_string(stream));
    const auto s = capture_stream("exp4", stream);
    Socket sock = Socket::connect("127.0.0.1", out.port());
    sock.send_all(s.joined(kC2S), 1000);
    const Bytes expected = s.joined(kS2C);
    Bytes got(expected.size());
    SocketSource src(sock, 3000);
    src.read(got.data(), got.size());
    EXPECT_EQ(std::string(got.begin(), got.end()), std::string(expected.begin(), expected.end()));
  };
  session(37);  // [list] [out] "/py/in": nothing yet
  session(38);  // [add] "tcp://py/in"
  ASSERT_TRUE(out.wait_for_connections(1, 3000));
  session(43);  // [list] [out] "/py/in": (from "/w") (to "/py/in") (carrier tcp)
  out.write(Bottle{Value::string("hello")});
  ASSERT_TRUE(in.read_wait(3000));
  session(44);  // [del] "/py/in"
  EXPECT_TRUE(out.connections().empty());
}
