// WorldSpec: a world file, parsed and validated (see docs/world-files.md for the format).
//
// Units are SI; poses are X_WB (body B in world W) unless stated otherwise. File paths are
// already resolved against the world file's folder.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/core/frames.h"

namespace periskin::world {

struct PhysicsSpec {
  double time_step = 0.001;  ///< s; the step of the plugin schedule and of the bus clock
  int substeps = 2;          ///< Bullet steps per time step (internal step = time_step / substeps)
  Vec3 gravity{0.0, 0.0, -9.81};  ///< m/s^2, in W
  int solver_iterations = 50;
  /// Contact points farther apart than this are not reported as contacts (m).
  double contact_report_distance = 1e-4;
};

enum class ShapeType { kSphere, kBox, kCylinder, kCapsule };
const char* to_string(ShapeType t);

/// Primitive shapes in their own frame; cylinders and capsules have their axis along +z.
struct ShapeSpec {
  ShapeType type = ShapeType::kSphere;
  double radius = 0.0;  ///< sphere, cylinder, capsule (m)
  Vec3 size = Vec3::Zero();  ///< box: full edge lengths (m)
  double length = 0.0;  ///< cylinder: full length; capsule: length between the cap centres (m)
};

enum class Motion { kDynamic, kStatic, kKinematic };
const char* to_string(Motion m);

struct ObjectSpec {
  std::string name;
  ShapeSpec shape;
  Pose X_WB = Pose::Identity();
  Vec3 v_WB = Vec3::Zero();  ///< initial linear velocity (m/s)
  Vec3 w_WB = Vec3::Zero();  ///< initial angular velocity (rad/s)
  Motion motion = Motion::kDynamic;
  double mass = 0.0;  ///< kg; > 0 for dynamic objects
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
  double friction = 0.5;
  double restitution = 0.0;
  double rolling_friction = 0.0;  ///< resists rolling (m); 0: spheres roll forever
  bool stimulus = false;  ///< sensed by the skin as a stimulus
  /// false: no contacts and no ray hits at all (a purely visual object, e.g. a colour
  /// marker moved along with a robot link by the `attach` plugin); still rendered.
  bool collides = true;
};

/// A robot link that the skin senses as a stimulus: a sphere at a frame of the robot
/// (e.g. the index fingertip for double touch).
struct StimulusFrameSpec {
  std::string frame;
  double radius = 0.008;  ///< m
};

struct RobotSpec {
  std::string name;
  std::filesystem::path urdf;  ///< as written (package:// URIs are kept unresolved)
  Pose X_WR = Pose::Identity();
  bool fixed_base = true;
  std::map<std::string, double> initial_joints;  ///< rad or m, by URDF joint name
  std::vector<std::string> locked_joints;
  std::string control = "motor";  ///< "motor" (Bullet joint motors) or "pd" (PD torques)
  std::vector<StimulusFrameSpec> stimulus_frames;
  /// Collisions between the robot's own links: off by default; `true` for every pair more
  /// than one movable joint apart, or a list of link-name pairs that alone collide.
  bool self_collision = false;
  std::vector<std::pair<std::string, std::string>> self_collision_pairs;
};

struct PluginSpec {
  std::string type;  ///< registered plugin name
  std::string name;  ///< instance name (unique in the world; default: the type)
  double rate_hz = 0.0;  ///< 0: every step
  int priority = 0;      ///< lower runs first within a phase; ties: world-file order
  YAML::Node params;     ///< the `params` map, validated by the plugin's schema later
  int line = 0;          ///< 1-based position of the block, for messages
  int column = 0;
};

struct OutputSpec {
  std::filesystem::path dir;  ///< empty: the CLI's --out or out/<world name>
};

/// simulation: physics steps the world. real_robot: the runner paces to the wall clock and
/// skips physics; an adapter plugin (e.g. yarp) injects the measured robot state in PreStep.
enum class RunMode { kSimulation, kRealRobot };

struct WorldSpec {
  std::filesystem::path file;
  std::string name;
  RunMode mode = RunMode::kSimulation;
  uint64_t seed = 0;
  double duration = 1.0;  ///< s of simulated time
  PhysicsSpec physics;
  std::vector<std::filesystem::path> model_paths;
  std::vector<ObjectSpec> objects;
  std::vector<RobotSpec> robots;
  std::vector<PluginSpec> plugins;
  OutputSpec outputs;
};

}  // namespace periskin::world
