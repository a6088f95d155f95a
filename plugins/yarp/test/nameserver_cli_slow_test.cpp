// `periskin yarp-nameserver` as a separate process: it serves registrations and queries,
// and stops cleanly (exit code 0) on SIGINT.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "plugins/yarp/wire/name_client.h"
#include "plugins/yarp/wire/socket.h"
#include "tests/support/test_paths.h"

using namespace periskin::yarp;

TEST(yarpNameServerCli, ServesAndStopsOnSigint) {
  const auto exe = periskin::test::binary_dir() / "bin" / "periskin";
  if (!std::filesystem::exists(exe)) GTEST_SKIP() << exe << " not built";
  int port = 0;
  {
    Socket probe = Socket::listen("127.0.0.1", 0);
    port = probe.local_port();
  }
  const std::string port_text = std::to_string(port);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(exe.c_str(), "periskin", "yarp-nameserver", "--port", port_text.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  NameClient names("127.0.0.1", port, 1000);
  bool up = false;
  for (int i = 0; i < 100 && !up; ++i) {
    try {
      names.command("list");
      up = true;
    } catch (const std::exception&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ASSERT_TRUE(up) << "the name server did not come up on port " << port;
  const Contact c = names.register_port("/cli/test", "tcp", "127.0.0.1", 23456);
  EXPECT_EQ(c.port, 23456);
  EXPECT_EQ(names.query("/cli/test")->port, 23456);
  EXPECT_EQ(names.query("/root")->port, port);

  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}
