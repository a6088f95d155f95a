// Loopback, in one process: our name server, output and input ports wired by an admin
// [add] (as `yarp connect` does) and by a reverse connection, the skin Vector with its
// Stamp, RPC request/reply, admin commands over tcp and text_ack.
#include <gtest/gtest.h>

#include <thread>

#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/carrier.h"
#include "plugins/yarp/wire/input_port.h"
#include "plugins/yarp/wire/name_client.h"
#include "plugins/yarp/wire/name_server.h"
#include "plugins/yarp/wire/output_port.h"
#include "plugins/yarp/wire/rpc_client.h"
#include "plugins/yarp/wire/rpc_server.h"
#include "plugins/yarp/wire/socket.h"

using namespace periskin::yarp;

namespace {

struct yarpLoopback : ::testing::Test {
  void SetUp() override {
    NameServerOptions o;
    o.port = 0;
    server = std::make_unique<NameServer>(o);
    server->start();
    names = NameClient("127.0.0.1", server->port());
    options.name_server = NameServerAddress{"127.0.0.1", server->port()};
  }
  std::unique_ptr<NameServer> server;
  NameClient names;
  PortOptions options;
};

// Everything the peer sends until it closes.
std::string recv_all(Socket& s) {
  std::string out;
  char buf[512];
  for (;;) {
    const std::size_t n = s.recv_some(buf, sizeof buf, 3000);
    if (n == 0) return out;
    out.append(buf, n);
  }
}

std::string recv_text(Socket& s, std::size_t n) {
  std::string out(n, '\0');
  SocketSource src(s, 3000);
  src.read(reinterpret_cast<std::uint8_t*>(out.data()), n);
  return out;
}

}  // namespace

TEST_F(yarpLoopback, NameServerRegistersQueriesAndUnregisters) {
  EXPECT_FALSE(names.query("/nobody"));
  const Contact c = names.register_port("/a", "tcp", "127.0.0.1", -1);
  EXPECT_EQ(c.port, server->port() + 2);  // yarpserver hands out base+2 first
  const Contact d = names.register_port("/b", "tcp", "127.0.0.1", 12345);
  EXPECT_EQ(d.port, 12345);
  ASSERT_TRUE(names.query("/a"));
  EXPECT_EQ(*names.query("/a"), c);
  names.unregister("/a");
  EXPECT_FALSE(names.query("/a"));
  // The raw text protocol, as YARP sends it.
  Socket s = Socket::connect("127.0.0.1", server->port());
  s.send_all(std::string("NAME_SERVER query /b\n").data(), 21, 1000);
  EXPECT_EQ(recv_all(s), "registration name /b ip 127.0.0.1 port 12345 type tcp\r\n*** end of message\r\n");
}

TEST_F(yarpLoopback, OutputToInputWiredByAdminAdd) {
  InputPort in("/test/in", options);
  OutputPort out("/test/out", options);
  in.open();
  out.open();
  EXPECT_EQ(names.query("/test/in")->port, in.port());

  connect_ports(names, "/test/out", "/test/in");
  ASSERT_TRUE(out.wait_for_connections(1, 3000));
  connect_ports(names, "/test/out", "/test/in");  // again: still one connection
  EXPECT_EQ(out.connections(), std::vector<std::string>{"/test/in"});

  const Bottle b = parse_text("hello \"a string\" 42 -7 3.14 (1 2 3) [ok] {1 2 255}");
  EXPECT_EQ(out.write(b, Stamp{7, 1797060668.45712}), 1u);
  auto m = in.read_wait(3000);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->bottle, b);
  ASSERT_TRUE(m->stamp);
  EXPECT_EQ(m->stamp->count, 7);
  EXPECT_DOUBLE_EQ(m->stamp->time, 1797060668.45712);
  EXPECT_EQ(m->sender, "/test/out");
  ASSERT_TRUE(out.flush(3000));

  std::vector<double> skin(384);
  for (std::size_t i = 0; i < skin.size(); ++i) skin[i] = 1.5 * static_cast<double>(i % 255);
  EXPECT_EQ(out.write_vector(skin, Stamp{8, 2.5}), 1u);
  m = in.read_wait(3000);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->bottle.to_doubles(), skin);
  EXPECT_EQ(m->stamp->count, 8);

  // The input lists its writer; the output answers [list] [out] NAME.
  EXPECT_EQ(in.input_names().count("/test/out"), 1u);
  const Bottle listing = admin_command(out.contact(), parse_text("[list] [out] \"/test/in\""));
  EXPECT_EQ(listing.to_string(), "(from \"/test/out\") (to \"/test/in\") (carrier tcp)");

  EXPECT_TRUE(disconnect_ports(names, "/test/out", "/test/in"));
  EXPECT_TRUE(out.connections().empty());
  EXPECT_EQ(out.write(b), 0u);
}

TEST_F(yarpLoopback, InputSubscribesByReverseConnection) {
  OutputPort out("/rev/out", options);
  InputPort in("/rev/in", options);
  out.open();
  in.open();
  in.connect_from("/rev/out", Carrier::kTcp);
  ASSERT_TRUE(out.wait_for_connections(1, 3000));
  EXPECT_EQ(out.connections(), std::vector<std::string>{"/rev/in"});
  EXPECT_TRUE(out.input_names().empty());  // reversed: an output of /rev/out, not an input
  for (int i = 0; i < 5; ++i) {
    out.write(Bottle{Value::int32(i)});
    ASSERT_TRUE(out.flush(3000));
  }
  for (int i = 0; i < 5; ++i) {
    auto m = in.read_wait(3000);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->bottle[0].as_int(), i);
  }
}

TEST_F(yarpLoopback, FastTcpCarriesWithoutAcks) {
  InputPort in("/fast/in", options);
  OutputPort out("/fast/out", options);
  in.open();
  out.open();
  out.connect("/fast/in", Carrier::kFastTcp);
  out.write(Bottle{Value::string("quick")});
  auto m = in.read_wait(3000);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->bottle[0].as_string(), "quick");
}

TEST_F(yarpLoopback, RpcRoundTrip) {
  RpcServer srv("/test/rpc", [](const Bottle& req) {
    Bottle reply{Value::vocab32("ok")};
    for (const auto& v : req) reply.add(v);
    return reply;
  }, options);
  srv.open();
  const auto contact = names.query("/test/rpc");
  ASSERT_TRUE(contact);
  RpcClient client(*contact);
  for (int i = 0; i < 3; ++i) {
    auto reply = client.call(parse_text("get pos " + std::to_string(i) + " (1.5 2.5) \"quoted string\""));
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->to_string(), "[ok] get pos " + std::to_string(i) + " (1.5 2.5) \"quoted string\"");
  }
  EXPECT_EQ(srv.requests(), 3u);
  // A plain reader answers a request with only the ack.
  InputPort in("/test/reader", options);
  in.open();
  RpcClient to_reader(in.contact());
  EXPECT_FALSE(to_reader.call(Bottle{Value::int32(1)}));
  // Admin [ver] on any port.
  EXPECT_EQ(admin_command(srv.contact(), parse_text("[ver]")).to_string(), "[ver] 1 2 3");
}

TEST_F(yarpLoopback, TextAckAdminAsYarpConnectSendsIt) {
  OutputPort out("/w", options);
  out.open();
  Socket s = Socket::connect("127.0.0.1", out.port());
  const std::string hello = "CONNACK admin\r\n";
  s.send_all(hello.data(), hello.size(), 1000);
  EXPECT_EQ(recv_text(s, 15), "Welcome admin\r\n");
  const std::string cmd = "a\r\n[list] [out] \"/r\"\r\n";
  s.send_all(cmd.data(), cmd.size(), 1000);
  EXPECT_EQ(recv_text(s, 9), "\r\n<ACK>\r\n");
}

TEST_F(yarpLoopback, TextRpcAsTelnet) {
  RpcServer srv("/t/rpc", [](const Bottle& req) { return Bottle{Value::int32(static_cast<std::int32_t>(req.size()))}; },
                options);
  srv.open();
  Socket s = Socket::connect("127.0.0.1", srv.port());
  const std::string text = "CONNECT foo\r\nd\r\nthree little words\r\n";
  s.send_all(text.data(), text.size(), 1000);
  EXPECT_EQ(recv_text(s, 13 + 3), "Welcome foo\r\n3\r\n");
}

TEST_F(yarpLoopback, MalformedBytesCloseOnlyThatConnection) {
  InputPort in("/bad/in", options);
  in.open();
  Socket bad = Socket::connect("127.0.0.1", in.port());
  const std::string junk = "GARBAGE!xxxxxxxx";
  bad.send_all(junk.data(), junk.size(), 1000);
  std::uint8_t b;
  EXPECT_EQ(bad.recv_some(&b, 1, 3000), 0u);  // closed by the port
  EXPECT_EQ(in.protocol_errors(), 1u);
  OutputPort out("/bad/out", options);
  out.open();
  out.connect("/bad/in");
  out.write(Bottle{Value::int32(5)});
  ASSERT_TRUE(in.read_wait(3000));
}
