// double_touch: the robot touches chosen taxels of one forearm with the index fingertip of
// its other hand (Roncone et al. 2016, tactile-motor learning, Table 1: "bare" double-touch).
// The touching fingertip is the stimulus; it is sensed through the kinematics.
//
// Does: at configure time, for every chosen taxel (a point p_F and outward normal n_F in a
// frame F of the touched forearm), solves inverse kinematics over both arms
// (engine/robot/ik_solver.h) for a touch posture — fingertip on the taxel point, pushed
// `press_depth` into the surface, finger axis along -n — near the home posture, and for the
// approach path: the touching fingertip on the taxel's normal line from `approach_distance`
// above the taxel down to the touch point, the touched arm held at its touch posture (or, where
// the touching arm alone cannot follow the line within its limits, moving little). An
// unreachable taxel is a configuration error naming it and the solver's reason.
// At run time, trial after trial (taxels in order or drawn at random): both arms move from
// home to the pre-touch posture (minimum-jerk, `move_time_s`), the fingertip descends along
// the normal at `approach_speed`, holds `hold_s`, retreats the same way, the arms return
// home, pause.
// Senses (records): the distance between the fingertip and the moving taxel point, the touch
// (fingertip at or below the taxel's tangent plane, within success_distance of the taxel),
// and physics contacts between the finger link and the touched link (only with the robot's
// self-collision on; robots in world files have none, so `contact` stays false there).
//
// Frames: taxels in F (e.g. l_forearm_dh_frame); the finger's tip frame T (e.g.
// r_hand_index_tip, +x out of the finger); published states in W.
// Phase: PreStep (joint position targets of the dofs), PostStep (records, fingertip state).
// Parameters:
//   robot              string       robot name                                  ("icub")
//   taxel_frame        string       frame F of the taxels            ("l_forearm_dh_frame")
//   positions          double list  taxel points in F, 3 per taxel (m)         (required)
//   normals            double list  outward normals in F, 3 per taxel, or one for all
//                                                                               (required)
//   finger_frame       string       the touching fingertip frame      ("r_hand_index_tip")
//   finger_axis        vec3         out of the fingertip, in the finger frame    ([1, 0, 0])
//   finger_radius      double m     radius of the fingertip pad (stimulus sphere) (0.008)
//   dofs               string list  joints the IK may move: "arm" (both arms' 7 joints),
//                                   "torso", or joint names                    (["arm"])
//   trials             int          trials                               [1, 100000] (20)
//   order              string       sequential | random                        ("random")
//   approach_distance  double m     start of the approach above the taxel         (0.05)
//   approach_speed     double m/s   fingertip speed along the normal              (0.05)
//   press_depth        double m     touch target below the surface               (0.002)
//   move_time_s        double s     home <-> pre-touch duration                    (1.5)
//   hold_s             double s     at the touch posture                           (0.3)
//   pause_s            double s     at home between trials                         (0.2)
//   axis_tolerance_deg double deg   finger axis within this angle of -n              (10)
//   success_distance   double m     a trial succeeds when the fingertip comes this close
//                                   to the taxel point                            (0.01)
// Topics out: stimulus/events (msgs::ObjectEvent with object "<robot>/<finger link>":
//   "trial_start", "approach", "touch", "contact", "retreat", "return", "pause", "trial_end";
//   p_W the fingertip);
//   stimulus/<instance>/sources (msgs::StimulusSources, every PostStep: the fingertip pad
//   as a sphere of finger_radius, with its velocity) — for the skin / PPS learner to sense.
// Records (summary.json `trials`, <out>/<instance>_trials.csv): taxel, min_distance_m
//   (fingertip to taxel point), touched, contact (physics), success (min_distance_m <=
//   success_distance).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/robot/dof_groups.h"
#include "engine/bus/msgs/object_event.h"
#include "engine/bus/msgs/stimulus_sources.h"
#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/plugin/registry.h"
#include "engine/robot/ik_solver.h"
#include "engine/robot/sim_robot.h"

namespace periskin::plugins {
namespace {

constexpr double kPi = 3.14159265358979323846;

double min_jerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

constexpr int kPathPoints = 11;  // approach path samples, touch (0) to pre-touch (10)

}  // namespace

class DoubleTouchStimulus : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("robot", ParamType::kString, "robot name").def(std::string("icub"));
    s.add("taxel_frame", ParamType::kString, "frame F of the taxels").def(std::string("l_forearm_dh_frame"));
    s.add("positions", ParamType::kDoubleList, "taxel points in F, 3 per taxel").unit("m").range(-1, 1);
    s.add("normals", ParamType::kDoubleList, "outward normals in F, 3 per taxel or one for all").range(-1e3, 1e3);
    s.add("finger_frame", ParamType::kString, "the touching fingertip frame").def(std::string("r_hand_index_tip"));
    s.add("finger_axis", ParamType::kVec3, "out of the fingertip, in the finger frame")
        .range(-1e3, 1e3).def_node(YAML::Load("[1, 0, 0]"));
    s.add("finger_radius", ParamType::kDouble, "fingertip pad radius").unit("m").range(0, 0.1).def(0.008);
    s.add("dofs", ParamType::kStringList, "joints the IK may move: arm, torso or joint names")
        .def_node(YAML::Load("[arm]"));
    s.add("trials", ParamType::kInt, "trials").range(1, 100000).def(20);
    s.add("order", ParamType::kString, "sequential or random").choices({"sequential", "random"})
        .def(std::string("random"));
    s.add("approach_distance", ParamType::kDouble, "start of the approach above the taxel")
        .unit("m").range(0.005, 0.5).def(0.05);
    s.add("approach_speed", ParamType::kDouble, "fingertip speed along the normal")
        .unit("m/s").range(1e-3, 2).def(0.05);
    s.add("press_depth", ParamType::kDouble, "touch target below the surface").unit("m").range(0, 0.02).def(0.002);
    s.add("move_time_s", ParamType::kDouble, "home <-> pre-touch duration").unit("s").range(0.05, 100).def(1.5);
    s.add("hold_s", ParamType::kDouble, "at the touch posture").unit("s").range(0, 100).def(0.3);
    s.add("pause_s", ParamType::kDouble, "at home between trials").unit("s").range(0, 100).def(0.2);
    s.add("axis_tolerance_deg", ParamType::kDouble, "finger axis within this angle of -n")
        .unit("deg").range(0.1, 90).def(10.0);
    s.add("success_distance", ParamType::kDouble, "success: fingertip this close to the taxel point")
        .unit("m").range(0, 1).def(0.01);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& P = ctx.params();
    const robot::SimRobot& r = ctx.robot_param("robot");
    robot_ = r.name();
    const robot::Kinematics& kin = r.kinematics();
    taxel_frame_ = P.get_string("taxel_frame");
    if (!kin.has_frame(taxel_frame_)) P.fail("taxel_frame", "a frame of robot '" + robot_ + "'");
    finger_frame_ = P.get_string("finger_frame");
    if (!kin.has_frame(finger_frame_)) P.fail("finger_frame", "a frame of robot '" + robot_ + "'");
    finger_axis_ = P.get_vec3("finger_axis");
    if (finger_axis_.norm() < 1e-9) P.fail("finger_axis", "a nonzero direction");
    finger_axis_.normalize();
    finger_radius_ = P.get_double("finger_radius");
    const auto pos = P.get_doubles("positions");
    const auto nor = P.get_doubles("normals");
    if (pos.empty() || pos.size() % 3 != 0) P.fail("positions", "3 numbers per taxel (x, y, z in m)");
    const size_t n_taxels = pos.size() / 3;
    if (nor.size() != 3 && nor.size() != pos.size()) P.fail("normals", "3 numbers per taxel, or 3 for all");
    for (size_t i = 0; i < n_taxels; ++i) {
      Taxel t;
      t.p_F = Vec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
      const size_t k = nor.size() == 3 ? 0 : 3 * i;
      t.n_F = Vec3(nor[k], nor[k + 1], nor[k + 2]);
      if (t.n_F.norm() < 1e-9) P.fail("normals", "nonzero normals");
      t.n_F.normalize();
      taxels_.push_back(t);
    }
    trials_ = static_cast<int>(P.get_int("trials"));
    random_order_ = P.get_string("order") == "random";
    approach_distance_ = P.get_double("approach_distance");
    approach_speed_ = P.get_double("approach_speed");
    press_depth_ = P.get_double("press_depth");
    move_time_ = P.get_double("move_time_s");
    hold_ = P.get_double("hold_s");
    pause_ = P.get_double("pause_s");
    success_distance_ = P.get_double("success_distance");
    const double axis_tol = P.get_double("axis_tolerance_deg") * kPi / 180.0;

    // Dofs.
    for (const auto& d : P.get_strings("dofs")) {
      const std::vector<std::string> joints = robot::dof_group_joints(d);
      for (const auto& j : joints) {
        int idx = -1;
        try {
          idx = kin.dof_index(j);
        } catch (const core::InputError&) {
          if (d == j) P.fail("dofs", "arm, torso or joint names of robot '" + robot_ + "' (" + j + " is none)");
          continue;
        }
        if (!r.is_locked(idx) && std::find(dofs_.begin(), dofs_.end(), idx) == dofs_.end()) dofs_.push_back(idx);
      }
    }
    // The touching chain: the dofs that move the fingertip and not the taxel frame.
    q_home_ = r.joint_positions();
    const Eigen::MatrixXd J_finger = kin.frame_jacobian(q_home_, finger_frame_);
    const Eigen::MatrixXd J_taxel = kin.frame_jacobian(q_home_, taxel_frame_);
    for (int d : dofs_) {
      if (J_finger.col(d).norm() > 1e-9 && J_taxel.col(d).norm() < 1e-9) finger_dofs_.push_back(d);
    }
    if (finger_dofs_.empty()) P.fail("dofs", "joints that move " + finger_frame_ + " but not " + taxel_frame_);

    // IK: touch posture and approach path per taxel.
    robot::IkSolver solver(kin);
    for (size_t i = 0; i < taxels_.size(); ++i) {
      Taxel& t = taxels_[i];
      robot::IkProblem p;
      p.dofs = dofs_;
      p.points.push_back({finger_frame_, Vec3::Zero(), taxel_frame_, t.p_F - press_depth_ * t.n_F});
      robot::IkAxisTask axis;
      axis.frame_a = finger_frame_;
      axis.a_A = finger_axis_;
      axis.frame_b = taxel_frame_;
      axis.d_B = -t.n_F;
      axis.tolerance_rad = axis_tol;
      p.axes.push_back(axis);
      p.q_rest = q_home_;
      p.posture_weight = 0.1;
      robot::IkOptions o;
      o.seed = 1000 + i;
      const robot::IkResult res = solver.solve(p, q_home_, o);
      if (!res.success) {
        std::ostringstream m;
        m << "reachable taxels (taxel " << i << " at [" << t.p_F.transpose() << "] in " << taxel_frame_
          << ": " << res.reason << ")";
        P.fail("positions", m.str());
      }
      t.ik_error_m = res.position_error_m;
      // Approach path: touched arm fixed, fingertip on the normal line.
      t.path.assign(kPathPoints, res.q);
      robot::IkProblem pa;
      pa.dofs = finger_dofs_;
      pa.axes = p.axes;
      Eigen::VectorXd q = res.q;
      for (int k = 1; k < kPathPoints; ++k) {
        const double h = -press_depth_ + (approach_distance_ + press_depth_) * k / (kPathPoints - 1);
        pa.points = {{finger_frame_, Vec3::Zero(), taxel_frame_, t.p_F + h * t.n_F}};
        robot::IkOptions oa;
        oa.restarts = 0;
        robot::IkResult ra = solver.solve(pa, q, oa);
        if (!ra.success) {
          // The touching arm alone is stuck at its limits: let both arms move (the fingertip
          // still follows the taxel's normal line in F), staying close to the previous sample.
          robot::IkProblem pb = pa;
          pb.dofs = dofs_;
          pb.q_rest = q;
          pb.posture_weight = 0.1;
          ra = solver.solve(pb, q, oa);
        }
        if (!ra.success) {
          std::ostringstream m;
          m << "taxels that can be approached along their normal (taxel " << i << ", "
            << h << " m above it: " << ra.reason << ")";
          P.fail("positions", m.str());
        }
        q = ra.q;
        t.path[k] = q;
      }
    }
    // Bodies for contact records.
    finger_body_ = body_of(ctx.world(), r, finger_frame_);
    taxel_body_ = body_of(ctx.world(), r, taxel_frame_);
    finger_body_name_ = robot_ + "/" + r.model().links[kin.frame_body(finger_frame_)].name;
    rng_ = std::make_unique<core::RngStream>(ctx.rng());
    events_ = ctx.bus().advertise<msgs::ObjectEvent>("stimulus/events");
    sources_ = ctx.bus().advertise<msgs::StimulusSources>("stimulus/" + ctx.instance_name() + "/sources");
    prefix_ = ctx.instance_name();
    approach_time_ = (approach_distance_ + press_depth_) / approach_speed_;
  }

  void reset(plugin::ResetContext& ctx) override {
    q_home_ = ctx.world().robot(robot_).joint_positions();
    trial_t0_ = 0.0;
  }

  void pre_step(plugin::PreStepContext& ctx) override {
    robot::SimRobot& r = ctx.world().robot(robot_);
    const double t = ctx.t();
    if (!in_trial_) {
      if (static_cast<int>(records_.size()) >= trials_ || t + 1e-9 < trial_t0_) return;
      Trial tr;
      tr.taxel = random_order_ ? static_cast<int>(rng_->below(taxels_.size()))
                               : static_cast<int>(records_.size() % taxels_.size());
      tr.t_start = t;
      records_.push_back(tr);
      in_trial_ = true;
      stage_ = -1;
      trial_t0_ = t;
    }
    Trial& tr = records_.back();
    const Taxel& tx = taxels_[tr.taxel];
    const double tau = t - trial_t0_;
    // Stages: 0 home->pre, 1 descend, 2 hold, 3 ascend, 4 pre->home, 5 pause.
    const double T[6] = {move_time_, approach_time_, hold_, approach_time_, move_time_, pause_};
    double t0 = 0.0;
    int stage = 0;
    while (stage < 6 && tau >= t0 + T[stage]) t0 += T[stage++];
    if (stage != stage_) {
      static const char* names[6] = {"trial_start", "approach", "hold", "retreat", "return", "pause"};
      if (stage < 6 && stage != 2) {
        events_.publish({finger_body_name_, names[stage], fingertip_W(ctx.world())});
      }
      stage_ = stage;
    }
    if (stage >= 6) {
      events_.publish({finger_body_name_, "trial_end", fingertip_W(ctx.world())});
      in_trial_ = false;
      tr.completed = true;
      trial_t0_ = t;
      return;
    }
    const double s = (tau - t0) / std::max(T[stage], 1e-9);
    Eigen::VectorXd q;
    switch (stage) {
      case 0: q = q_home_ + (tx.path.back() - q_home_) * min_jerk(s); break;
      case 1: q = path_at(tx, 1.0 - s); break;
      case 2: q = tx.path.front(); break;
      case 3: q = path_at(tx, s); break;
      case 4: q = tx.path.back() + (q_home_ - tx.path.back()) * min_jerk(s); break;
      default: q = q_home_; break;
    }
    for (int d : dofs_) r.set_position_target(d, q[d]);
  }

  void post_step(plugin::PostStepContext& ctx) override {
    const auto& w = ctx.world();
    const Pose X_WT = w.frame_pose(robot_, finger_frame_);
    const Vec3 center_T = -finger_radius_ * finger_axis_;
    msgs::StimulusSources src;
    msgs::StimulusSource s;
    s.name = prefix_ + "/fingertip";
    s.body = finger_body_name_;
    s.robot = robot_;
    s.frame = finger_frame_;
    s.p_FS = center_T;
    s.p_W = X_WT * center_T;
    s.v_W = w.point_velocity(robot_, finger_frame_, center_T);
    s.radius_m = finger_radius_;
    src.sources.push_back(s);
    sources_.publish(std::move(src));
    if (!in_trial_ || records_.empty()) return;
    Trial& tr = records_.back();
    const Vec3 tip = X_WT.translation();
    const Vec3 p_taxel = w.frame_pose(robot_, taxel_frame_) * taxels_[tr.taxel].p_F;
    tr.min_distance = std::min(tr.min_distance, (tip - p_taxel).norm());
    // Kinematic touch: the fingertip at or below the taxel's tangent plane, near the taxel.
    const Vec3 n_W = w.frame_pose(robot_, taxel_frame_).linear() * taxels_[tr.taxel].n_F;
    const double height = (tip - p_taxel).dot(n_W);
    const double lateral = ((tip - p_taxel) - height * n_W).norm();
    if (height <= 5e-4 && lateral <= success_distance_) {
      if (!tr.touched) events_.publish({finger_body_name_, "touch", tip});
      tr.touched = true;
    }
    for (const auto& cp : w.contacts()) {
      if ((cp.a == finger_body_ && cp.b == taxel_body_) || (cp.b == finger_body_ && cp.a == taxel_body_)) {
        if (!tr.contact) events_.publish({finger_body_name_, "contact", tip});
        tr.contact = true;
      }
    }
  }

  void finish(plugin::FinishContext& ctx) override {
    std::ostringstream csv;
    csv.precision(10);
    csv << "trial,taxel,t_start,min_distance_m,touched,contact,success,completed\n";
    for (size_t i = 0; i < records_.size(); ++i) {
      const auto& r = records_[i];
      csv << i << ',' << r.taxel << ',' << r.t_start << ',' << r.min_distance << ','
          << (r.touched ? 1 : 0) << ',' << (r.contact ? 1 : 0)
          << ',' << (success(r) ? 1 : 0) << ',' << (r.completed ? 1 : 0) << '\n';
    }
    core::write_file_atomic(ctx.output_dir() / (prefix_ + "_trials.csv"), csv.str());
  }

  nlohmann::json summary() const override {
    nlohmann::json list = nlohmann::json::array();
    int ok = 0, contacts = 0, touches = 0;
    double worst = 0.0;
    for (const auto& r : records_) {
      ok += success(r) ? 1 : 0;
      contacts += r.contact ? 1 : 0;
      touches += r.touched ? 1 : 0;
      if (r.completed) worst = std::max(worst, r.min_distance);
      list.push_back({{"taxel", r.taxel}, {"min_distance_m", r.min_distance}, {"touched", r.touched},
                      {"contact", r.contact}, {"success", success(r)}, {"completed", r.completed}, {"t_start", r.t_start}});
    }
    nlohmann::json ik = nlohmann::json::array();
    for (const auto& t : taxels_) ik.push_back(t.ik_error_m);
    return {{"trials", list},          {"count", records_.size()},  {"successes", ok},
            {"touches", touches},      {"contacts", contacts},    {"max_min_distance_m", worst}, {"ik_error_m", ik},
            {"trial_duration_s", 2 * move_time_ + 2 * approach_time_ + hold_ + pause_}};
  }

 private:
  struct Taxel {
    Vec3 p_F = Vec3::Zero(), n_F = Vec3::UnitZ();
    std::vector<Eigen::VectorXd> path;  ///< touch (0) .. pre-touch (kPathPoints - 1)
    double ik_error_m = 0.0;
  };
  struct Trial {
    int taxel = 0;
    double t_start = 0.0;
    double min_distance = 1e300;
    bool contact = false, touched = false, completed = false;
  };

  bool success(const Trial& r) const { return r.min_distance <= success_distance_; }

  /// Along the approach path: f = 0 at the touch posture, 1 at the pre-touch posture.
  static Eigen::VectorXd path_at(const Taxel& t, double f) {
    const double x = std::clamp(f, 0.0, 1.0) * (kPathPoints - 1);
    const int i = std::min(static_cast<int>(x), kPathPoints - 2);
    return t.path[i] + (t.path[i + 1] - t.path[i]) * (x - i);
  }

  Vec3 fingertip_W(const world::PhysicsWorld& w) const {
    return w.frame_pose(robot_, finger_frame_).translation();
  }

  world::BodyId body_of(const world::PhysicsWorld& w, const robot::SimRobot& r,
                        const std::string& frame) const {
    const auto id = w.find(robot_ + "/" + r.model().links[r.kinematics().frame_body(frame)].name);
    return id ? *id : -1;
  }

  std::string robot_, taxel_frame_, finger_frame_, finger_body_name_, prefix_;
  Vec3 finger_axis_ = Vec3::UnitX();
  double finger_radius_ = 0.008;
  std::vector<Taxel> taxels_;
  std::vector<int> dofs_, finger_dofs_;
  int trials_ = 20;
  bool random_order_ = true;
  double approach_distance_ = 0.05, approach_speed_ = 0.05, press_depth_ = 0.002;
  double move_time_ = 1.5, hold_ = 0.3, pause_ = 0.2, success_distance_ = 0.01, approach_time_ = 1.0;
  Eigen::VectorXd q_home_;
  world::BodyId finger_body_ = -1, taxel_body_ = -1;
  std::unique_ptr<core::RngStream> rng_;
  bus::Publisher<msgs::ObjectEvent> events_;
  bus::Publisher<msgs::StimulusSources> sources_;
  std::vector<Trial> records_;
  bool in_trial_ = false;
  int stage_ = -1;
  double trial_t0_ = 0.0;
};

PERISKIN_PLUGIN(DoubleTouchStimulus, "double_touch",
                "the robot touches taxels of one forearm with the other index fingertip (IK over both arms)")

}  // namespace periskin::plugins
