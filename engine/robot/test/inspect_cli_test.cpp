// `periskin inspect` end to end (runs the built CLI; skipped when it is not built).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/support/test_paths.h"

namespace periskin::robot {
namespace {

struct Result {
  int rc = -1;
  std::string out;
};

Result run_cli(const std::string& args) {
  const auto exe = test::binary_dir() / "bin/periskin";
  Result r;
  const std::string cmd = exe.string() + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

#define REQUIRE_CLI()                                                                  \
  if (!std::filesystem::exists(test::binary_dir() / "bin/periskin"))                   \
  GTEST_SKIP() << "periskin CLI not built"

std::string arm_args() {
  return (test::source_dir() / "engine/robot/test/fixtures/arm.urdf").string() + " --model-path " +
         (test::source_dir() / "engine/robot").string();
}

TEST(InspectCli, PrintsTreeWithMeshTriangles) {
  REQUIRE_CLI();
  const Result r = run_cli("inspect " + arm_args());
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("8 links, 7 joints"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(12 triangles)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("j2 (revolute"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mass 0.5 kg"), std::string::npos) << r.out;
}

TEST(InspectCli, JsonFramePoses) {
  REQUIRE_CLI();
  const Result r = run_cli("inspect " + arm_args() + " --set j1=1.5707963267948966 --frame tool_frame --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["num_urdf_links"], 8);
  const auto& f = j["frames"]["tool_frame"];
  // j1 = 90 deg turns the arm (0.25 m along x at q = 0) onto +y; tool z is 0.1 + 0.3.
  EXPECT_NEAR(f["p"][0].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(f["p"][1].get<double>(), 0.25, 1e-9);
  EXPECT_NEAR(f["p"][2].get<double>(), 0.4, 1e-9);
  EXPECT_NEAR(f["R"][0][0].get<double>(), -1.0, 1e-9);  // Rz(90) Rz(90)
  EXPECT_EQ(f["R"].size(), 3u);
}

TEST(InspectCli, BadInputExitsWith2) {
  REQUIRE_CLI();
  const auto fixtures = test::source_dir() / "engine/robot/test/fixtures";
  Result r = run_cli("inspect " + (fixtures / "bad_loop.urdf").string());
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("kinematic loop"), std::string::npos) << r.out;
  r = run_cli("inspect " + arm_args() + " --set elbow=1");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("elbow"), std::string::npos) << r.out;
  r = run_cli("inspect " + arm_args() + " --frame nowhere");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("nowhere"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace periskin::robot
