// Point velocity control: the joint velocities q' that move a point P fixed in a frame F of
// a robot with a desired velocity v_RP (in the root frame R), by damped least squares over
// a chosen set of dofs:
//   q' = J^T (J J^T + lambda^2 I)^-1 v_RP,   J = d p_RP / dq (3 x dofs)
// with joint-limit handling (a dof at, or within one time step of, a position limit that the
// solution drives further out is frozen and the rest re-solved) and joint-speed limits (the
// whole q' is scaled down uniformly so that |q'_i| <= qdot_max_i, keeping the direction).
//
// Units: m, m/s, rad, rad/s. Used by the avoidance/reaching controller (plugins/controller).
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "engine/core/frames.h"
#include "engine/robot/kinematics.h"
#include "engine/robot/robot_model.h"

namespace periskin::robot {

struct PointVelocityOptions {
  double damping_m = 0.01;         ///< DLS damping lambda (m per rad)
  double time_step_s = 0.001;      ///< look-ahead for the position limits (the control period)
  double limit_margin_rad = 0.01;  ///< stop this far inside a position limit
};

struct PointVelocityCommand {
  Eigen::VectorXd qdot;         ///< full dof vector (0 outside the chosen dofs), rad/s
  Vec3 v_RP = Vec3::Zero();     ///< the velocity J q' that q' gives the point (m/s, in R)
  double speed_scale = 1.0;     ///< < 1 when joint-speed limits scaled q' down
  int frozen_dofs = 0;          ///< dofs held at a position limit
};

/// q' for point P (p_FP in frame F) to move at v_RP. qdot_max: per dof (full vector; <= 0 or
/// inf = no limit). Throws core::InputError for an unknown frame or a dof out of range.
PointVelocityCommand point_velocity_command(const Kinematics& kin, const Eigen::VectorXd& q,
                                            const std::vector<int>& dofs,
                                            const std::string& frame, const Vec3& p_FP,
                                            const Vec3& v_RP, const Eigen::VectorXd& qdot_max,
                                            const PointVelocityOptions& options = {});

/// Per dof speed limits from the URDF `velocity` limits (inf where none is given).
Eigen::VectorXd joint_speed_limits(const RobotModel& model, const Kinematics& kin);

}  // namespace periskin::robot
