// `periskin inspect MODEL.urdf`: the robot's tree (links, joints, limits, masses, meshes
// with triangle counts) and, for requested frames, their poses in the root link.
#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "engine/core/error.h"
#include "engine/robot/kinematics.h"
#include "engine/robot/robot_model.h"
#include "tools/periskin/command.h"

namespace periskin::cli {
namespace {

using nlohmann::json;
using robot::GeometryElement;
using robot::GeometryType;
using robot::JointType;
using robot::RobotModel;

struct InspectArgs {
  std::string model;
  std::vector<std::string> model_paths;
  std::vector<std::string> sets;
  std::vector<std::string> frames;
  bool json = false;
};

const char* type_name(JointType t) {
  switch (t) {
    case JointType::kFixed: return "fixed";
    case JointType::kRevolute: return "revolute";
    case JointType::kContinuous: return "continuous";
    case JointType::kPrismatic: return "prismatic";
  }
  return "?";
}

std::string geometry_text(const GeometryElement& e) {
  std::ostringstream s;
  const auto& g = e.geometry;
  switch (g.type) {
    case GeometryType::kBox:
      s << "box " << g.box_size.x() << " x " << g.box_size.y() << " x " << g.box_size.z() << " m";
      break;
    case GeometryType::kCylinder: s << "cylinder r " << g.radius << " l " << g.length << " m"; break;
    case GeometryType::kSphere: s << "sphere r " << g.radius << " m"; break;
    case GeometryType::kMesh:
      s << "mesh " << g.mesh_uri;
      if (g.mesh_scale != Vec3::Ones()) s << " scale " << g.mesh_scale.transpose();
      if (e.mesh) s << " (" << e.mesh->num_triangles() << " triangles)";
      break;
  }
  return s.str();
}

json geometry_json(const GeometryElement& e) {
  const auto& g = e.geometry;
  json j;
  switch (g.type) {
    case GeometryType::kBox: j = {{"type", "box"}, {"size", {g.box_size.x(), g.box_size.y(), g.box_size.z()}}}; break;
    case GeometryType::kCylinder: j = {{"type", "cylinder"}, {"radius", g.radius}, {"length", g.length}}; break;
    case GeometryType::kSphere: j = {{"type", "sphere"}, {"radius", g.radius}}; break;
    case GeometryType::kMesh:
      j = {{"type", "mesh"}, {"uri", g.mesh_uri}, {"file", g.mesh_file.string()},
           {"scale", {g.mesh_scale.x(), g.mesh_scale.y(), g.mesh_scale.z()}},
           {"triangles", e.mesh ? json(e.mesh->num_triangles()) : json(nullptr)}};
      break;
  }
  return j;
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json pose_json(const Pose& X) {
  json R = json::array();
  for (int r = 0; r < 3; ++r) R.push_back({X.linear()(r, 0), X.linear()(r, 1), X.linear()(r, 2)});
  return {{"p", {X.translation().x(), X.translation().y(), X.translation().z()}}, {"R", R}};
}

// "JOINT=RAD" pairs into a configuration.
Eigen::VectorXd parse_sets(const robot::Kinematics& k, const std::vector<std::string>& sets) {
  Eigen::VectorXd q = k.zero_configuration();
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw core::InputError("--set '" + s + "': expected JOINT=RAD");
    }
    const std::string name = s.substr(0, eq), value = s.substr(eq + 1);
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || value.empty()) {
      throw core::InputError("--set '" + s + "': '" + value + "' is not a number (rad or m)");
    }
    q[k.dof_index(name)] = v;
  }
  return q;
}

void print_tree(const RobotModel& m, const robot::Kinematics& k, int body, int depth) {
  const auto& l = m.links[body];
  const std::string pad(2 * depth, ' ');
  std::cout << pad << l.name;
  if (l.has_inertial) std::cout << "  mass " << l.inertial.mass << " kg";
  std::cout << "\n";
  for (const auto& v : l.visuals) std::cout << pad << "    visual    " << geometry_text(v) << "\n";
  for (const auto& c : l.collisions) std::cout << pad << "    collision " << geometry_text(c) << "\n";
  for (const auto& f : m.frames) {
    if (f.body_index == body) {
      std::cout << pad << "    frame     " << f.name << " at [" << f.X_BF.translation().transpose() << "]\n";
    }
  }
  for (int ji : l.child_joints) {
    const auto& j = m.joints[ji];
    std::cout << pad << "  + " << j.name << " (" << type_name(j.type);
    if (j.is_movable()) {
      std::cout << ", axis [" << j.axis.transpose() << "], dof " << k.dof_index(j.name);
      if (j.limits.has_position_limits) std::cout << ", [" << j.limits.lower << ", " << j.limits.upper << "]";
      if (j.limits.effort > 0) std::cout << ", effort " << j.limits.effort;
      if (j.limits.velocity > 0) std::cout << ", velocity " << j.limits.velocity;
      if (j.damping > 0) std::cout << ", damping " << j.damping;
      if (j.friction > 0) std::cout << ", friction " << j.friction;
    }
    std::cout << ")\n";
    print_tree(m, k, j.child_link, depth + 2);
  }
}

int run_inspect(const InspectArgs& a) {
  robot::ModelSearchPath search;
  for (const auto& p : a.model_paths) search.dirs.emplace_back(p);
  search = search.with_environment();
  const RobotModel m = robot::load_robot_model(a.model, search);
  const robot::Kinematics k(m);
  const Eigen::VectorXd q = parse_sets(k, a.sets);
  for (const auto& f : a.frames) {
    if (!k.has_frame(f)) {
      throw core::InputError("--frame '" + f + "': " + a.model + " has no link or frame of that name");
    }
  }

  if (a.json) {
    json links = json::array(), joints = json::array(), frames = json::array(), poses = json::object();
    for (const auto& l : m.links) {
      json visuals = json::array(), collisions = json::array();
      for (const auto& v : l.visuals) visuals.push_back(geometry_json(v));
      for (const auto& c : l.collisions) collisions.push_back(geometry_json(c));
      links.push_back({{"name", l.name},
                       {"mass", l.has_inertial ? json(l.inertial.mass) : json(nullptr)},
                       {"com", {l.inertial.p_LCm.x(), l.inertial.p_LCm.y(), l.inertial.p_LCm.z()}},
                       {"visuals", visuals},
                       {"collisions", collisions}});
    }
    for (const auto& j : m.joints) {
      joints.push_back({{"name", j.name}, {"type", type_name(j.type)}, {"parent", j.parent},
                        {"child", j.child}, {"axis", {j.axis.x(), j.axis.y(), j.axis.z()}},
                        {"lower", j.limits.has_position_limits ? json(j.limits.lower) : json(nullptr)},
                        {"upper", j.limits.has_position_limits ? json(j.limits.upper) : json(nullptr)},
                        {"velocity", j.limits.velocity}, {"effort", j.limits.effort},
                        {"damping", j.damping}, {"friction", j.friction},
                        {"origin", pose_json(j.X_PJ)}});
    }
    for (const auto& f : m.frames) frames.push_back({{"name", f.name}, {"body", f.body}, {"pose", pose_json(f.X_BF)}});
    for (const auto& f : a.frames) poses[f] = pose_json(k.frame_pose(q, f));
    json qj = json::object();
    for (int i = 0; i < k.num_dofs(); ++i) qj[k.dof_names()[i]] = q[i];
    json out = {{"name", m.name},
                {"urdf", a.model},
                {"num_urdf_links", m.num_urdf_links},
                {"num_urdf_joints", m.num_urdf_joints},
                {"root_link", m.root_link},
                {"fixed_to_world", m.fixed_to_world},
                {"num_dofs", k.num_dofs()},
                {"dofs", k.dof_names()},
                {"mesh_triangles", m.num_mesh_triangles()},
                {"links", links},
                {"joints", joints},
                {"merged_frames", frames},
                {"q", qj},
                {"frames", poses}};
    std::cout << out.dump(2) << "\n";
    return 0;
  }

  std::cout << "robot '" << m.name << "' from " << a.model << "\n"
            << "  URDF: " << m.num_urdf_links << " links, " << m.num_urdf_joints << " joints\n"
            << "  model: " << m.links.size() << " bodies, " << m.frames.size() << " merged frames, "
            << k.num_dofs() << " dofs, " << m.num_mesh_triangles() << " mesh triangles\n"
            << "  root: " << m.root_link << (m.fixed_to_world ? " (fixed to the world)" : "") << "\n\n";
  print_tree(m, k, 0, 0);
  if (!a.frames.empty()) {
    std::cout << "\nframes in " << m.root_link << " (X_RF):\n";
    for (const auto& f : a.frames) {
      const Pose X = k.frame_pose(q, f);
      std::cout << "  " << f << "\n    p = [" << X.translation().transpose() << "] m\n";
      for (int r = 0; r < 3; ++r) std::cout << (r == 0 ? "    R = [" : "        [") << X.linear().row(r) << "]\n";
    }
  }
  return 0;
}

CommandAction setup_inspect(CLI::App& app) {
  auto args = std::make_shared<InspectArgs>();
  app.add_option("model", args->model, "URDF file")->required();
  app.add_option("--model-path", args->model_paths,
                 "folder holding packages for package:// and model:// URIs (repeatable; then "
                 "PERISKIN_MODEL_PATH, ROS_PACKAGE_PATH)");
  app.add_option("--set", args->sets, "joint position JOINT=RAD (or m), repeatable; others 0");
  app.add_option("--frame", args->frames, "link or frame whose pose in the root link to print (repeatable)");
  app.add_flag("--json", args->json, "print one JSON object");
  return [args] { return run_inspect(*args); };
}

}  // namespace

PERISKIN_CLI_COMMAND("inspect", "print a robot model's tree, limits, masses, meshes and frame poses",
                     setup_inspect);

}  // namespace periskin::cli
