// Test helpers of the adapter tests: a world file with the iCub and one yarp plugin block,
// written to a temporary folder, and a name server of our own on an ephemeral port.
#pragma once

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>

#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "plugins/yarp/wire/name_server.h"
#include "tests/support/test_paths.h"

namespace periskin::yarp::test {

inline std::unique_ptr<NameServer> start_name_server() {
  NameServerOptions o;
  o.port = 0;
  auto ns = std::make_unique<NameServer>(o);
  ns->start();
  return ns;
}

/// A world with robots/icub (arms at the home posture) and a yarp plugin whose params
/// (a YAML flow map body, without braces) are `params`.
inline std::filesystem::path write_world(const std::string& tag, const std::string& params,
                                         bool real_robot = false, const std::string& objects = "") {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("periskin_yarp_adapter_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "world.yaml";
  std::ofstream f(file);
  f << "name: yarp_" << tag << "\nseed: 1\nduration: 1.0\n";
  if (real_robot) f << "mode: real_robot\n";
  f << "physics: {time_step: 0.001, substeps: 1}\n";
  if (!objects.empty()) f << "objects:\n" << objects;
  f << ""
    << "robots:\n  - name: icub\n    urdf: " << (periskin::test::source_dir() / "robots/icub/icub.urdf").string()
    << "\n    control: motor\n"
    << "    initial_joints: {l_shoulder_pitch: -0.5236, l_shoulder_roll: 0.5236, l_elbow: 0.7854,"
       " r_shoulder_pitch: -0.5236, r_shoulder_roll: 0.5236, r_elbow: 0.7854}\n"
    << "plugins:\n  - type: yarp\n    name: yarp\n    params: {" << params << "}\n";
  return file;
}

inline std::unique_ptr<runner::Simulation> make_sim(const std::filesystem::path& world) {
  return std::make_unique<runner::Simulation>(world::load_world_file(world), world.parent_path() / "out");
}

}  // namespace periskin::yarp::test
