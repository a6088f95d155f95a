// Our decoders read back every message of every captured TCP stream (all of
// ../shared/reference/yarp-wire/captures): name-server commands and replies, connection
// headers, framed messages with their PortCommands and Bottles (YARP 3 or 4 tags), raw
// RPC and admin replies, acks, text-carrier lines, and reversed connections. Each
// decoded Bottle also re-encodes to the bytes it came from.
#include <gtest/gtest.h>

#include <cstring>
#include <map>

#include "plugins/yarp/test/support/capture_file.h"
#include "plugins/yarp/wire/bottle_codec.h"
#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/carrier.h"
#include "plugins/yarp/wire/message.h"
#include "plugins/yarp/wire/name_protocol.h"
#include "plugins/yarp/wire/wire_error.h"
#include "tests/support/test_paths.h"

using namespace periskin::yarp;

namespace {

struct Tally {
  std::map<std::string, int> counts;
  void add(const std::string& what) { ++counts[what]; }
};

bool at_end(const BufferSource& s) { return s.remaining() == 0; }

// A raw reply Bottle starts with a list code (S, 0x01, 0, 0); legacy name-server text
// does not.
bool looks_like_bottle(const BufferSource& s) {
  if (s.remaining() < 8) return false;
  const std::uint8_t* p = s.cursor();
  return p[1] == 0x01 && p[2] == 0 && p[3] == 0;
}

// Decodes a Bottle with YARP 3 tags, else YARP 4; checks it re-encodes to its bytes.
Bottle decode_any(const std::uint8_t* data, std::size_t n, WireVersion* used, Tally& t) {
  for (WireVersion v : {WireVersion::kYarp3, WireVersion::kYarp4}) {
    try {
      Bottle b = decode_bottle(data, n, v);
      EXPECT_EQ(encode_bottle(b, v), Bytes(data, data + n)) << "re-encoding differs";
      if (used) *used = v;
      t.add(v == WireVersion::kYarp3 ? "bottle (3.x tags)" : "bottle (4.0 tags)");
      return b;
    } catch (const WireError&) {
      if (v == WireVersion::kYarp4) throw;
    }
  }
  return {};
}

// A raw reply Bottle off a stream: find its extent by decoding, then check it.
void read_raw_reply(BufferSource& s, WireVersion v, Tally& t) {
  const std::uint8_t* start = s.cursor();
  try {
    decode_bottle(s, v);
  } catch (const WireError&) {
    // Not with this version's tags: try the other one from the same place.
    BufferSource again(start, s.remaining() + static_cast<std::size_t>(s.cursor() - start));
    decode_bottle(again, v == WireVersion::kYarp3 ? WireVersion::kYarp4 : WireVersion::kYarp3);
    s = again;
  }
  decode_any(start, static_cast<std::size_t>(s.cursor() - start), nullptr, t);
  t.add("raw reply");
}

void replay_name_server(BufferSource& c, BufferSource& s, Tally& t) {
  const auto words = read_name_command(c);
  EXPECT_FALSE(words.empty());
  t.add("name-server command");
  if (at_end(s)) return;
  const auto lines = read_name_reply(s);
  for (const auto& l : lines) {
    if (l.rfind("registration", 0) == 0) {
      EXPECT_TRUE(parse_registration(l)) << l;
      t.add("registration line");
    }
  }
  t.add("name-server reply");
}

void replay_text(const ConnectionHeader& h, BufferSource& c, BufferSource& s, Tally& t) {
  // A writer on the plain text carrier need not wait for (or get) the welcome line.
  if (!at_end(s)) EXPECT_EQ(s.read_line(1000), "Welcome " + h.sender);
  while (!at_end(c)) {
    const std::string line = c.read_line(65536);
    if (line.empty()) continue;
    const PortCommand cmd = parse_text_command(line);
    t.add(std::string("text command ") + cmd.ch);
    if (cmd.ch == 'd' || cmd.ch == 'D' || cmd.ch == 'a') {
      parse_text(c.read_line(65536));
      t.add("text bottle");
    }
    if (at_end(s)) continue;
    if (cmd.ch == 'd' && !h.from_port() && s.remaining() > 0 && *s.cursor() == 'r') {
      read_name_reply(s);  // the name server answers text requests in legacy text
      t.add("name-server reply");
      continue;
    }
    if (h.carrier == Carrier::kTextAck && cmd.ch != 'q') {
      std::string reply = s.read_line(65536);
      if (cmd.ch == 'a' || cmd.ch == 'd') {
        parse_text(reply);
        t.add("text reply");
        reply = s.read_line(65536);
      }
      EXPECT_EQ(reply, "<ACK>");
    }
  }
}

void replay_binary(const ConnectionHeader& h, BufferSource& c, BufferSource& s, bool truncated, Tally& t) {
  decode_header_reply(s);
  const bool acks = carrier_has_acks(h.carrier);
  WireVersion version = WireVersion::kYarp3;
  while (!at_end(c)) {
    const Bytes payload = read_framed_payload(c);
    BufferSource p(payload);
    const PortCommand cmd = decode_port_command(p);
    t.add(std::string("port command ") + (cmd.string_form ? "string " : "") + cmd.ch);
    if (cmd.stamp()) t.add("stamp envelope");
    if (cmd.ch == 'd' || cmd.ch == 'D' || cmd.ch == 'a') decode_any(p.cursor(), p.remaining(), &version, t);
    if (at_end(s)) continue;  // the peer dropped it (a version mismatch) or the capture ends
    if (cmd.ch == 'r') {
      // Reversed: the server now writes messages and the client acknowledges them.
      decode_ack(s);
      t.add("ack");
      while (!at_end(s)) {
        const Bytes pushed = read_framed_payload(s);
        decode_payload(pushed, version);
        t.add("pushed message");
        if (!at_end(c)) decode_ack(c);
      }
      return;
    }
    if ((cmd.ch == 'd' || cmd.ch == 'a') && !is_ack(s.cursor())) {
      if (looks_like_bottle(s)) {
        read_raw_reply(s, version, t);
      } else {
        read_name_reply(s);
        t.add("name-server text reply");
      }
    }
    if (acks && !at_end(s)) {
      decode_ack(s);
      t.add("ack");
    }
  }
  if (!truncated) EXPECT_TRUE(at_end(s)) << s.remaining() << " server bytes left";
}

}  // namespace

TEST(yarpCaptureReplay, DecoderReadsEveryCapturedMessage) {
  PERISKIN_REQUIRE_SHARED();
  Tally tally;
  int streams = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::capture_dir())) {
    const std::string file = entry.path().filename().string();
    if (file.rfind("exp", 0) != 0) continue;
    for (const auto& st : test::load_capture(entry.path())) {
      SCOPED_TRACE(file + " stream " + std::to_string(st.index));
      bool c_trunc = false, s_trunc = false;
      const Bytes cb = st.joined(true, &c_trunc);
      const Bytes sb = st.joined(false, &s_trunc);
      if (cb.empty()) continue;
      ++streams;
      BufferSource c(cb), s(sb);
      try {
        const ConnectionHeader h = decode_connection_header(c);
        tally.add(std::string("header ") + to_string(h.carrier));
        if (h.carrier == Carrier::kNameServer) replay_name_server(c, s, tally);
        else if (carrier_is_text(h.carrier)) replay_text(h, c, s, tally);
        else replay_binary(h, c, s, s_trunc || c_trunc, tally);
        if (!c_trunc) EXPECT_TRUE(at_end(c)) << c.remaining() << " client bytes left";
      } catch (const WireError& e) {
        ADD_FAILURE() << e.what();
      }
    }
  }
  std::string summary;
  for (const auto& [what, n] : tally.counts) summary += "  " + what + ": " + std::to_string(n) + "\n";
  std::printf("%d streams decoded:\n%s", streams, summary.c_str());
  EXPECT_GT(streams, 200);
  EXPECT_GT(tally.counts["name-server command"], 150);
  EXPECT_GT(tally.counts["bottle (3.x tags)"], 20);
  EXPECT_GT(tally.counts["bottle (4.0 tags)"], 3);
  EXPECT_GE(tally.counts["stamp envelope"], 3);
  EXPECT_GT(tally.counts["raw reply"], 5);
  EXPECT_GT(tally.counts["pushed message"], 0);
  EXPECT_GT(tally.counts["header fast_tcp"], 0);
  EXPECT_GT(tally.counts["header text_ack"], 20);
}
