// gaze: keeps a tracked stimulus near the centre of both eye images by velocity control of
// the neck and the eyes (paper Tables 2-3, "gaze control"), so that head and eye
// configurations vary while the robot looks at it.
//
// Senses: the target of a vision tracker, <target_topic> (msgs::VisualMarkers from
//   marker_tracker or object_tracker): its Kalman-filtered position and velocity in the
//   robot root frame R (p_R_filtered, v_R), predicted to the current time; and the robot's
//   joint positions.
// Control (every call, PreStep): per eye frame F (left_frame, right_frame: optical frames,
//   +z forward, +x right, +y down, as robots/icub's eye links), the target's normalised image
//   error e_F = (x/z, y/z) of p_F; the 4-vector e = (e_left, e_right) with its Jacobian J
//   (4 x n, by finite differences of the kinematics) over the n controlled joints
//   (neck_joints, eye_joints). Weighted damped least squares with joint weights W (1 for
//   the eyes, neck_weight for the neck: the eyes move first):
//     q' = W J^T (J W J^T + damping^2 I)^-1 (-gain e - de/dt|target)
//        + (I - that J) (-centering_gain (q - q_home)) on the eye joints
//   (the second term returns the eyes toward their initial angles while the neck turns,
//   without moving the image: the neck follows the eyes). de/dt|target is the image motion
//   the target's own velocity causes (feedforward). Speeds are scaled down together to
//   max_eye_speed_rad_s / max_neck_speed_rad_s; joints at a limit do not move past it.
//   Without a target (none yet, or its last filtered state older than lost_timeout_s) the
//   joints hold still (velocity 0), so that a tracker can detect motion again.
// Frames: R root of `robot`; eye frames as above. The cameras follow the eye frames (the
//   camera plugin renders at the eye links' poses).
// Parameters:
//   robot                string        ("icub")
//   target_topic         string        ("vision/object_tracker/markers")
//   target               string        marker name; "" = the first                 ("")
//   neck_joints          string list   ([neck_pitch, neck_yaw])
//   eye_joints           string list   ([eyes_tilt, l_eye_pan_joint, r_eye_pan_joint])
//   left_frame, right_frame  string    ("l_eye", "r_eye")
//   gain_per_s           double 1/s    image-error convergence rate               (6)
//   neck_weight          double        joint weight of the neck vs the eyes (1)   (0.2)
//   centering_gain_per_s double 1/s    eyes back to their initial angles          (1.5)
//   damping              double        damped least squares (normalised image units) (0.01)
//   max_eye_speed_rad_s, max_neck_speed_rad_s  double rad/s                   (3, 1.5)
//   lost_timeout_s       double s      (0.3)
//   feedforward          bool          (true)
// Outputs: none on the bus (joint velocity targets); summary: updates, tracking_updates,
//   mean_error_rad / max_error_rad (angle between each eye's axis and the target, over the
//   tracking updates after the first second of tracking).
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "engine/bus/msgs/visual_markers.h"
#include "engine/core/error.h"
#include "engine/plugin/registry.h"
#include "engine/robot/sim_robot.h"

namespace periskin::plugins {

class GazePlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("robot", ParamType::kString, "robot whose head moves").def("icub");
    s.add("target_topic", ParamType::kString, "msgs::VisualMarkers of the tracker to look at")
        .def("vision/object_tracker/markers");
    s.add("target", ParamType::kString, "marker name (empty: the first)").def("");
    s.add("neck_joints", ParamType::kStringList, "neck joints").def(std::vector<std::string>{"neck_pitch", "neck_yaw"});
    s.add("eye_joints", ParamType::kStringList, "eye joints")
        .def(std::vector<std::string>{"eyes_tilt", "l_eye_pan_joint", "r_eye_pan_joint"});
    s.add("left_frame", ParamType::kString, "left eye optical frame").def("l_eye");
    s.add("right_frame", ParamType::kString, "right eye optical frame").def("r_eye");
    s.add("gain_per_s", ParamType::kDouble, "image-error convergence rate").unit("1/s").range(0, 1000).def(6.0);
    s.add("neck_weight", ParamType::kDouble, "joint weight of the neck (eyes: 1)").range(1e-6, 1e6).def(0.2);
    s.add("centering_gain_per_s", ParamType::kDouble, "eyes back to their initial angles").unit("1/s")
        .range(0, 1000).def(1.5);
    s.add("damping", ParamType::kDouble, "damped least squares factor").range(0, 10).def(0.01);
    s.add("max_eye_speed_rad_s", ParamType::kDouble, "eye speed limit").unit("rad/s").range(1e-6, 100).def(3.0);
    s.add("max_neck_speed_rad_s", ParamType::kDouble, "neck speed limit").unit("rad/s").range(1e-6, 100).def(1.5);
    s.add("lost_timeout_s", ParamType::kDouble, "a target older than this is lost").unit("s").range(0, 100).def(0.3);
    s.add("feedforward", ParamType::kBool, "compensate the target's own motion").def(true);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& P = ctx.params();
    robot_ = &ctx.robot_param("robot");
    const robot::Kinematics& kin = robot_->kinematics();
    auto add = [&](const std::string& param, double weight, double max_speed, bool eye) {
      for (const auto& name : P.get_strings(param)) {
        const auto& dofs = kin.dof_names();
        if (std::find(dofs.begin(), dofs.end(), name) == dofs.end()) {
          P.fail(param, "joint names of robot '" + robot_->name() + "' ('" + name + "' is not one)");
        }
        const int d = kin.dof_index(name);
        if (robot_->is_locked(d)) P.fail(param, "movable joints ('" + name + "' is locked)");
        joints_.push_back({d, weight, max_speed, eye});
      }
    };
    add("neck_joints", P.get_double("neck_weight"), P.get_double("max_neck_speed_rad_s"), false);
    add("eye_joints", 1.0, P.get_double("max_eye_speed_rad_s"), true);
    if (joints_.empty()) P.fail("eye_joints", "at least one joint to move");
    frames_[0] = P.get_string("left_frame");
    frames_[1] = P.get_string("right_frame");
    for (const auto& f : frames_) {
      if (!kin.has_frame(f)) P.fail(f == frames_[0] ? "left_frame" : "right_frame", "a frame of robot '" + robot_->name() + "'");
    }
    target_ = P.get_string("target");
    gain_ = P.get_double("gain_per_s");
    centering_ = P.get_double("centering_gain_per_s");
    damping_ = P.get_double("damping");
    lost_timeout_ = P.get_double("lost_timeout_s");
    feedforward_ = P.get_bool("feedforward");
    sub_ = ctx.bus().subscribe<msgs::VisualMarkers>(P.get_string("target_topic"), 16);
  }

  void reset(plugin::ResetContext&) override {
    q_home_ = robot_->joint_positions();
  }

  void pre_step(plugin::PreStepContext& ctx) override {
    for (const auto& e : sub_.take()) {
      for (const auto& m : e->markers) {
        if (!target_.empty() && m.name != target_) continue;
        if (m.filtered) {
          have_ = true;
          p_R_ = m.p_R_filtered;
          v_R_ = m.v_R;
          t_target_ = e->t;
        } else {
          have_ = false;
        }
        break;
      }
    }
    ++updates_;
    const int n = static_cast<int>(joints_.size());
    if (!have_ || ctx.t() - t_target_ > lost_timeout_) {
      for (const auto& j : joints_) robot_->set_velocity_target(j.dof, 0.0);
      tracking_since_ = -1;
      return;
    }
    const Vec3 p = p_R_ + (ctx.t() - t_target_) * v_R_;
    const Eigen::VectorXd q = robot_->joint_positions();
    Eigen::Vector4d e;
    if (!errors(q, p, e)) {
      for (const auto& j : joints_) robot_->set_velocity_target(j.dof, 0.0);
      return;
    }
    // Jacobian of the image errors over the controlled joints, and the target's own image motion.
    constexpr double kDq = 1e-6, kDt = 1e-3;
    Eigen::MatrixXd J(4, n);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd qi = q;
      qi[joints_[i].dof] += kDq;
      Eigen::Vector4d ei;
      errors(qi, p, ei);
      J.col(i) = (ei - e) / kDq;
    }
    Eigen::Vector4d e_ff = Eigen::Vector4d::Zero();
    if (feedforward_) {
      Eigen::Vector4d e2;
      if (errors(q, p + kDt * v_R_, e2)) e_ff = (e2 - e) / kDt;
    }
    Eigen::VectorXd w(n);
    for (int i = 0; i < n; ++i) w[i] = joints_[i].weight;
    const Eigen::MatrixXd WJt = w.asDiagonal() * J.transpose();
    const Eigen::Matrix4d A = J * WJt + damping_ * damping_ * Eigen::Matrix4d::Identity();
    const Eigen::MatrixXd Jpinv = WJt * A.ldlt().solve(Eigen::Matrix4d::Identity());
    Eigen::VectorXd qdot = Jpinv * (-gain_ * e - e_ff);
    Eigen::VectorXd centre = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) {
      if (joints_[i].eye) centre[i] = -centering_ * (q[joints_[i].dof] - q_home_[joints_[i].dof]);
    }
    qdot += (Eigen::MatrixXd::Identity(n, n) - Jpinv * J) * centre;
    double scale = 1.0;
    for (int i = 0; i < n; ++i) scale = std::max(scale, std::abs(qdot[i]) / joints_[i].max_speed);
    qdot /= scale;
    const Eigen::VectorXd lo = robot_->kinematics().dof_lower(), hi = robot_->kinematics().dof_upper();
    for (int i = 0; i < n; ++i) {
      const int d = joints_[i].dof;
      if ((q[d] <= lo[d] && qdot[i] < 0) || (q[d] >= hi[d] && qdot[i] > 0)) qdot[i] = 0;
      robot_->set_velocity_target(d, qdot[i]);
    }
    // Statistics (angles between the optical axes and the target).
    if (tracking_since_ < 0) tracking_since_ = ctx.t();
    ++tracking_updates_;
    if (ctx.t() - tracking_since_ >= 1.0) {
      for (int k = 0; k < 2; ++k) {
        const double a = std::atan(std::hypot(e[2 * k], e[2 * k + 1]));
        sum_error_ += a;
        max_error_ = std::max(max_error_, a);
        ++error_samples_;
      }
    }
  }

  nlohmann::json summary() const override {
    return {{"updates", updates_},
            {"tracking_updates", tracking_updates_},
            {"mean_error_rad", error_samples_ ? sum_error_ / error_samples_ : 0.0},
            {"max_error_rad", max_error_}};
  }

 private:
  struct Joint {
    int dof;
    double weight, max_speed;
    bool eye;
  };

  // Normalised image errors (x/z, y/z) of p_R in both eye frames at q; false when the target
  // is behind or too close to an eye.
  bool errors(const Eigen::VectorXd& q, const Vec3& p_R, Eigen::Vector4d& e) const {
    for (int k = 0; k < 2; ++k) {
      const Vec3 p_F = robot_->kinematics().frame_pose(q, frames_[k]).inverse() * p_R;
      if (p_F.z() < 0.02) return false;
      e[2 * k] = p_F.x() / p_F.z();
      e[2 * k + 1] = p_F.y() / p_F.z();
    }
    return true;
  }

  robot::SimRobot* robot_ = nullptr;
  std::vector<Joint> joints_;
  std::string frames_[2];
  std::string target_;
  double gain_ = 6, centering_ = 1.5, damping_ = 0.01, lost_timeout_ = 0.3;
  bool feedforward_ = true;
  bus::Subscription<msgs::VisualMarkers> sub_;
  Eigen::VectorXd q_home_;
  bool have_ = false;
  Vec3 p_R_ = Vec3::Zero(), v_R_ = Vec3::Zero();
  double t_target_ = 0;
  double tracking_since_ = -1;
  std::int64_t updates_ = 0, tracking_updates_ = 0, error_samples_ = 0;
  double sum_error_ = 0, max_error_ = 0;
};

PERISKIN_PLUGIN(GazePlugin, "gaze", "keeps a tracked target at the centre of both eye images (neck and eye velocity control)")

}  // namespace periskin::plugins
