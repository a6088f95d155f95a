#include "engine/robot/point_velocity_control.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "engine/core/error.h"

namespace periskin::robot {

PointVelocityCommand point_velocity_command(const Kinematics& kin, const Eigen::VectorXd& q,
                                            const std::vector<int>& dofs,
                                            const std::string& frame, const Vec3& p_FP,
                                            const Vec3& v_RP, const Eigen::VectorXd& qdot_max,
                                            const PointVelocityOptions& o) {
  const int n = kin.num_dofs();
  if (!kin.has_frame(frame)) throw core::InputError("point velocity: unknown frame '" + frame + "'");
  if (qdot_max.size() != n) throw core::InputError("point velocity: qdot_max needs one value per dof");
  for (int d : dofs) {
    if (d < 0 || d >= n) throw core::InputError("point velocity: dof index out of range");
  }
  const Eigen::MatrixXd J_full = kin.point_jacobian(q, frame, p_FP);
  const int m = static_cast<int>(dofs.size());
  Eigen::MatrixXd J(3, m);
  for (int j = 0; j < m; ++j) J.col(j) = J_full.col(dofs[j]);
  const Eigen::VectorXd lo = kin.dof_lower(), hi = kin.dof_upper();

  std::vector<bool> frozen(m, false);
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(m);
  for (int pass = 0; pass <= m; ++pass) {
    Eigen::MatrixXd Jf = J;
    for (int j = 0; j < m; ++j) if (frozen[j]) Jf.col(j).setZero();
    Eigen::Matrix3d A = Jf * Jf.transpose();
    A.diagonal().array() += o.damping_m * o.damping_m;
    qd = Jf.transpose() * A.ldlt().solve(v_RP);
    bool changed = false;
    for (int j = 0; j < m; ++j) {
      if (frozen[j]) continue;
      const int d = dofs[j];
      const double next = q[d] + qd[j] * o.time_step_s;
      if ((qd[j] > 0 && next > hi[d] - o.limit_margin_rad) ||
          (qd[j] < 0 && next < lo[d] + o.limit_margin_rad)) {
        frozen[j] = true;
        changed = true;
      }
    }
    if (!changed) break;
  }
  PointVelocityCommand c;
  for (int j = 0; j < m; ++j) {
    if (frozen[j]) {
      qd[j] = 0;
      ++c.frozen_dofs;
    }
  }
  double scale = 1.0;
  for (int j = 0; j < m; ++j) {
    const double lim = qdot_max[dofs[j]];
    if (lim > 0 && std::isfinite(lim) && std::abs(qd[j]) > lim) scale = std::min(scale, lim / std::abs(qd[j]));
  }
  qd *= scale;
  c.speed_scale = scale;
  c.qdot = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < m; ++j) c.qdot[dofs[j]] = qd[j];
  c.v_RP = J * qd;
  return c;
}

Eigen::VectorXd joint_speed_limits(const RobotModel& model, const Kinematics& kin) {
  Eigen::VectorXd v(kin.num_dofs());
  for (int i = 0; i < kin.num_dofs(); ++i) {
    const double lim = model.joints[kin.dof_joint(i)].limits.velocity;
    v[i] = lim > 0 ? lim : std::numeric_limits<double>::infinity();
  }
  return v;
}

}  // namespace periskin::robot
