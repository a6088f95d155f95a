// IkSolver: inverse kinematics of a RobotModel by damped least squares with an adaptive
// (Levenberg-Marquardt) damping, over a chosen set of dofs, within the joint limits.
//
// Objectives, all expressed in the robot's root frame R:
//   - point tasks: a point P fixed in frame A (p_AP) is to coincide with a point Q fixed in
//     frame B (p_BQ). B may be the root frame (a fixed target) or any moving frame of the
//     same robot (a relative task, e.g. a fingertip on a taxel of the other arm);
//   - axis tasks: a unit direction a fixed in frame A (a_A) is to point along a unit
//     direction d fixed in frame B (d_B), e.g. the finger along minus a taxel normal.
// Cost: sum of w_p^2 |p_RQ - p_RP|^2 + (w_a L max(0, angle(a, d) - tol / 2))^2: an axis task
// has a dead band of half its tolerance, so that point tasks are met exactly, and its residual
// is in metres through its `length_m` L. Steps are clamped to the limits; dofs at a limit that the step
// pushes further out are frozen and the step recomputed (active set). When the residual
// does not fall under the tolerance, the solver restarts from seeded random configurations
// within the limits and reports the best result with the reason it failed. The posture term
// acts in the null space of the tasks (it never trades task accuracy); when it stalls the last
// millimetres, the tasks alone are polished from where it stopped.
//
// Units: m, rad. Frames: any body or merged frame of the model; "" means the root frame.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/frames.h"
#include "engine/robot/kinematics.h"

namespace periskin::robot {

/// P (fixed in A at p_AP) coincides with Q (fixed in B at p_BQ).
struct IkPointTask {
  std::string frame_a;
  Vec3 p_AP = Vec3::Zero();
  std::string frame_b;  ///< "" = root frame
  Vec3 p_BQ = Vec3::Zero();
  double weight = 1.0;
};

/// Unit direction a_A (fixed in A) points along unit direction d_B (fixed in B).
struct IkAxisTask {
  std::string frame_a;
  Vec3 a_A = Vec3::UnitZ();
  std::string frame_b;  ///< "" = root frame
  Vec3 d_B = Vec3::UnitZ();
  double weight = 1.0;
  /// Converts the direction error to metres: an error of 1 rad counts like `length_m`.
  double length_m = 0.05;
  /// Largest acceptable angle between a and d (rad).
  double tolerance_rad = 5.0 * 3.14159265358979323846 / 180.0;
};

struct IkProblem {
  std::vector<int> dofs;  ///< dof indices that may move (others stay at q_start)
  std::vector<IkPointTask> points;
  std::vector<IkAxisTask> axes;
  /// Optional preferred posture (full dof vector, empty = none) and its weight (m/rad).
  Eigen::VectorXd q_rest;
  double posture_weight = 0.0;
};

struct IkOptions {
  int max_iterations = 300;        ///< per start
  int restarts = 20;               ///< extra starts from random configurations
  uint64_t seed = 1;               ///< restarts' random configurations
  double position_tolerance_m = 1e-4;  ///< largest point-task distance counted as success
  double initial_damping = 1e-2;   ///< LM damping lambda (m)
  double max_step_rad = 0.3;       ///< largest joint change per iteration
  /// Joint positions are kept this far inside the limits (rad or m).
  double limit_margin = 1e-6;
};

struct IkResult {
  bool success = false;
  Eigen::VectorXd q;                 ///< best configuration found (full dof vector)
  double position_error_m = 0.0;     ///< largest point-task distance at q
  double axis_error_rad = 0.0;       ///< largest axis-task angle at q
  int iterations = 0;                ///< over all starts
  int starts = 0;                    ///< starts tried (1 + restarts used)
  std::string reason;                ///< why it failed ("" on success)
};

class IkSolver {
 public:
  explicit IkSolver(const Kinematics& kinematics);

  /// Solves from q_start (full dof vector). Throws core::InputError for unknown frames,
  /// dof indices out of range, no dofs, no tasks, or a q of the wrong size.
  IkResult solve(const IkProblem& problem, const Eigen::VectorXd& q_start,
                 const IkOptions& options = {}) const;

  /// Residuals at q (point tasks: 3 each, m; axis tasks: 3 each, the first the excess angle
  /// times length_m, the others 0).
  Eigen::VectorXd residual(const IkProblem& problem, const Eigen::VectorXd& q) const;

 private:
  struct Errors {
    double position_m = 0.0;
    double axis_rad = 0.0;
    bool ok = false;
  };
  void validate(const IkProblem& problem, const Eigen::VectorXd& q_start) const;
  void linearize(const IkProblem& problem, const Eigen::VectorXd& q, Eigen::VectorXd& r,
                 Eigen::MatrixXd& J) const;
  Errors errors(const IkProblem& problem, const Eigen::VectorXd& q, const IkOptions& o) const;
  Pose pose(const Eigen::VectorXd& q, const std::string& frame) const;
  double cost(const IkProblem& problem, const Eigen::VectorXd& q) const;
  void run(const IkProblem& problem, Eigen::VectorXd& q, const IkOptions& o, int& iterations) const;

  const Kinematics& kin_;
};

}  // namespace periskin::robot
