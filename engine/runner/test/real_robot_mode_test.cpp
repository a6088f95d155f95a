// Real-robot mode: the clock advances at wall-clock pace, physics does not run.
#include <gtest/gtest.h>

#include <chrono>

#include "engine/runner/simulation.h"

namespace periskin {
namespace {

TEST(RealRobotMode, SkipsPhysicsAndPacesToTheWallClock) {
  world::WorldSpec w;
  w.name = "real";
  w.file = "real.yaml";
  w.mode = world::RunMode::kRealRobot;
  world::ObjectSpec ball;
  ball.name = "ball";
  ball.shape.radius = 0.05;
  ball.mass = 1.0;
  ball.X_WB = make_pose(Vec3(0, 0, 1));
  w.objects.push_back(ball);
  runner::Simulation sim(w, "/tmp/periskin_real_mode");
  const auto start = std::chrono::steady_clock::now();
  sim.run(0.2);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(sim.world().step_count(), 200);
  EXPECT_GE(wall, 0.19);  // paced, not as fast as possible
  const auto id = *sim.world().find("ball");
  EXPECT_DOUBLE_EQ(sim.world().pose(id).translation().z(), 1.0);  // gravity did not act
  EXPECT_EQ(sim.summary()["mode"], "real_robot");
}

}  // namespace
}  // namespace periskin
