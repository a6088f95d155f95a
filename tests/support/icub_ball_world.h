// A test world for the vision and gaze plugins: robots/icub (neck pitched down 0.2 rad) and one
// kinematic ball moving at constant velocity, the camera plugin (colour only; camera_hz 0 =
// the camera description's 30 Hz) and one tracker plugin (priority 1, after the camera).
#pragma once

#include <filesystem>
#include <string>

#include <yaml-cpp/yaml.h>

#include "engine/world/world_spec.h"
#include "tests/support/test_paths.h"

namespace periskin::test {

inline world::WorldSpec icub_ball_world(const Vec3& p_W, const Vec3& v_W, const Eigen::Vector4d& rgba, double radius,
                            const std::string& tracker, const std::string& tracker_params, double camera_hz = 0) {
  world::WorldSpec w;
  w.name = "vision_test";
  w.file = source_dir() / "worlds/vision_test.yaml";
  world::RobotSpec r;
  r.name = "icub";
  r.urdf = source_dir() / "robots/icub/icub.urdf";
  r.initial_joints = {{"neck_pitch", -0.2}};
  w.robots.push_back(r);
  world::ObjectSpec ball;
  ball.name = "ball";
  ball.shape.radius = radius;
  ball.motion = world::Motion::kKinematic;
  ball.X_WB = make_pose(p_W);
  ball.v_WB = v_W;
  ball.rgba = rgba;
  w.objects.push_back(ball);
  world::PluginSpec cam;
  cam.type = cam.name = "camera";
  cam.rate_hz = camera_hz;
  cam.params = YAML::Load("{depth: false}");
  w.plugins.push_back(cam);
  world::PluginSpec t;
  t.type = t.name = tracker;
  t.priority = 1;
  t.params = YAML::Load(tracker_params);
  w.plugins.push_back(t);
  return w;
}

}  // namespace periskin::test
