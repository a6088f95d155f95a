// ground_truth: publishes the true state of bodies and the contacts of the world.
//
// Senses: the physics world's poses, velocities and contact points (no noise).
// Frames: everything in the world frame W (see engine/bus/msgs/body_states.h, contacts.h).
// Phase: PostStep at rate_hz (default every step).
// Parameters:
//   bodies   string list  names of bodies to publish; empty = every body      (default [])
//   contacts bool         also publish world/contacts                         (default true)
// Topics out: world/bodies (msgs::BodyStates), world/contacts (msgs::Contacts),
//             robot/<name>/joints (msgs::JointStates) for every robot.
#include "engine/bus/msgs/body_states.h"
#include "engine/bus/msgs/contacts.h"
#include "engine/bus/msgs/joint_states.h"
#include "engine/plugin/registry.h"
#include "engine/robot/sim_robot.h"

namespace periskin::plugins {

class GroundTruthPlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    plugin::Schema s;
    s.add("bodies", plugin::ParamType::kStringList, "bodies to publish; empty: all")
        .def_node(YAML::Load("[]"));
    s.add("contacts", plugin::ParamType::kBool, "also publish world/contacts").def(true);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    names_ = ctx.params().get_strings("bodies");
    for (const auto& n : names_) {
      if (!ctx.world().find(n)) ctx.params().fail("bodies", "names of existing bodies ('" + n + "' is none)");
    }
    with_contacts_ = ctx.params().get_bool("contacts");
    bodies_pub_ = ctx.bus().advertise<msgs::BodyStates>("world/bodies");
    if (with_contacts_) contacts_pub_ = ctx.bus().advertise<msgs::Contacts>("world/contacts");
    for (const auto& r : ctx.world().robot_names()) {
      joints_pub_.emplace_back(r, ctx.bus().advertise<msgs::JointStates>("robot/" + r + "/joints"));
    }
  }

  void post_step(plugin::PostStepContext& ctx) override {
    const auto& w = ctx.world();
    msgs::BodyStates states;
    auto add = [&](world::BodyId id) {
      msgs::BodyState s;
      s.name = w.info(id).name;
      s.id = id;
      const Pose X = w.pose(id);
      s.p_WB = X.translation();
      s.q_WB = Quat(X.linear());
      s.v_WB = w.linear_velocity(id);
      s.w_WB = w.angular_velocity(id);
      states.bodies.push_back(std::move(s));
    };
    if (names_.empty()) {
      for (const auto id : w.body_ids()) add(id);
    } else {
      for (const auto& n : names_) {
        if (auto id = w.find(n)) add(*id);
      }
    }
    bodies_pub_.publish(std::move(states));
    for (auto& [name, pub] : joints_pub_) {
      const robot::SimRobot& r = w.robot(name);
      msgs::JointStates js;
      js.robot = name;
      js.names = r.kinematics().dof_names();
      const Eigen::VectorXd q = r.joint_positions(), v = r.joint_velocities(), tau = r.joint_torques();
      js.q.assign(q.data(), q.data() + q.size());
      js.v.assign(v.data(), v.data() + v.size());
      js.tau.assign(tau.data(), tau.data() + tau.size());
      pub.publish(std::move(js));
    }
    if (with_contacts_) {
      msgs::Contacts cs;
      for (const auto& c : w.contacts()) {
        msgs::Contact m;
        m.body_a = w.info(c.a).name;
        m.body_b = w.info(c.b).name;
        m.id_a = c.a;
        m.id_b = c.b;
        m.p_W = c.p_W;
        m.n_W = c.n_W;
        m.depth = c.depth;
        m.impulse = c.impulse;
        cs.contacts.push_back(std::move(m));
      }
      max_contacts_ = std::max(max_contacts_, cs.contacts.size());
      contacts_pub_.publish(std::move(cs));
    }
    ++published_;
  }

  nlohmann::json summary() const override {
    return {{"published", published_}, {"max_contacts", max_contacts_}};
  }

 private:
  std::vector<std::string> names_;
  bool with_contacts_ = true;
  bus::Publisher<msgs::BodyStates> bodies_pub_;
  bus::Publisher<msgs::Contacts> contacts_pub_;
  std::vector<std::pair<std::string, bus::Publisher<msgs::JointStates>>> joints_pub_;
  int64_t published_ = 0;
  size_t max_contacts_ = 0;
};

PERISKIN_PLUGIN(GroundTruthPlugin, "ground_truth", "publishes true body states and contacts")

}  // namespace periskin::plugins
