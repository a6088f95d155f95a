// Longer loopback tests (label slow): 1000 random malformed messages thrown at a port
// while a good writer keeps streaming to it, and a dead reader that never acknowledges,
// which must not block the writer.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <random>
#include <thread>

#include "plugins/yarp/wire/bottle_codec.h"
#include "plugins/yarp/wire/carrier.h"
#include "plugins/yarp/wire/input_port.h"
#include "plugins/yarp/wire/message.h"
#include "plugins/yarp/wire/output_port.h"
#include "plugins/yarp/wire/socket.h"
#include "plugins/yarp/wire/wire_error.h"

using namespace periskin::yarp;

namespace {

Bytes random_bytes(std::mt19937& rng, std::size_t n) {
  Bytes b(n);
  for (auto& x : b) x = static_cast<std::uint8_t>(rng());
  return b;
}

Bytes join(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// One malformed connection's bytes; kind picks the layer that is broken.
Bytes malformed(std::mt19937& rng, int kind) {
  const Bytes header = encode_connection_header(Carrier::kTcp, "/fuzz");
  Bottle good{Value::string("x"), Value::float64(1.5), Value::list(Bottle{Value::int32(1), Value::int32(2)})};
  Bytes message = encode_bottle_message(good);
  switch (kind) {
    case 0:  // garbage instead of a carrier magic
      return random_bytes(rng, 1 + rng() % 64);
    case 1:  // a good header, then garbage
      return join(header, random_bytes(rng, 1 + rng() % 64));
    case 2: {  // a bad sender-name length
      Bytes b = carrier_magic(Carrier::kTcp);
      put_i32(b, static_cast<std::int32_t>(rng()));
      return join(b, random_bytes(rng, 16));
    }
    case 3: {  // an index announcing more than the message limit
      Bytes b = header;
      put_text(b, "YA");
      put_i32(b, 10);
      put_text(b, "RP");
      put_u8(b, 1);
      put_u8(b, 1);
      for (int i = 0; i < 8; ++i) put_u8(b, 0xff);
      put_i32(b, 0x7fffffff);
      put_i32(b, 0);
      return b;
    }
    case 4: {  // a good message with random bytes flipped in the payload
      for (int i = 0; i < 3; ++i) message[26 + rng() % (message.size() - 26)] ^= static_cast<std::uint8_t>(1 + rng() % 255);
      return join(header, message);
    }
    case 5:  // a good message cut short
      message.resize(1 + rng() % (message.size() - 1));
      return join(header, message);
    case 6: {  // a deeply nested list
      Bytes b;
      for (int i = 0; i < 200; ++i) {
        put_i32(b, 256);
        put_i32(b, 1);
      }
      return join(header, frame_message({encode_port_command(PortCommand::data(false)), b}));
    }
    default: {  // text carrier with an unbalanced Bottle
      std::string t = "CONNECT /fuzz\r\nd\r\n((((\"unterminated \\\r\n";
      return Bytes(t.begin(), t.end());
    }
  }
}

}  // namespace

TEST(yarpRobustness, ThousandMalformedMessagesWhileServingAGoodWriter) {
  PortOptions o;
  o.handshake_timeout_ms = 1000;
  o.io_timeout_ms = 1000;
  o.max_input_queue = 4096;  // keep every good message for the check below
  InputPort in("/victim/in", o);
  in.open();
  OutputPort out("/good/out", o);
  out.open();
  out.connect(in.contact());

  // The good writer: 300 messages, each flushed (acknowledged) before the next.
  constexpr int kGood = 300;
  std::thread writer([&] {
    for (int i = 0; i < kGood; ++i) {
      out.write(Bottle{Value::string("good"), Value::int32(i)}, Stamp{i, 0.5 * i});
      ASSERT_TRUE(out.flush(5000));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });

  std::mt19937 rng(20240611);
  int sent = 0;
  for (int i = 0; i < 1000; ++i) {
    Socket s = Socket::connect("127.0.0.1", in.port());
    const Bytes junk = malformed(rng, i % 8);
    try {
      s.send_all(junk, 2000);
    } catch (const WireError&) {
      // The port may close before all bytes are sent; that is its right.
    }
    s.shutdown_write();
    // Wait until the port has dealt with it and closed.
    std::uint8_t buf[256];
    try {
      while (s.recv_some(buf, sizeof buf, 5000) > 0) {
      }
    } catch (const WireError&) {
    }
    ++sent;
  }
  writer.join();
  EXPECT_EQ(sent, 1000);

  // Every good message arrived, in order; random ones that happened to decode came from /fuzz.
  int next = 0;
  while (auto m = in.read()) {
    if (m->sender != "/good/out") continue;
    ASSERT_EQ(m->bottle.size(), 2u);
    EXPECT_EQ(m->bottle[1].as_int(), next);
    EXPECT_EQ(m->stamp->count, next);
    ++next;
  }
  EXPECT_EQ(next, kGood);
  EXPECT_GT(in.protocol_errors(), 700u);
  EXPECT_TRUE(in.is_open());
  EXPECT_EQ(out.connections().size(), 1u);

  // And a fresh writer still gets through.
  OutputPort late("/late/out", o);
  late.open();
  late.connect(in.contact());
  late.write(Bottle{Value::string("late")});
  auto m = in.read_wait(3000);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->sender, "/late/out");
}

TEST(yarpRobustness, DeadReaderNeverBlocksTheWriter) {
  PortOptions o;
  o.io_timeout_ms = 800;
  OutputPort out("/w", o);
  out.open();
  // A "reader" that completes the handshake but never acknowledges or reads.
  Socket fake = Socket::listen("127.0.0.1", 0);
  const int fake_port = fake.local_port();
  std::thread accept_one([&] {
    auto s = fake.accept(3000);
    ASSERT_TRUE(s);
    SocketSource src(*s, 3000);
    decode_connection_header(src);
    s->send_all(encode_header_reply(Carrier::kTcp, fake_port, ""), 1000);
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  });
  out.connect(Contact{"/dead", "127.0.0.1", fake_port, "tcp"});
  std::vector<double> skin(384, 1.0);
  // A blocking write would wait for the missing ack (io_timeout_ms = 800 ms).
  double worst_ms = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    out.write_vector(skin, Stamp{i, 0.0});
    worst_ms = std::max(worst_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  EXPECT_LT(worst_ms, 200.0) << "the slowest write took " << worst_ms << " ms";
  EXPECT_GT(out.stats().dropped, 1000u);
  // The port gives up on it after io_timeout_ms.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_TRUE(out.connections().empty());
  accept_one.join();
}
