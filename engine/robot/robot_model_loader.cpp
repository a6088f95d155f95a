// load_robot_model: structure checked first (urdf_structure.h: line numbers, file order),
// content read with urdfdom, frame links merged, meshes read with assimp.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <map>
#include <mutex>

#include "engine/core/error.h"
#include "engine/robot/mesh_loader.h"
#include "engine/robot/robot_model.h"
#include "engine/robot/urdf_structure.h"

namespace periskin::robot {
namespace fs = std::filesystem;

namespace {

// Collects urdfdom's console_bridge messages (instead of printing them) while it parses.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      messages_ += (messages_.empty() ? "" : "; ") + text;
    }
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

std::string located(const fs::path& file, int line) {
  return core::location_prefix(file.string(), line);
}

Pose to_pose(const urdf::Pose& p) {
  Quat q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  if (q.norm() < 1e-12) q = Quat::Identity();
  return make_pose(Vec3(p.position.x, p.position.y, p.position.z), q.normalized().toRotationMatrix());
}

bool is_massless(const urdf::Link& link) { return !link.inertial || !(link.inertial->mass > 0); }

// Converts urdfdom geometry and loads meshes, caching files read more than once.
class GeometryReader {
 public:
  GeometryReader(const fs::path& urdf_file, const ModelSearchPath& search)
      : urdf_file_(urdf_file), search_(search) {}

  Geometry convert(const urdf::Geometry& g, const std::string& context) const {
    Geometry out;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        out.type = GeometryType::kBox;
        out.box_size = Vec3(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        out.type = GeometryType::kCylinder;
        out.radius = c.radius;
        out.length = c.length;
        break;
      }
      case urdf::Geometry::SPHERE:
        out.type = GeometryType::kSphere;
        out.radius = static_cast<const urdf::Sphere&>(g).radius;
        break;
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        out.type = GeometryType::kMesh;
        out.mesh_uri = m.filename;
        out.mesh_scale = Vec3(m.scale.x, m.scale.y, m.scale.z);
        try {
          out.mesh_file = resolve_model_uri(m.filename, urdf_file_, search_);
        } catch (const core::InputError& e) {
          throw core::InputError(std::string(e.what()) + " [" + context + "]");
        }
        break;
      }
      default:
        throw core::InputError(urdf_file_.string() + ": unsupported geometry in " + context);
    }
    return out;
  }

  std::shared_ptr<const TriangleMesh> load(const Geometry& g, const Pose& X_LG,
                                           const std::string& context) {
    const std::string key = g.mesh_file.string() + "|" + std::to_string(g.mesh_scale.x()) + "," +
                            std::to_string(g.mesh_scale.y()) + "," + std::to_string(g.mesh_scale.z());
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      it = cache_.emplace(key, load_mesh_file(g.mesh_file, g.mesh_scale, context)).first;
    }
    auto mesh = std::make_shared<TriangleMesh>(it->second);
    mesh->transform(X_LG);
    return mesh;
  }

 private:
  fs::path urdf_file_;
  ModelSearchPath search_;
  std::map<std::string, TriangleMesh> cache_;
};

std::mutex& console_bridge_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

int RobotModel::find_link(const std::string& n) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotModel::find_joint(const std::string& n) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotModel::find_frame(const std::string& n) const {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == n) return static_cast<int>(i);
  return -1;
}

std::size_t RobotModel::num_mesh_triangles() const {
  std::size_t n = 0;
  for (const auto& l : links) {
    for (const auto& v : l.visuals) n += v.mesh ? v.mesh->num_triangles() : 0;
    for (const auto& c : l.collisions) n += c.mesh ? c.mesh->num_triangles() : 0;
  }
  return n;
}

RobotModel load_robot_model(const fs::path& urdf_file, const ModelSearchPath& search,
                            const LoadOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(urdf_file, ec)) {
    throw core::InputError(urdf_file.string() + ": URDF file not found");
  }
  const UrdfStructure xml = check_urdf_structure(urdf_file);

  // Content through urdfdom; its messages are captured for the error text.
  urdf::ModelInterfaceSharedPtr urdf;
  std::string urdf_messages;
  {
    std::lock_guard<std::mutex> lock(console_bridge_mutex());
    CapturingOutputHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      urdf = urdf::parseURDFFile(urdf_file.string());
    } catch (const std::exception& e) {
      urdf_messages = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    urdf_messages += handler.messages();
  }
  if (!urdf) {
    throw core::InputError(urdf_file.string() + ": not a valid URDF: " +
                           (urdf_messages.empty() ? "urdfdom rejected it" : urdf_messages));
  }

  RobotModel model;
  model.name = urdf->getName();
  model.urdf_file = urdf_file;
  model.num_urdf_links = static_cast<int>(urdf->links_.size());
  model.num_urdf_joints = static_cast<int>(urdf->joints_.size());

  auto link_line = [&](const std::string& name) {
    auto it = xml.link_lines.find(name);
    return it == xml.link_lines.end() ? 0 : it->second;
  };
  // Children of each URDF link, in file order.
  std::map<std::string, std::vector<const UrdfJointElement*>> children;
  for (const auto& j : xml.joints) children[j.parent].push_back(&j);
  const std::string& urdf_root = xml.root;

  GeometryReader geometry(urdf_file, search);
  // Where each URDF link ended up: its body and its pose in that body.
  struct Placement {
    int body = -1;
    Pose X_BL = Pose::Identity();
  };
  std::map<std::string, Placement> placed;

  auto add_geometry = [&](const urdf::Link& ul, int body, const Pose& X_BL) {
    Link& b = model.links[body];
    for (std::size_t i = 0; i < ul.visual_array.size(); ++i) {
      const auto& v = ul.visual_array[i];
      if (!v || !v->geometry) continue;
      const std::string context = "link '" + ul.name + "' visual " + std::to_string(i) + ", " +
                                  located(urdf_file, link_line(ul.name)) + "<link>";
      GeometryElement e;
      e.name = v->name;
      e.X_LG = X_BL * to_pose(v->origin);
      e.geometry = geometry.convert(*v->geometry, context);
      e.material_name = v->material_name;
      urdf::MaterialSharedPtr mat = v->material;
      if (!mat && !v->material_name.empty()) mat = urdf->getMaterial(v->material_name);
      if (mat) {
        e.rgba = Eigen::Vector4d(mat->color.r, mat->color.g, mat->color.b, mat->color.a);
        e.texture = mat->texture_filename;
      }
      if (e.geometry.type == GeometryType::kMesh && options.load_visual_meshes) {
        e.mesh = geometry.load(e.geometry, e.X_LG, context);
      }
      b.visuals.push_back(std::move(e));
    }
    for (std::size_t i = 0; i < ul.collision_array.size(); ++i) {
      const auto& c = ul.collision_array[i];
      if (!c || !c->geometry) continue;
      const std::string context = "link '" + ul.name + "' collision " + std::to_string(i) + ", " +
                                  located(urdf_file, link_line(ul.name)) + "<link>";
      GeometryElement e;
      e.name = c->name;
      e.X_LG = X_BL * to_pose(c->origin);
      e.geometry = geometry.convert(*c->geometry, context);
      if (e.geometry.type == GeometryType::kMesh && options.load_collision_meshes) {
        e.mesh = geometry.load(e.geometry, e.X_LG, context);
      }
      b.collisions.push_back(std::move(e));
    }
  };
  auto new_body = [&](const urdf::Link& ul) {
    Link b;
    b.name = ul.name;
    if (!is_massless(ul)) {
      b.has_inertial = true;
      const auto& in = *ul.inertial;
      const Pose X_LI = to_pose(in.origin);
      Mat3 I_I;
      I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      b.inertial.mass = in.mass;
      b.inertial.p_LCm = X_LI.translation();
      b.inertial.I_Cm_L = X_LI.linear() * I_I * X_LI.linear().transpose();
      const double smallest = Eigen::SelfAdjointEigenSolver<Mat3>(I_I).eigenvalues().minCoeff();
      if (smallest < -1e-12 * std::max(1.0, I_I.norm())) {
        throw core::InputError(located(urdf_file, link_line(ul.name)) + "link '" + ul.name +
                               "': <inertia> is not positive semi-definite (smallest principal "
                               "moment " + std::to_string(smallest) + " kg m^2)");
      }
    }
    model.links.push_back(std::move(b));
    return static_cast<int>(model.links.size()) - 1;
  };

  // The root: a massless root fixed to a single body is the Gazebo `world` link.
  const urdf::LinkConstSharedPtr root = urdf->getLink(urdf_root);
  const auto& root_children = children[urdf_root];
  std::vector<const UrdfJointElement*> todo;  // stack for depth-first order
  if (is_massless(*root) && root_children.size() == 1) {
    const urdf::JointConstSharedPtr j = urdf->getJoint(root_children[0]->name);
    const urdf::LinkConstSharedPtr child = urdf->getLink(j->child_link_name);
    if (j->type == urdf::Joint::FIXED && !is_massless(*child)) {
      const Pose X_WR = to_pose(j->parent_to_joint_origin_transform);
      model.fixed_to_world = true;
      model.X_WR = X_WR;
      const int body = new_body(*child);
      placed[child->name] = {body, Pose::Identity()};
      placed[root->name] = {body, X_WR.inverse()};
      model.frames.push_back({root->name, child->name, body, X_WR.inverse()});
      add_geometry(*root, body, X_WR.inverse());
      add_geometry(*child, body, Pose::Identity());
      const auto& grand = children[child->name];
      for (auto it = grand.rbegin(); it != grand.rend(); ++it) todo.push_back(*it);
    }
  }
  if (placed.empty()) {
    const int body = new_body(*root);
    placed[root->name] = {body, Pose::Identity()};
    add_geometry(*root, body, Pose::Identity());
    for (auto it = root_children.rbegin(); it != root_children.rend(); ++it) todo.push_back(*it);
  }
  model.root_link = model.links.front().name;

  while (!todo.empty()) {
    const UrdfJointElement* xj = todo.back();
    todo.pop_back();
    const urdf::JointConstSharedPtr uj = urdf->getJoint(xj->name);
    const urdf::LinkConstSharedPtr child = urdf->getLink(xj->child);
    const Placement parent = placed.at(xj->parent);
    const Pose X_PJ = parent.X_BL * to_pose(uj->parent_to_joint_origin_transform);
    const std::string where = located(urdf_file, xj->line) + "joint '" + xj->name + "'";

    JointType type;
    switch (uj->type) {
      case urdf::Joint::FIXED: type = JointType::kFixed; break;
      case urdf::Joint::REVOLUTE: type = JointType::kRevolute; break;
      case urdf::Joint::CONTINUOUS: type = JointType::kContinuous; break;
      case urdf::Joint::PRISMATIC: type = JointType::kPrismatic; break;
      default:
        throw core::InputError(where + ": unsupported joint type '" + xj->type +
                               "' (supported: fixed, revolute, continuous, prismatic)");
    }
    if (type == JointType::kFixed && is_massless(*child)) {
      // A frame link: merged into the parent's body.
      const int body = parent.body;
      placed[child->name] = {body, X_PJ};
      model.frames.push_back({child->name, model.links[body].name, body, X_PJ});
      add_geometry(*child, body, X_PJ);
    } else {
      if (is_massless(*child)) {
        throw core::InputError(located(urdf_file, link_line(child->name)) + "link '" + child->name +
                               "' moves (child of " + xj->type + " joint '" + xj->name +
                               "') but has no mass: give it an <inertial> with mass > 0");
      }
      Joint j;
      j.name = xj->name;
      j.type = type;
      j.parent_link = parent.body;
      j.parent = model.links[parent.body].name;
      j.X_PJ = X_PJ;
      if (type != JointType::kFixed) {
        Vec3 axis(uj->axis.x, uj->axis.y, uj->axis.z);
        if (axis.norm() < 1e-9) throw core::InputError(where + ": zero <axis>");
        j.axis = axis.normalized();
        if (uj->limits) {
          j.limits.velocity = uj->limits->velocity;
          j.limits.effort = uj->limits->effort;
          if (type != JointType::kContinuous) {
            j.limits.has_position_limits = true;
            j.limits.lower = uj->limits->lower;
            j.limits.upper = uj->limits->upper;
            if (j.limits.lower > j.limits.upper) {
              throw core::InputError(where + ": <limit> lower " + std::to_string(j.limits.lower) +
                                     " is above upper " + std::to_string(j.limits.upper));
            }
          }
        } else if (type != JointType::kContinuous) {
          throw core::InputError(where + ": a " + xj->type + " joint needs a <limit>");
        }
        if (uj->dynamics) {
          j.damping = uj->dynamics->damping;
          j.friction = uj->dynamics->friction;
        }
      }
      const int body = new_body(*child);
      j.child_link = body;
      j.child = child->name;
      model.joints.push_back(j);
      const int joint_index = static_cast<int>(model.joints.size()) - 1;
      model.links[body].parent_joint = joint_index;
      model.links[parent.body].child_joints.push_back(joint_index);
      placed[child->name] = {body, Pose::Identity()};
      add_geometry(*child, body, Pose::Identity());
    }
    const auto& grand = children[xj->child];
    for (auto it = grand.rbegin(); it != grand.rend(); ++it) todo.push_back(*it);
  }
  return model;
}

}  // namespace periskin::robot
