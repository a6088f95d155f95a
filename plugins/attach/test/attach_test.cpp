// attach on robots/icub: a non-colliding kinematic marker fixed 8 mm behind the right index
// fingertip stays there (within 0.05 mm) while the elbow and shoulder move, never makes a
// contact although it overlaps the finger; a dynamic object or an unknown frame is a
// located error.
#include <gtest/gtest.h>

#include <fstream>

#include "engine/core/error.h"
#include "engine/robot/sim_robot.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "tests/support/test_paths.h"

namespace periskin::test {
namespace {

std::filesystem::path write_world(const std::string& name, const std::string& marker, const std::string& params) {
  const auto dir = std::filesystem::temp_directory_path() / "periskin_attach_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".yaml");
  std::ofstream(file) << "name: " << name << "\nrobots:\n  - name: icub\n    urdf: "
                      << (source_dir() / "robots/icub/icub.urdf").string()
                      << "\n    initial_joints: {r_shoulder_pitch: -0.5, r_elbow: 0.8}\nobjects:\n  - " << marker
                      << "\nplugins:\n  - type: attach\n    params: " << params << "\n";
  return file;
}

TEST(Attach, MarkerFollowsTheMovingFingertip) {
  const auto file = write_world("follow",
                                "{name: marker, sphere: {radius: 0.009}, motion: kinematic, collides: false, color: [1, 0, 0]}",
                                "{objects: {marker: {frame: r_hand_index_tip, position: [-0.008, 0, 0]}}}");
  runner::Simulation sim(world::load_world_file(file), file.parent_path());
  auto& icub = sim.world().robot("icub");
  const auto& kin = icub.kinematics();
  const auto marker = *sim.world().find("marker");
  double worst = 0, moved = 0;
  const Vec3 start = sim.world().frame_pose("icub", "r_hand_index_tip").translation();
  for (int k = 0; k < 500; ++k) {
    icub.set_velocity_target(kin.dof_index("r_elbow"), 0.6);
    icub.set_velocity_target(kin.dof_index("r_shoulder_yaw"), -0.4);
    sim.step();
    if (k < 2) continue;  // the first step starts from rest
    const Vec3 truth = sim.world().frame_pose("icub", "r_hand_index_tip") * Vec3(-0.008, 0, 0);
    worst = std::max(worst, (sim.world().pose(marker).translation() - truth).norm());
    for (const auto& c : sim.world().contacts()) EXPECT_TRUE(c.a != marker && c.b != marker);
  }
  moved = (sim.world().frame_pose("icub", "r_hand_index_tip").translation() - start).norm();
  std::cout << "fingertip moved " << moved * 100 << " cm; marker within " << worst * 1e3 << " mm\n";
  EXPECT_GT(moved, 0.05);
  EXPECT_LT(worst, 5e-5);
}

TEST(Attach, BadObjectsAreLocatedErrors) {
  const auto dynamic = write_world("dynamic", "{name: marker, sphere: {radius: 0.01}, mass: 0.1}",
                                   "{objects: {marker: {frame: r_hand_index_tip}}}");
  EXPECT_THROW(runner::Simulation(world::load_world_file(dynamic), dynamic.parent_path()), core::InputError);
  const auto frame = write_world("frame", "{name: marker, sphere: {radius: 0.01}, motion: kinematic}",
                                 "{objects: {marker: {frame: r_hand_pinky}}}");
  try {
    runner::Simulation sim(world::load_world_file(frame), frame.parent_path());
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace periskin::test
