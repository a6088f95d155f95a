// The `periskin yarp-read` and `periskin yarp-rpc` commands as separate processes against
// ports of this test process (our wire library, our in-process name server): what they
// print (text Bottles as `yarp read` prints them, JSON lines), how they stop, and their
// errors (one line naming the option or the port, exit codes 2 and 1).
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "plugins/yarp/test/adapter/process_support.h"
#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/name_server.h"
#include "plugins/yarp/wire/output_port.h"
#include "plugins/yarp/wire/rpc_server.h"

namespace periskin::yarp::test {
namespace {

using namespace std::chrono_literals;

class YarpCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(periskin_exe())) GTEST_SKIP() << periskin_exe() << " not built";
    NameServerOptions no;
    no.port = 0;
    ns_ = std::make_unique<NameServer>(no);
    ns_->start();
    options_.name_server = NameServerAddress{"127.0.0.1", ns_->port()};
    dir_ = fresh_dir("cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  std::string ns() const { return "127.0.0.1:" + std::to_string(ns_->port()); }

  std::unique_ptr<NameServer> ns_;
  PortOptions options_;
  std::filesystem::path dir_;
};

TEST_F(YarpCli, ReadPrintsTextAndJsonAndStopsAfterCount) {
  OutputPort out("/cli/out", options_);
  out.open();
  const Bottle b = parse_text("hello \"a string\" 42 -7 3.14 (1 2 3) [ok] {1 2 255}");
  ChildProcess text(periskin_exe(), {"yarp-read", "--nameserver", ns(), "--count", "3", "--envelope", "/cli/out"},
                    dir_ / "text.log");
  ChildProcess json(periskin_exe(), {"yarp-read", "--nameserver", ns(), "--count", "3", "--json", "/cli/out"},
                    dir_ / "json.log");
  ASSERT_TRUE(out.wait_for_connections(2, 20000)) << text.output() << json.output();
  for (int i = 0; i < 3; ++i) {
    out.write(b, Stamp{i, 10.5 + i});
    ASSERT_TRUE(out.flush(5000));
  }
  ASSERT_EQ(text.wait(20s).value_or(-1), 0) << text.output();
  ASSERT_EQ(json.wait(20s).value_or(-1), 0) << json.output();
  std::istringstream lines(text.output());
  std::string line;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(line, std::to_string(i) + " " + format_value(Value::float64(10.5 + i)) + " " + format_text(b));
  }
  const auto j = read_json_lines(dir_ / "json.log");
  ASSERT_EQ(j.size(), 3u) << json.output();
  EXPECT_EQ(j[1]["stamp"]["count"], 1);
  EXPECT_DOUBLE_EQ(j[1]["stamp"]["time"].get<double>(), 11.5);
  EXPECT_EQ(j[1]["sender"], "/cli/out");
  EXPECT_EQ(j[1]["bottle"], nlohmann::json::parse(
                                R"(["hello", "a string", 42, -7, 3.14, [1, 2, 3], {"vocab": "ok"}, {"blob": "AQL/"}])"));
}

TEST_F(YarpCli, ReadStopsWhenTheWriterGoesAway) {
  auto out = std::make_unique<OutputPort>("/cli/going", options_);
  out->open();
  ChildProcess reader(periskin_exe(), {"yarp-read", "--nameserver", ns(), "/cli/going"}, dir_ / "read.log");
  ASSERT_TRUE(out->wait_for_connections(1, 20000)) << reader.output();
  std::vector<double> v = {1.5, 2.5};
  out->write_vector(v);
  ASSERT_TRUE(out->flush(5000));
  out.reset();
  ASSERT_EQ(reader.wait(20s).value_or(-1), 0) << reader.output();
  EXPECT_EQ(reader.output(), "1.5 2.5\n");
}

TEST_F(YarpCli, RpcSendsOneCommandOrEveryStdinLine) {
  RpcServer server("/cli/rpc", [](const Bottle& req) {
    Bottle reply{Value::vocab32("ok")};
    for (const auto& v : req) reply.add(v);
    return reply;
  }, options_);
  server.open();
  ChildProcess one(periskin_exe(), {"yarp-rpc", "--nameserver", ns(), "/cli/rpc", "set", "behaviour", "reach"},
                   dir_ / "one.log");
  ASSERT_EQ(one.wait(20s).value_or(-1), 0) << one.output();
  EXPECT_EQ(one.output(), "[ok] set behaviour reach\n");

  std::ofstream(dir_ / "commands.txt") << "get behaviour\n\n[set] [vel] 0 10.0\n(unclosed\nhelp\n";
  ChildProcess lines(periskin_exe(), {"yarp-rpc", "--nameserver", ns(), "/cli/rpc"}, dir_ / "lines.log",
                     dir_ / "commands.txt");
  ASSERT_EQ(lines.wait(20s).value_or(-1), 1) << lines.output();  // one line was not a Bottle
  const std::string out = lines.output();
  EXPECT_NE(out.find("Response: [ok] get behaviour\n"), std::string::npos) << out;
  EXPECT_NE(out.find("Response: [ok] [set] [vel] 0 10.0\n"), std::string::npos) << out;
  EXPECT_NE(out.find("Response: [ok] help\n"), std::string::npos) << out;
  EXPECT_NE(out.find("yarp-rpc: "), std::string::npos) << out;  // the bad line, named

  ChildProcess json(periskin_exe(), {"yarp-rpc", "--json", "--nameserver", ns(), "/cli/rpc", "get", "behaviour"},
                    dir_ / "json.log");
  ASSERT_EQ(json.wait(20s).value_or(-1), 0) << json.output();
  EXPECT_EQ(nlohmann::json::parse(json.output()), nlohmann::json::parse(R"([{"vocab": "ok"}, "get", "behaviour"])"));
}

TEST_F(YarpCli, BadInputIsOneClearError) {
  ChildProcess bad_ns(periskin_exe(), {"yarp-read", "--nameserver", "localhost:x", "/a"}, dir_ / "bad_ns.log");
  EXPECT_EQ(bad_ns.wait(20s).value_or(-1), 2);
  EXPECT_NE(bad_ns.output().find("--nameserver: expected HOST:PORT"), std::string::npos) << bad_ns.output();
  ChildProcess no_port(periskin_exe(), {"yarp-read", "--nameserver", ns(), "/not/there"}, dir_ / "no_port.log");
  EXPECT_EQ(no_port.wait(20s).value_or(-1), 2);
  EXPECT_NE(no_port.output().find("/not/there"), std::string::npos) << no_port.output();
  ChildProcess no_rpc(periskin_exe(), {"yarp-rpc", "--nameserver", ns(), "/not/there", "help"}, dir_ / "no_rpc.log");
  EXPECT_EQ(no_rpc.wait(20s).value_or(-1), 1);
  EXPECT_NE(no_rpc.output().find("/not/there is not registered"), std::string::npos) << no_rpc.output();
  // A command that is not a text Bottle is refused before any connection.
  ChildProcess bad_text(periskin_exe(), {"yarp-rpc", "--nameserver", ns(), "/not/there", "(unclosed"},
                        dir_ / "bad_text.log");
  EXPECT_EQ(bad_text.wait(20s).value_or(-1), 2) << bad_text.output();
  EXPECT_EQ(bad_text.output().find("not registered"), std::string::npos) << bad_text.output();
  OutputPort silent("/cli/silent", options_);
  silent.open();
  ChildProcess count_missed(periskin_exe(),
                            {"yarp-read", "--nameserver", ns(), "--count", "1", "--timeout", "0.3", "/cli/silent"},
                            dir_ / "count.log");
  EXPECT_EQ(count_missed.wait(20s).value_or(-1), 1) << count_missed.output();
  EXPECT_NE(count_missed.output().find("0 of 1 messages"), std::string::npos) << count_missed.output();
}

}  // namespace
}  // namespace periskin::yarp::test
