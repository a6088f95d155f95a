// bench_physics reports its figures for each robot and mode (timings are not asserted).
#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/robot/bench_physics.h"
#include "tests/support/test_paths.h"

namespace periskin::robot {
namespace {

TEST(BenchPhysics, ReportsStepsPerSecondPerMode) {
  const auto urdf = test::source_dir() / "engine/robot/test/fixtures/arm.urdf";
  const nlohmann::json r = bench_physics({urdf}, {{test::source_dir() / "engine/robot"}}, 0.05);
  ASSERT_EQ(r["robots"].size(), 1u);
  const auto& robot = r["robots"][0];
  EXPECT_EQ(robot["name"], "arm");
  for (const char* mode : {"motor", "pd_torque"}) {
    EXPECT_EQ(robot[mode]["steps"], 50);
    EXPECT_GT(robot[mode]["steps_per_s"].get<double>(), 0);
    EXPECT_GT(robot[mode]["real_time_factor"].get<double>(), 0);
    EXPECT_TRUE(robot[mode]["finite"].get<bool>());
  }
}

TEST(BenchPhysics, BadUrdfIsInputError) {
  EXPECT_THROW(bench_physics({test::source_dir() / "engine/robot/test/fixtures/bad_loop.urdf"}, {}, 0.01),
               core::InputError);
}

}  // namespace
}  // namespace periskin::robot
