// attach: moves kinematic world objects along with robot frames, e.g. a colour marker on
// the fingertip for double touch with vision (paper Table 2), which the eye cameras see and
// plugins/vision's marker_tracker tracks.
//
// Does (PreStep, every step): for each object O fixed at X_FO in frame F of `robot`, the
// frame's pose X_WF and twist at t_k (kinematics: the frame Jacobian times the joint
// velocities), and moves O (set_pose of a kinematic body: it gets there during the step) to
// the pose predicted for t_(k+1): p_WO + v_WO dt, orientation R_WF R_FO. Error of the
// prediction: the frame's acceleration over one step (0.5 a dt^2: micrometres for the arm).
// Objects with `collides: false` are purely visual (they never push the robot).
// Frames: F a body or frame of the robot (Kinematics::has_frame); offsets in F.
// Parameters:
//   robot    string  robot carrying the frames                        ("icub")
//   objects  map     {<object name>: {frame: F, position: [x, y, z] m ([0,0,0]),
//                    rpy: [r, p, y] rad ([0,0,0])}}: kinematic objects of the world (required)
// Topics: none. Summary: `objects` (count).
#include "engine/core/error.h"
#include "engine/plugin/registry.h"
#include "engine/robot/sim_robot.h"
#include "engine/world/yaml_reader.h"

namespace periskin::plugins {

class AttachPlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("robot", ParamType::kString, "robot carrying the frames").def("icub");
    s.add("objects", ParamType::kMap, "kinematic objects: {name: {frame, position: [x,y,z] m, rpy: [r,p,y] rad}}");
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& P = ctx.params();
    robot_name_ = P.get_string("robot");
    robot_ = &ctx.robot_param("robot");
    const world::Located objects = P.get_node("objects");
    if (objects.node.size() == 0) P.fail("objects", "at least one object");
    for (auto it = objects.node.begin(); it != objects.node.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      const world::Located at = objects.child(it->second, name);
      if (!at.node.IsMap()) at.fail("a map {frame, position, rpy}");
      world::MapReader r(at, {"frame", "position", "rpy"});
      Item item;
      const auto id = ctx.world().find(name);
      if (!id) at.fail("the name of a world object ('" + name + "' is not one)");
      if (ctx.world().info(*id).motion != world::Motion::kKinematic) at.fail("a kinematic object ('" + name + "' is not)");
      item.body = *id;
      item.frame = r.get("frame").as_string();
      if (!robot_->kinematics().has_frame(item.frame)) {
        r.at("frame").fail("a frame of robot '" + robot_name_ + "'");
      }
      const Vec3 pos = r.has("position") ? r.at("position").as_vec3() : Vec3::Zero();
      const Vec3 rpy = r.has("rpy") ? r.at("rpy").as_vec3() : Vec3::Zero();
      r.finish();
      item.X_FO = make_pose(pos, rotation_from_rpy(rpy));
      items_.push_back(item);
    }
  }

  void pre_step(plugin::PreStepContext& ctx) override {
    auto& w = ctx.world();
    const double dt = w.time_step();
    const Eigen::VectorXd q = robot_->joint_positions(), qd = robot_->joint_velocities();
    const Pose X_WR = robot_->root_pose();
    for (const auto& it : items_) {
      if (!w.exists(it.body)) continue;
      const Pose X_RF = robot_->kinematics().frame_pose(q, it.frame);
      const Eigen::VectorXd twist = robot_->kinematics().frame_jacobian(q, it.frame) * qd;  // [w; v] in R
      const Vec3 p_FO_R = X_RF.linear() * it.X_FO.translation();
      const Vec3 v_R = twist.tail<3>() + twist.head<3>().cross(p_FO_R);
      const Pose X_WO = X_WR * X_RF * it.X_FO;
      Pose next = X_WO;
      next.translation() += dt * (X_WR.linear() * v_R);
      w.set_pose(it.body, next);
    }
  }

  nlohmann::json summary() const override { return {{"objects", items_.size()}}; }

 private:
  struct Item {
    world::BodyId body = -1;
    std::string frame;
    Pose X_FO = Pose::Identity();
  };
  std::string robot_name_;
  robot::SimRobot* robot_ = nullptr;
  std::vector<Item> items_;
};

PERISKIN_PLUGIN(AttachPlugin, "attach", "moves kinematic objects along with robot frames (e.g. a fingertip marker)")

}  // namespace periskin::plugins
