// The loopback skin-stream benchmark (bench.h).
#include "plugins/yarp/wire/bench.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "plugins/yarp/wire/input_port.h"
#include "plugins/yarp/wire/message.h"
#include "plugins/yarp/wire/output_port.h"
#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

namespace {

using Clock = std::chrono::steady_clock;

double now_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

std::vector<double> skin_values(int seq) {
  std::vector<double> v(384);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<double>((seq + i) % 256);
  return v;
}

// Messages per second and latency percentiles from one run.
nlohmann::json summarize(std::vector<double> latencies_us, double elapsed_s, std::size_t sent) {
  nlohmann::json j;
  j["messages"] = latencies_us.size();
  j["sent"] = sent;
  j["seconds"] = elapsed_s;
  j["messages_per_second"] = elapsed_s > 0 ? static_cast<double>(latencies_us.size()) / elapsed_s : 0.0;
  if (!latencies_us.empty()) {
    std::sort(latencies_us.begin(), latencies_us.end());
    auto pct = [&](double p) {
      return latencies_us[std::min(latencies_us.size() - 1, static_cast<std::size_t>(p * latencies_us.size()))];
    };
    double sum = 0;
    for (double x : latencies_us) sum += x;
    j["latency_us"] = {{"mean", sum / latencies_us.size()},
                       {"p50", pct(0.50)},
                       {"p99", pct(0.99)},
                       {"max", latencies_us.back()}};
  }
  return j;
}

// One message in flight through our ports: write, wait for the callback, repeat.
nlohmann::json run_ports(Carrier carrier, double seconds) {
  PortOptions o;
  InputPort in("/bench/skin:i", o);
  std::mutex m;
  std::condition_variable cv;
  std::size_t received = 0;
  std::vector<double> lat;
  lat.reserve(1 << 20);
  in.set_callback([&](const Message& msg) {
    const double l = (now_s() - msg.stamp->time) * 1e6;
    std::lock_guard<std::mutex> lock(m);
    lat.push_back(l);
    ++received;
    cv.notify_one();
  });
  in.open();
  OutputPort out("/bench/skin:o", o);
  out.open();
  out.connect(in.contact(), carrier);

  std::size_t sent = 0;
  const auto t0 = Clock::now();
  const auto end = t0 + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    const auto v = skin_values(static_cast<int>(sent));
    out.write_vector(v, Stamp{static_cast<std::int32_t>(sent), now_s()});
    ++sent;
    std::unique_lock<std::mutex> lock(m);
    if (!cv.wait_for(lock, std::chrono::seconds(2), [&] { return received >= sent; })) break;
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  out.close();
  in.close();
  std::lock_guard<std::mutex> lock(m);
  nlohmann::json j = summarize(lat, elapsed, sent);
  j["dropped"] = out.stats().dropped;
  return j;
}

// The baseline: the same framed bytes over a raw TCP socket, read back whole.
nlohmann::json run_raw(double seconds) {
  const auto v = skin_values(0);
  const Bytes msg = encode_vector_message(v.data(), v.size(), Stamp{0, 0.0});
  Socket listener = Socket::listen("127.0.0.1", 0);
  Socket client = Socket::connect("127.0.0.1", listener.local_port());
  std::optional<Socket> server = listener.accept(2000);
  if (!server) return {{"error", "raw accept failed"}};

  std::mutex m;
  std::condition_variable cv;
  std::size_t received = 0;
  std::vector<double> lat;
  lat.reserve(1 << 20);
  std::vector<double> send_time;
  send_time.reserve(1 << 20);
  std::thread reader([&] {
    SocketSource src(*server, 3000);
    Bytes buf(msg.size());
    try {
      for (;;) {
        src.read(buf.data(), buf.size());
        const double t = now_s();
        std::lock_guard<std::mutex> lock(m);
        lat.push_back((t - send_time[received]) * 1e6);
        ++received;
        cv.notify_one();
      }
    } catch (const WireError&) {
      // closed: the run is over
    }
  });

  std::size_t sent = 0;
  const auto t0 = Clock::now();
  const auto end = t0 + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    {
      std::lock_guard<std::mutex> lock(m);
      send_time.push_back(now_s());
    }
    client.send_all(msg, 3000);
    ++sent;
    std::unique_lock<std::mutex> lock(m);
    if (!cv.wait_for(lock, std::chrono::seconds(2), [&] { return received >= sent; })) break;
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  client.close();
  reader.join();
  std::lock_guard<std::mutex> lock(m);
  return summarize(lat, elapsed, sent);
}

// Encoding and decoding cost of one skin message, in microseconds.
nlohmann::json codec_cost() {
  const auto v = skin_values(0);
  constexpr int kRounds = 2000;
  auto t0 = Clock::now();
  Bytes msg;
  for (int i = 0; i < kRounds; ++i) msg = encode_vector_message(v.data(), v.size(), Stamp{0, 1797060693.24926});
  const double enc = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / kRounds;
  t0 = Clock::now();
  std::size_t n = 0;
  for (int i = 0; i < kRounds; ++i) {
    BufferSource src(msg);
    n += decode_payload(read_framed_payload(src)).bottle->size();
  }
  const double dec = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / kRounds;
  return {{"message_bytes", msg.size()}, {"encode_us", enc}, {"decode_us", dec}, {"decoded_values", n / kRounds}};
}

}  // namespace

nlohmann::json bench_skin_stream(double seconds) {
  const double part = std::max(0.1, seconds / 3.0);
  nlohmann::json j;
  j["benchmark"] = "yarp skin stream (384 float64 + Stamp, loopback, one message in flight)";
  j["codec"] = codec_cost();
  j["yarp_tcp"] = run_ports(Carrier::kTcp, part);
  j["yarp_fast_tcp"] = run_ports(Carrier::kFastTcp, part);
  j["raw_tcp_baseline"] = run_raw(part);
  const double raw = j["raw_tcp_baseline"].value("messages_per_second", 0.0);
  if (raw > 0) {
    j["ratio_tcp_vs_raw"] = j["yarp_tcp"]["messages_per_second"].get<double>() / raw;
    j["ratio_fast_tcp_vs_raw"] = j["yarp_fast_tcp"]["messages_per_second"].get<double>() / raw;
  }
  return j;
}

}  // namespace periskin::yarp
