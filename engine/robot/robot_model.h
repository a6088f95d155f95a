// RobotModel: a robot as loaded from a URDF (links with inertia and geometry, joints,
// named frames), and load_robot_model() that reads it with urdfdom and its meshes with
// assimp.
//
// Bodies and frames: every URDF link with mass is a body (RobotModel::links). A link
// without mass hanging on a fixed joint (a "frame link", e.g. l_hand_dh_frame) is merged
// into the body it is fixed to and kept as a named Frame with its pose in that body; its
// geometry moves to the body. A massless URDF root with exactly one fixed child joint (the
// Gazebo `world` link) is merged the same way and marks the model fixed to the world.
// Order: links[0] is the root body; links and joints are listed depth first from the root
// (a parent before its children; siblings in the order of their joints in the file).
// Units: SI (m, kg, kg m^2, rad); mesh vertices in metres in their link frame.
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/frames.h"
#include "engine/robot/model_search_path.h"
#include "engine/robot/triangle_mesh.h"

namespace periskin::robot {

enum class GeometryType { kBox, kCylinder, kSphere, kMesh };

/// One <geometry>: a primitive centred on its origin (cylinder along z) or a mesh file.
struct Geometry {
  GeometryType type = GeometryType::kBox;
  Vec3 box_size = Vec3::Zero();  // full edge lengths, m
  double radius = 0;             // sphere, cylinder
  double length = 0;             // cylinder
  std::string mesh_uri;          // as written in the URDF
  std::filesystem::path mesh_file;  // resolved
  Vec3 mesh_scale = Vec3::Ones();
};

/// A <visual> or <collision> element, placed in its link (body) frame L.
struct GeometryElement {
  std::string name;
  Pose X_LG = Pose::Identity();  // the element's <origin> (composed with a merged frame's pose)
  Geometry geometry;
  std::string material_name;              // visuals only
  std::optional<Eigen::Vector4d> rgba;    // <material><color>, visuals only
  std::string texture;                    // <material><texture filename>, as written
  /// Mesh geometry only: the loaded mesh, scaled and placed in L (X_LG applied).
  std::shared_ptr<const TriangleMesh> mesh;
};

/// <inertial>: mass and rotational inertia about the centre of mass Cm.
struct Inertial {
  double mass = 0;                // kg
  Vec3 p_LCm = Vec3::Zero();      // centre of mass in L
  Mat3 I_Cm_L = Mat3::Zero();     // about Cm, expressed in L, kg m^2
};

struct Link {
  std::string name;
  Inertial inertial;
  bool has_inertial = false;
  std::vector<GeometryElement> visuals;
  std::vector<GeometryElement> collisions;
  int parent_joint = -1;          // index in RobotModel::joints; -1 for the root
  std::vector<int> child_joints;
};

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

struct JointLimits {
  bool has_position_limits = false;  // false for continuous and fixed joints
  double lower = 0, upper = 0;       // rad or m
  double velocity = 0;               // rad/s or m/s (0: none given)
  double effort = 0;                 // N m or N (0: none given)
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  std::string parent, child;         // body names (after merging frame links)
  int parent_link = -1, child_link = -1;
  /// X_PJ: the joint frame J in the parent body P; the child frame coincides with J at q = 0.
  Pose X_PJ = Pose::Identity();
  Vec3 axis = Vec3::UnitX();         // unit, in J (and in the child frame)
  JointLimits limits;
  double damping = 0;                // N m s/rad or N s/m
  double friction = 0;               // N m or N
  bool is_movable() const { return type != JointType::kFixed; }
};

/// A named frame F fixed in a body B (a merged frame link).
struct Frame {
  std::string name;
  std::string body;
  int body_index = -1;
  Pose X_BF = Pose::Identity();
};

struct RobotModel {
  std::string name;
  std::filesystem::path urdf_file;
  std::vector<Link> links;       // bodies, root first, depth first
  std::vector<Joint> joints;     // depth first; joints[k] leads to a body after its parent
  std::vector<Frame> frames;     // merged massless links
  std::string root_link;
  /// True when the URDF root is a massless link fixed to one body (a Gazebo `world`);
  /// X_WR is then that joint's origin.
  bool fixed_to_world = false;
  Pose X_WR = Pose::Identity();
  int num_urdf_links = 0;        // as urdfdom sees them
  int num_urdf_joints = 0;

  /// Index of the body named `name`, or -1.
  int find_link(const std::string& name) const;
  /// Index of the joint named `name`, or -1.
  int find_joint(const std::string& name) const;
  /// Index of the frame named `name`, or -1.
  int find_frame(const std::string& name) const;
  /// Number of loaded mesh triangles over all visuals and collisions.
  std::size_t num_mesh_triangles() const;
};

struct LoadOptions {
  bool load_visual_meshes = true;     // false: visual meshes are resolved but not read
  bool load_collision_meshes = true;
};

/// Loads a URDF and its meshes. Throws core::InputError naming the file and the element
/// (link, joint, line) for: a file that is not XML or not a URDF, an unknown parent or child
/// link, a kinematic loop or several roots, a moving link without mass, an unsupported
/// joint type (floating, planar), an unresolvable package:// or model:// URI, a missing,
/// unreadable or empty mesh, an unsupported mesh format.
RobotModel load_robot_model(const std::filesystem::path& urdf_file,
                            const ModelSearchPath& search = {}, const LoadOptions& options = {});

}  // namespace periskin::robot
