// Test worlds of the viewer tests: the iCub (robots/icub, home pose) with skin and a PPS
// learner on the left forearm, whose model is generated here with the pps tools (the
// single-taxel Monte Carlo of Fig 2 learned offline, its histogram given to every
// representative of the layout), and a kinematic ball `ball` in front of one taxel.
#pragma once

#include <filesystem>
#include <string>

#include "engine/core/frames.h"
#include "plugins/pps/pps_model.h"

namespace periskin::viewer::test {

/// The model described above for `layout` (part name `part`); seed of the Monte Carlo.
pps::PpsModel make_forearm_model(const std::filesystem::path& layout, const std::string& part,
                                 uint64_t seed = 1);

struct TestWorld {
  std::filesystem::path file;   ///< the world file
  std::filesystem::path model;  ///< its PPS model
  int taxel_id = 0;             ///< the taxel the ball faces
  Vec3 p_W = Vec3::Zero();      ///< that taxel at t = 0 (m, W)
  Vec3 n_W = Vec3::UnitZ();     ///< its outward normal
  Vec3 ball_W = Vec3::Zero();   ///< ball centre at t = 0
};

/// Writes model and world into `dir`; the ball starts `ball_distance` m out along the
/// normal of taxel `taxel_id` of the left forearm. `controller`: add an avoidance
/// controller (behaviour as given) on the forearm.
TestWorld write_test_world(const std::filesystem::path& dir, double ball_distance = 0.2,
                           int taxel_id = 205, const std::string& controller = "");

}  // namespace periskin::viewer::test
