// controller: the avoidance / reaching controller of Roncone et al. (2016), eq. 6.
//
// Senses: the PPS activations of chosen skin parts (topic <topic_prefix>/<part>/activations,
// msgs::TaxelActivations: per representative taxel an activation in [0, 1] and its position
// p_F and normal n_F in the part's attachment frame F) and the robot's joint positions.
// Does: over the taxels above `threshold`, P = activation-weighted mean position and N =
// activation-weighted mean normal (activation_target.h); moves the point P, fixed in F, of
// the arm chain that carries F along -N (avoid) or +N (reach) at the constant Cartesian
// speed `speed`, by velocity control through the point Jacobian (damped least squares over
// the chain's dofs, joint position and speed limits respected, point_velocity_control.h).
// The direction is frozen in the root frame at each event (as the original's
// setTaskVelocities); a command is held for `persistence_s` after the last event; P is not
// moved out of a sphere of `workspace_radius` around its home position; after `idle_s`
// without events the chain returns to its home posture (the posture at reset) along a
// minimum-jerk joint trajectory of at least `home_time_s`.
// Motor equivalence: any skin part of either arm can drive the controller; its frame tells
// which chain moves (the chosen dofs that move F). Parts whose chains share a dof form one
// group: one command at a time per group, the part with the highest activation wins.
//
// Frames: P, N in F; directions commanded in the robot root frame R; published in W.
// Phase: PreStep (reads activations and commands, sets joint targets), at the plugin's rate
// (default every step; the original ran at 20 Hz). Finish: CSV.
// Parameters (defaults and their origin: ../shared/reference/pps-algorithm.md §1.6, paper):
//   robot             string       robot name                                  ("icub")
//   parts             string list  skin parts to react to                      (required)
//   frames            string list  attachment frame per part; [] = the known iCub frame
//                                  of each part name (l_forearm/left_forearm ->
//                                  l_forearm_dh_frame, l_hand/left_hand -> l_hand_dh_frame,
//                                  l_upper_arm/left_upper_arm -> l_upper_arm, same for r_)
//   behaviour         string       avoid | reach | off                          ("avoid")
//   threshold         double       activation threshold, [0, 1]                    (0.4)
//   speed             double m/s   Cartesian speed of P, (0, 10]                   (0.10)
//   persistence_s     double s     a command is held this long after an event      (0.3)
//   idle_s            double s     return home after this long without events      (1.0)
//   workspace_radius  double m     P stays within this distance of its home        (0.2)
//   dofs              string list  joints that may move: "arm" (the 7 arm joints of
//                                  either side), "torso" (3), or joint names   (["arm"])
//   dls_damping       double m     damped-least-squares lambda                    (0.01)
//   home_time_s       double s     shortest return-home duration                   (0.9)
//   topic_prefix      string       activations topic prefix                       ("pps")
// Topics in:  <topic_prefix>/<part>/activations (msgs::TaxelActivations),
//             controller/<instance>/behaviour (msgs::ControllerBehaviour).
// Topics out: controller/<instance>/state (msgs::ControllerState, one per group per tick).
// Output: <out>/<instance>_state.csv (the state at every tick), <out>/<instance>_speed.png
//   (commanded and achieved speed of P over time); summary.json: time active,
//   approaches handled, events, workspace stops, home returns, joint ranges (deg, paper
//   Table 6) and end-effector ranges (m in R, Table 7) per group.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "engine/robot/dof_groups.h"
#include "engine/bus/msgs/controller_behaviour.h"
#include "engine/bus/msgs/controller_state.h"
#include "engine/bus/msgs/taxel_activations.h"
#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/plugin/registry.h"
#include "engine/robot/point_velocity_control.h"
#include "engine/robot/sim_robot.h"
#include "engine/runner/plot_script.h"
#include "plugins/controller/activation_target.h"

namespace periskin::plugins {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::string known_part_frame(const std::string& part) {
  static const std::map<std::string, std::string> frames = {
      {"l_forearm", "l_forearm_dh_frame"},  {"left_forearm", "l_forearm_dh_frame"},
      {"r_forearm", "r_forearm_dh_frame"},  {"right_forearm", "r_forearm_dh_frame"},
      {"l_hand", "l_hand_dh_frame"},        {"left_hand", "l_hand_dh_frame"},
      {"r_hand", "r_hand_dh_frame"},        {"right_hand", "r_hand_dh_frame"},
      {"l_upper_arm", "l_upper_arm"},       {"left_upper_arm", "l_upper_arm"},
      {"r_upper_arm", "r_upper_arm"},       {"right_upper_arm", "r_upper_arm"}};
  const auto it = frames.find(part);
  return it == frames.end() ? "" : it->second;
}

double min_jerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

}  // namespace

class ControllerPlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("robot", ParamType::kString, "robot name").def(std::string("icub"));
    s.add("parts", ParamType::kStringList, "skin parts whose activations drive the controller");
    s.add("frames", ParamType::kStringList,
          "attachment frame per part ([] = the known iCub frame of each part name)")
        .def_node(YAML::Load("[]"));
    s.add("behaviour", ParamType::kString, "avoid (-N), reach (+N) or off")
        .choices({"avoid", "reach", "off"}).def(std::string("avoid"));
    s.add("threshold", ParamType::kDouble, "taxels above this activation contribute (paper: 0.4)")
        .range(0.0, 1.0).def(0.4);
    s.add("speed", ParamType::kDouble, "Cartesian speed of the controlled point (paper: 10 cm/s)")
        .unit("m/s").range(0.0, 10.0).def(0.10);
    s.add("persistence_s", ParamType::kDouble, "a command is held this long after an event")
        .unit("s").range(0.0, 100.0).def(0.3);
    s.add("idle_s", ParamType::kDouble, "return home after this long without events")
        .unit("s").range(0.0, 1e6).def(1.0);
    s.add("workspace_radius", ParamType::kDouble, "P stays within this distance of its home")
        .unit("m").range(0.0, 10.0).def(0.2);
    s.add("dofs", ParamType::kStringList, "joints that may move: arm, torso or joint names")
        .def_node(YAML::Load("[arm]"));
    s.add("dls_damping", ParamType::kDouble, "damped-least-squares lambda")
        .unit("m").range(0.0, 1.0).def(0.01);
    s.add("home_time_s", ParamType::kDouble, "shortest return-home duration")
        .unit("s").range(0.01, 100.0).def(0.9);
    s.add("topic_prefix", ParamType::kString, "activations topic prefix").def(std::string("pps"));
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& P = ctx.params();
    const robot::SimRobot& r = ctx.robot_param("robot");
    robot_ = r.name();
    const robot::Kinematics& kin = r.kinematics();
    behaviour_ = P.get_string("behaviour");
    threshold_ = P.get_double("threshold");
    speed_ = P.get_double("speed");
    if (!(speed_ > 0.0)) P.fail("speed", "a positive speed (m/s)");
    persistence_s_ = P.get_double("persistence_s");
    idle_s_ = P.get_double("idle_s");
    radius_ = P.get_double("workspace_radius");
    damping_ = P.get_double("dls_damping");
    home_time_s_ = P.get_double("home_time_s");
    period_s_ = 1.0 / ctx.rate_hz();
    vmax_ = robot::joint_speed_limits(r.model(), kin);
    dof_names_ = kin.dof_names();

    const auto names = P.get_strings("parts");
    if (names.empty()) P.fail("parts", "at least one skin part");
    const auto frames = P.get_strings("frames");
    if (!frames.empty() && frames.size() != names.size()) {
      P.fail("frames", "one frame per part (" + std::to_string(names.size()) + "), or []");
    }
    // Candidate dofs.
    std::set<int> candidates;
    for (const auto& d : P.get_strings("dofs")) {
      const std::vector<std::string> joints = robot::dof_group_joints(d);
      for (const auto& j : joints) {
        int idx = -1;
        try {
          idx = kin.dof_index(j);
        } catch (const core::InputError&) {
          if (d == j) P.fail("dofs", "arm, torso or joint names of robot '" + robot_ + "' (" + j + " is none)");
          continue;  // a group keyword on a robot without that joint
        }
        if (!r.is_locked(idx)) candidates.insert(idx);
      }
    }
    const Eigen::VectorXd q = r.joint_positions();
    for (size_t i = 0; i < names.size(); ++i) {
      Part part;
      part.name = names[i];
      part.frame = frames.empty() ? known_part_frame(names[i]) : frames[i];
      if (part.frame.empty()) {
        P.fail("parts", "known skin part names (l_forearm, left_forearm, l_hand, left_hand, "
                        "l_upper_arm, left_upper_arm and r_/right_ ones) or their frames in "
                        "`frames` ('" + names[i] + "' is unknown)");
      }
      if (!kin.has_frame(part.frame)) {
        P.fail(frames.empty() ? "parts" : "frames",
               "a frame of robot '" + robot_ + "' for part '" + names[i] + "' (" + part.frame +
                   " is none)");
      }
      const Eigen::MatrixXd J = kin.frame_jacobian(q, part.frame);
      for (int d : candidates) {
        if (J.col(d).norm() > 1e-9) part.dofs.push_back(d);
      }
      if (part.dofs.empty()) {
        P.fail("dofs", "joints that move frame " + part.frame + " of part '" + names[i] + "'");
      }
      part.sub = ctx.bus().subscribe<msgs::TaxelActivations>(P.get_string("topic_prefix") + "/" +
                                                             names[i] + "/activations");
      parts_.push_back(std::move(part));
    }
    // Groups: parts whose chains share a dof.
    std::vector<int> group(parts_.size());
    for (size_t i = 0; i < parts_.size(); ++i) group[i] = static_cast<int>(i);
    auto root = [&](int i) {
      while (group[i] != i) i = group[i];
      return i;
    };
    for (size_t i = 0; i < parts_.size(); ++i)
      for (size_t j = i + 1; j < parts_.size(); ++j) {
        const auto& a = parts_[i].dofs;
        const auto& b = parts_[j].dofs;
        bool share = false;
        for (int d : a) share = share || std::find(b.begin(), b.end(), d) != b.end();
        if (share) group[root(static_cast<int>(j))] = root(static_cast<int>(i));
      }
    std::map<int, int> group_index;
    for (size_t i = 0; i < parts_.size(); ++i) {
      const int g = root(static_cast<int>(i));
      if (!group_index.count(g)) {
        group_index[g] = static_cast<int>(groups_.size());
        groups_.emplace_back();
      }
      Group& G = groups_[group_index[g]];
      parts_[i].group = group_index[g];
      G.parts.push_back(static_cast<int>(i));
      G.name += (G.name.empty() ? "" : "+") + parts_[i].name;
      for (int d : parts_[i].dofs)
        if (std::find(G.dofs.begin(), G.dofs.end(), d) == G.dofs.end()) G.dofs.push_back(d);
    }
    for (auto& G : groups_) {
      std::sort(G.dofs.begin(), G.dofs.end());
      for (const char* ee : {"l_hand_dh_frame", "r_hand_dh_frame"}) {
        if (!kin.has_frame(ee)) continue;
        const Eigen::MatrixXd J = kin.frame_jacobian(q, ee);
        bool moved = false;
        for (int d : G.dofs) moved = moved || J.col(d).norm() > 1e-9;
        if (moved) G.end_effectors.push_back(ee);
      }
    }
    commands_ = ctx.bus().subscribe<msgs::ControllerBehaviour>("controller/" + ctx.instance_name() + "/behaviour");
    state_ = ctx.bus().advertise<msgs::ControllerState>("controller/" + ctx.instance_name() + "/state");
    prefix_ = ctx.instance_name();
  }

  void reset(plugin::ResetContext& ctx) override {
    const robot::SimRobot& r = ctx.world().robot(robot_);
    q_home_ = r.joint_positions();
    for (auto& G : groups_) {
      G.mode = Mode::kIdle;
      G.at_home = true;
      G.t_event = -1e300;
      G.q_min = G.q_max = q_home_;
      G.ee_min.assign(G.end_effectors.size(), Vec3::Constant(1e300));
      G.ee_max.assign(G.end_effectors.size(), Vec3::Constant(-1e300));
    }
  }

  void pre_step(plugin::PreStepContext& ctx) override {
    const double t = ctx.t();
    robot::SimRobot& r = ctx.world().robot(robot_);
    const robot::Kinematics& kin = r.kinematics();
    const Eigen::VectorXd q = r.joint_positions();
    const Pose X_WR = r.root_pose();

    for (const auto& c : commands_.take()) {
      const std::string& b = c.msg->behaviour;
      if (b != "avoid" && b != "reach" && b != "off") {
        ++bad_commands_;
        core::log().warn("controller {}: ignoring behaviour '{}' (expected avoid, reach or off)",
                         prefix_, b);
        continue;
      }
      if (b != behaviour_) ++behaviour_switches_;
      behaviour_ = b;
    }

    // The newest activations of each part -> at most one candidate command per group.
    std::vector<int> best_part(groups_.size(), -1);
    std::vector<ActivationTarget> best(groups_.size());
    for (size_t i = 0; i < parts_.size(); ++i) {
      Part& part = parts_[i];
      const auto m = part.sub.take_latest();
      if (!m) continue;
      if (!matches(*m, part)) {
        if (part.mismatches++ == 0) {
          core::log().warn("controller {}: part '{}' activations come in frame '{}/{}', "
                           "expected {}/{}; ignored", prefix_, part.name, m->robot, m->frame,
                           robot_, part.frame);
        }
        continue;
      }
      const ActivationTarget a = activation_target(*m, threshold_);
      if (!a.valid) continue;
      ++part.events;
      if (best_part[part.group] < 0 || a.max_activation > best[part.group].max_activation) {
        best_part[part.group] = static_cast<int>(i);
        best[part.group] = a;
      }
    }

    for (size_t g = 0; g < groups_.size(); ++g) {
      Group& G = groups_[g];
      if (behaviour_ != "off" && best_part[g] >= 0) {
        const Part& part = parts_[best_part[g]];
        if (G.mode != Mode::kActive && G.mode != Mode::kStopped) ++G.approaches;
        ++G.events;
        const double sign = behaviour_ == "avoid" ? -1.0 : 1.0;
        const Pose X_RF = kin.frame_pose(q, part.frame);
        G.part = best_part[g];
        G.p_F = best[g].p_F;
        G.n_F = best[g].n_F;
        G.n_R = X_RF.linear() * best[g].n_F;
        G.dir_R = sign * G.n_R;
        G.activation = best[g].max_activation;
        G.taxels = best[g].taxels;
        G.t_event = t;
        G.p_home_W = X_WR * kin.frame_pose(q_home_, part.frame) * G.p_F;
        G.mode = Mode::kActive;  // the workspace check below may stop it again
      }
      if (behaviour_ == "off" && G.mode == Mode::kActive) hold(G, r, q);
      if ((G.mode == Mode::kActive || G.mode == Mode::kStopped) && t - G.t_event > persistence_s_) {
        hold(G, r, q);
      }
      if (G.mode == Mode::kIdle && !G.at_home && t - G.t_event > idle_s_) start_home(G, q, t);

      Vec3 v_W = Vec3::Zero(), v_ach_W = Vec3::Zero(), p_W = Vec3::Zero(), n_W = Vec3::Zero();
      double dist = 0.0;
      if (G.part >= 0) {
        const Pose X_WF = X_WR * kin.frame_pose(q, parts_[G.part].frame);
        p_W = X_WF * G.p_F;
        n_W = X_WR.linear() * G.n_R;  // N of the last event (the commanded direction is g N)
        dist = (p_W - G.p_home_W).norm();
        G.max_distance = std::max(G.max_distance, dist);
      }
      if (G.mode == Mode::kActive) {
        const Vec3 v_R = speed_ * G.dir_R;
        v_W = X_WR.linear() * v_R;
        if (dist >= radius_ && v_W.dot(p_W - G.p_home_W) > 0) {
          if (G.mode != Mode::kStopped && !G.was_stopped) ++G.workspace_stops;
          hold(G, r, q);
          G.mode = Mode::kStopped;
          G.was_stopped = true;
          v_W.setZero();
        } else {
          robot::PointVelocityOptions o;
          o.damping_m = damping_;
          o.time_step_s = std::max(period_s_, ctx.world().time_step());
          const auto c = robot::point_velocity_command(kin, q, G.dofs, parts_[G.part].frame, G.p_F,
                                                       v_R, vmax_, o);
          for (int d : G.dofs) r.set_velocity_target(d, c.qdot[d]);
          v_ach_W = X_WR.linear() * c.v_RP;
          G.at_home = false;
          G.was_stopped = false;
          G.time_active += period_s_;
        }
      }
      if (G.mode == Mode::kHome) {
        const double s = min_jerk((t - G.t_home) / G.home_duration);
        for (int d : G.dofs) r.set_position_target(d, G.q_from[d] + (q_home_[d] - G.q_from[d]) * s);
        if (t - G.t_home >= G.home_duration) {
          G.mode = Mode::kIdle;
          G.at_home = true;
        }
      }
      // Ranges (paper Tables 6, 7).
      for (int d : G.dofs) {
        G.q_min[d] = std::min(G.q_min[d], q[d]);
        G.q_max[d] = std::max(G.q_max[d], q[d]);
      }
      for (size_t e = 0; e < G.end_effectors.size(); ++e) {
        const Vec3 p = kin.frame_pose(q, G.end_effectors[e]).translation();
        G.ee_min[e] = G.ee_min[e].cwiseMin(p);
        G.ee_max[e] = G.ee_max[e].cwiseMax(p);
      }

      msgs::ControllerState s;
      s.chain = G.name;
      s.behaviour = behaviour_;
      s.mode = mode_name(G.mode);
      s.active = G.mode == Mode::kActive;
      if (G.part >= 0) {
        s.part = parts_[G.part].name;
        s.frame = parts_[G.part].frame;
      }
      s.activation = G.activation;
      s.taxels = G.taxels;
      s.p_W = p_W;
      s.n_W = n_W;
      s.v_W = v_W;
      s.v_achieved_W = v_ach_W;
      s.distance_from_home_m = dist;
      rows_.push_back({t, s});
      state_.publish(std::move(s));
    }
  }

  void finish(plugin::FinishContext& ctx) override {
    std::ostringstream csv;
    csv.precision(9);
    csv << "t,chain,behaviour,mode,part,activation,taxels,px,py,pz,nx,ny,nz,vx,vy,vz,"
           "vax,vay,vaz,distance_from_home,commanded_speed,speed\n";
    for (const auto& row : rows_) {
      const auto& s = row.s;
      csv << row.t << ',' << s.chain << ',' << s.behaviour << ',' << s.mode << ',' << s.part << ','
          << s.activation << ',' << s.taxels;
      for (const Vec3* v : {&s.p_W, &s.n_W, &s.v_W, &s.v_achieved_W})
        csv << ',' << v->x() << ',' << v->y() << ',' << v->z();
      csv << ',' << s.distance_from_home_m << ',' << s.v_W.norm() << ',' << s.v_achieved_W.norm() << '\n';
    }
    const auto state_csv = ctx.output_dir() / (prefix_ + "_state.csv");
    core::write_file_atomic(state_csv, csv.str());
    runner::run_plot_script("plot_timeseries.py",
                            {state_csv.string(), (ctx.output_dir() / (prefix_ + "_speed.png")).string(),
                             "--x", "t", "--y", "commanded_speed", "--y", "speed", "--group", "chain",
                             "--title", "controller: speed of the controlled point", "--xlabel", "t (s)",
                             "--ylabel", "speed (m/s)"});
  }

  nlohmann::json summary() const override {
    nlohmann::json j;
    j["behaviour"] = behaviour_;
    j["behaviour_switches"] = behaviour_switches_;
    j["bad_commands"] = bad_commands_;
    double active = 0.0;
    int approaches = 0;
    for (const auto& G : groups_) {
      active += G.time_active;
      approaches += G.approaches;
      nlohmann::json g;
      g["parts"] = nlohmann::json::array();
      for (int p : G.parts) g["parts"].push_back(parts_[p].name);
      g["time_active_s"] = G.time_active;
      g["approaches_handled"] = G.approaches;
      g["events"] = G.events;
      g["workspace_stops"] = G.workspace_stops;
      g["home_returns"] = G.home_returns;
      g["max_distance_from_home_m"] = G.max_distance;
      nlohmann::json jr = nlohmann::json::object();
      for (int d : G.dofs) {
        if (G.q_min.size() == 0) break;
        jr[dof_names_at(d)] = {{"min_deg", G.q_min[d] * kRadToDeg}, {"max_deg", G.q_max[d] * kRadToDeg},
                               {"range_deg", (G.q_max[d] - G.q_min[d]) * kRadToDeg}};
      }
      g["joint_ranges"] = jr;
      nlohmann::json er = nlohmann::json::object();
      for (size_t e = 0; e < G.end_effectors.size() && e < G.ee_min.size(); ++e) {
        er[G.end_effectors[e]] = {{"min_m", {G.ee_min[e].x(), G.ee_min[e].y(), G.ee_min[e].z()}},
                                  {"max_m", {G.ee_max[e].x(), G.ee_max[e].y(), G.ee_max[e].z()}}};
      }
      g["end_effector_ranges_root"] = er;
      j["chains"][G.name] = g;
    }
    j["time_active_s"] = active;
    j["approaches_handled"] = approaches;
    nlohmann::json ev = nlohmann::json::object();
    for (const auto& p : parts_) ev[p.name] = {{"events", p.events}, {"frame_mismatches", p.mismatches}};
    j["parts"] = ev;
    return j;
  }

 private:
  enum class Mode { kIdle, kActive, kStopped, kHome };
  static const char* mode_name(Mode m) {
    switch (m) {
      case Mode::kActive: return "active";
      case Mode::kStopped: return "stopped";
      case Mode::kHome: return "home";
      default: return "idle";
    }
  }
  struct Part {
    std::string name;
    std::string frame;
    std::vector<int> dofs;
    int group = 0;
    bus::Subscription<msgs::TaxelActivations> sub;
    int events = 0;
    int mismatches = 0;
  };
  struct Group {
    std::string name;
    std::vector<int> parts;
    std::vector<int> dofs;
    std::vector<std::string> end_effectors;
    Mode mode = Mode::kIdle;
    bool at_home = true;
    bool was_stopped = false;  ///< stopped at the sphere since the last free move
    int part = -1;
    Vec3 p_F = Vec3::Zero(), n_F = Vec3::Zero(), n_R = Vec3::Zero(), dir_R = Vec3::Zero();
    Vec3 p_home_W = Vec3::Zero();
    double activation = 0.0;
    int taxels = 0;
    double t_event = -1e300;
    double t_home = 0.0, home_duration = 1.0;
    Eigen::VectorXd q_from;
    double time_active = 0.0;
    int approaches = 0, events = 0, workspace_stops = 0, home_returns = 0;
    double max_distance = 0.0;
    Eigen::VectorXd q_min, q_max;
    std::vector<Vec3> ee_min, ee_max;
  };
  struct Row {
    double t;
    msgs::ControllerState s;
  };

  bool matches(const msgs::TaxelActivations& m, const Part& part) const {
    if (!m.robot.empty() && m.robot != robot_) return false;
    if (m.frame.empty() || m.frame == part.frame) return true;
    return m.frame == robot_ + "/" + part.frame;
  }

  void hold(Group& G, robot::SimRobot& r, const Eigen::VectorXd& q) {
    for (int d : G.dofs) r.set_position_target(d, q[d]);
    G.mode = Mode::kIdle;
  }

  void start_home(Group& G, const Eigen::VectorXd& q, double t) {
    G.q_from = q;
    double T = home_time_s_;
    for (int d : G.dofs) {
      // Minimum-jerk peak speed is 1.875 |dq| / T: keep it under half the joint's limit.
      if (std::isfinite(vmax_[d])) T = std::max(T, 1.875 * std::abs(q_home_[d] - q[d]) / (0.5 * vmax_[d]));
    }
    G.home_duration = T;
    G.t_home = t;
    G.mode = Mode::kHome;
    ++G.home_returns;
  }

  std::string dof_names_at(int d) const { return dof_names_.at(d); }

  std::string robot_;
  std::string behaviour_;
  double threshold_ = 0.4, speed_ = 0.1, persistence_s_ = 0.3, idle_s_ = 1.0, radius_ = 0.2;
  double damping_ = 0.01, home_time_s_ = 0.9, period_s_ = 0.001;
  Eigen::VectorXd vmax_, q_home_;
  std::vector<Part> parts_;
  std::vector<Group> groups_;
  bus::Subscription<msgs::ControllerBehaviour> commands_;
  bus::Publisher<msgs::ControllerState> state_;
  std::string prefix_;
  int behaviour_switches_ = 0, bad_commands_ = 0;
  std::vector<std::string> dof_names_;
  std::vector<Row> rows_;
};

PERISKIN_PLUGIN(ControllerPlugin, "controller",
                "avoidance/reaching controller: moves the PPS-activated point along -N or +N")

}  // namespace periskin::plugins
