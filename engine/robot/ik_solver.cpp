#include "engine/robot/ik_solver.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/rng.h"

namespace periskin::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;

Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

std::string frame_label(const std::string& f) { return f.empty() ? "root" : f; }

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

IkSolver::IkSolver(const Kinematics& kinematics) : kin_(kinematics) {}

Pose IkSolver::pose(const Eigen::VectorXd& q, const std::string& frame) const {
  return frame.empty() ? Pose::Identity() : kin_.frame_pose(q, frame);
}

void IkSolver::validate(const IkProblem& p, const Eigen::VectorXd& q_start) const {
  if (q_start.size() != kin_.num_dofs()) {
    throw core::InputError("ik: q_start has " + std::to_string(q_start.size()) +
                           " values, expected " + std::to_string(kin_.num_dofs()));
  }
  if (p.dofs.empty()) throw core::InputError("ik: no dofs to move");
  for (int d : p.dofs) {
    if (d < 0 || d >= kin_.num_dofs()) {
      throw core::InputError("ik: dof index " + std::to_string(d) + " out of range [0, " +
                             std::to_string(kin_.num_dofs()) + ")");
    }
  }
  if (p.points.empty() && p.axes.empty()) throw core::InputError("ik: no point or axis task");
  auto check_frame = [&](const std::string& f, const char* what) {
    if (!f.empty() && !kin_.has_frame(f)) {
      throw core::InputError(std::string("ik: ") + what + ": unknown frame '" + f + "'");
    }
  };
  for (const auto& t : p.points) {
    check_frame(t.frame_a, "point task frame_a");
    check_frame(t.frame_b, "point task frame_b");
  }
  for (const auto& t : p.axes) {
    check_frame(t.frame_a, "axis task frame_a");
    check_frame(t.frame_b, "axis task frame_b");
    if (t.a_A.norm() < 1e-12 || t.d_B.norm() < 1e-12) {
      throw core::InputError("ik: axis task directions must be nonzero");
    }
  }
  if (p.posture_weight > 0 && p.q_rest.size() != kin_.num_dofs()) {
    throw core::InputError("ik: q_rest must have one value per dof when posture_weight > 0");
  }
}

Eigen::VectorXd IkSolver::residual(const IkProblem& p, const Eigen::VectorXd& q) const {
  Eigen::VectorXd r(3 * (p.points.size() + p.axes.size()));
  int row = 0;
  for (const auto& t : p.points) {
    const Vec3 p_RP = pose(q, t.frame_a) * t.p_AP;
    const Vec3 p_RQ = pose(q, t.frame_b) * t.p_BQ;
    r.segment<3>(row) = t.weight * (p_RQ - p_RP);
    row += 3;
  }
  for (const auto& t : p.axes) {
    const Vec3 a_R = pose(q, t.frame_a).linear() * t.a_A.normalized();
    const Vec3 d_R = pose(q, t.frame_b).linear() * t.d_B.normalized();
    r.segment<3>(row).setZero();
    r[row] = t.weight * t.length_m * std::max(0.0, angle_between(a_R, d_R) - 0.5 * t.tolerance_rad);
    row += 3;
  }
  return r;
}

void IkSolver::linearize(const IkProblem& p, const Eigen::VectorXd& q, Eigen::VectorXd& r,
                         Eigen::MatrixXd& J) const {
  r = residual(p, q);
  const int n = kin_.num_dofs();
  J.setZero(r.size(), n);
  auto point_jac = [&](const std::string& f, const Vec3& p_FP) -> Eigen::MatrixXd {
    if (f.empty()) return Eigen::MatrixXd::Zero(3, n);
    return kin_.point_jacobian(q, f, p_FP);
  };
  auto angular_jac = [&](const std::string& f) -> Eigen::MatrixXd {
    if (f.empty()) return Eigen::MatrixXd::Zero(3, n);
    return kin_.frame_jacobian(q, f).topRows(3);
  };
  int row = 0;
  for (const auto& t : p.points) {
    J.middleRows(row, 3) = t.weight * (point_jac(t.frame_b, t.p_BQ) - point_jac(t.frame_a, t.p_AP));
    row += 3;
  }
  for (const auto& t : p.axes) {
    const Vec3 a_R = pose(q, t.frame_a).linear() * t.a_A.normalized();
    const Vec3 d_R = pose(q, t.frame_b).linear() * t.d_B.normalized();
    // d/dt (R a) = w x (R a) = -[R a]x w.
    // d(angle)/dt = -e . (w_A - w_B) with e = (a x d) / |a x d|.
    const Vec3 axd = a_R.cross(d_R);
    if (angle_between(a_R, d_R) > 0.5 * t.tolerance_rad && axd.norm() > 1e-12) {
      J.row(row) = -t.weight * t.length_m * axd.normalized().transpose() *
                   (angular_jac(t.frame_a) - angular_jac(t.frame_b));
    }
    row += 3;
  }
}

double IkSolver::cost(const IkProblem& p, const Eigen::VectorXd& q) const {
  return residual(p, q).squaredNorm();
}

IkSolver::Errors IkSolver::errors(const IkProblem& p, const Eigen::VectorXd& q,
                                  const IkOptions& o) const {
  Errors e;
  e.ok = true;
  for (const auto& t : p.points) {
    const double d = ((pose(q, t.frame_b) * t.p_BQ) - (pose(q, t.frame_a) * t.p_AP)).norm();
    e.position_m = std::max(e.position_m, d);
    if (d > o.position_tolerance_m) e.ok = false;
  }
  for (const auto& t : p.axes) {
    const Vec3 a_R = pose(q, t.frame_a).linear() * t.a_A.normalized();
    const Vec3 d_R = pose(q, t.frame_b).linear() * t.d_B.normalized();
    const double ang = std::acos(std::clamp(a_R.dot(d_R), -1.0, 1.0));
    e.axis_rad = std::max(e.axis_rad, ang);
    if (ang > t.tolerance_rad) e.ok = false;
  }
  return e;
}

void IkSolver::run(const IkProblem& p, Eigen::VectorXd& q, const IkOptions& o,
                   int& iterations) const {
  const int m = static_cast<int>(p.dofs.size());
  const Eigen::VectorXd lo = kin_.dof_lower(), hi = kin_.dof_upper();
  double lambda = o.initial_damping;
  Eigen::VectorXd r;
  Eigen::MatrixXd J_full;
  for (int it = 0; it < o.max_iterations; ++it) {
    if (errors(p, q, o).ok) return;
    ++iterations;
    linearize(p, q, r, J_full);
    const double c0 = r.squaredNorm();
    Eigen::MatrixXd J(r.size(), m);
    for (int j = 0; j < m; ++j) J.col(j) = J_full.col(p.dofs[j]);
    // Secondary objective (posture), projected into the task's null space.
    Eigen::VectorXd dq_null = Eigen::VectorXd::Zero(m);
    if (p.posture_weight > 0) {
      Eigen::VectorXd g(m);
      for (int j = 0; j < m; ++j) g[j] = -p.posture_weight * (q[p.dofs[j]] - p.q_rest[p.dofs[j]]);
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
      svd.setThreshold(1e-6);
      const Eigen::MatrixXd pinv = svd.solve(Eigen::MatrixXd::Identity(J.rows(), J.rows()));
      dq_null = (Eigen::MatrixXd::Identity(m, m) - pinv * J) * g;
    }
    bool accepted = false;
    double null_scale = 1.0;  // shrinks with every rejected try: the task comes first
    for (int tries = 0; tries < 16 && !accepted; ++tries) {
      std::vector<bool> frozen(m, false);
      Eigen::VectorXd dq;
      for (int pass = 0; pass <= m; ++pass) {
        Eigen::MatrixXd Jf = J;
        for (int j = 0; j < m; ++j) if (frozen[j]) Jf.col(j).setZero();
        Eigen::MatrixXd A = Jf.transpose() * Jf;
        A.diagonal().array() += lambda * lambda;
        dq = -A.ldlt().solve(Jf.transpose() * r);
        for (int j = 0; j < m; ++j) if (!frozen[j]) dq[j] += null_scale * dq_null[j];
        for (int j = 0; j < m; ++j) if (frozen[j]) dq[j] = 0;
        bool changed = false;
        for (int j = 0; j < m; ++j) {
          const int d = p.dofs[j];
          if (frozen[j]) continue;
          if ((q[d] + dq[j] < lo[d] + o.limit_margin && q[d] <= lo[d] + o.limit_margin + 1e-12) ||
              (q[d] + dq[j] > hi[d] - o.limit_margin && q[d] >= hi[d] - o.limit_margin - 1e-12)) {
            frozen[j] = true;
            changed = true;
          }
        }
        if (!changed) break;
      }
      const double step = dq.cwiseAbs().maxCoeff();
      if (step > o.max_step_rad) dq *= o.max_step_rad / step;
      Eigen::VectorXd q_new = q;
      for (int j = 0; j < m; ++j) {
        const int d = p.dofs[j];
        q_new[d] = std::clamp(q[d] + dq[j], lo[d] + o.limit_margin, hi[d] - o.limit_margin);
      }
      const double c1 = cost(p, q_new);
      if (c1 < c0) {
        q = q_new;
        lambda = std::max(lambda * 0.5, 1e-7);
        accepted = true;
      } else {
        lambda = std::min(lambda * 4.0, 1e3);
        null_scale *= 0.25;
      }
    }
    if (!accepted) return;  // stuck in a local minimum (or at the limits)
  }
}

IkResult IkSolver::solve(const IkProblem& p, const Eigen::VectorXd& q_start,
                         const IkOptions& o) const {
  validate(p, q_start);
  IkResult best;
  best.q = kin_.clamp_to_limits(q_start);
  double best_cost = std::numeric_limits<double>::infinity();
  core::RngStream rng(o.seed);
  const Eigen::VectorXd lo = kin_.dof_lower(), hi = kin_.dof_upper();
  int iterations = 0;
  int starts = 0;
  for (int s = 0; s <= o.restarts; ++s) {
    Eigen::VectorXd q = kin_.clamp_to_limits(q_start);
    if (s > 0) {
      for (int d : p.dofs) {
        const double a = std::isfinite(lo[d]) ? lo[d] : -kPi;
        const double b = std::isfinite(hi[d]) ? hi[d] : kPi;
        q[d] = rng.uniform(a, b);
      }
    }
    ++starts;
    run(p, q, o, iterations);
    if (p.posture_weight > 0 && !errors(p, q, o).ok) {
      // The posture term can stall the last millimetres: polish the task alone.
      IkProblem task = p;
      task.posture_weight = 0.0;
      run(task, q, o, iterations);
    }
    const Errors e = errors(p, q, o);
    const double c = cost(p, q);
    if (e.ok || c < best_cost) {
      best_cost = c;
      best.q = q;
      best.position_error_m = e.position_m;
      best.axis_error_rad = e.axis_rad;
      best.success = e.ok;
    }
    if (e.ok) break;
  }
  best.iterations = iterations;
  best.starts = starts;
  if (!best.success) {
    std::ostringstream msg;
    msg.precision(4);
    msg << "no solution within tolerance after " << starts << " starts and " << iterations
        << " iterations:";
    for (size_t i = 0; i < p.points.size(); ++i) {
      const auto& t = p.points[i];
      const double d = ((pose(best.q, t.frame_b) * t.p_BQ) - (pose(best.q, t.frame_a) * t.p_AP)).norm();
      msg << " point " << frame_label(t.frame_a) << " -> " << frame_label(t.frame_b) << " stays "
          << d << " m from its target (tolerance " << o.position_tolerance_m << " m);";
    }
    for (const auto& t : p.axes) {
      const Vec3 a_R = pose(best.q, t.frame_a).linear() * t.a_A.normalized();
      const Vec3 d_R = pose(best.q, t.frame_b).linear() * t.d_B.normalized();
      const double ang = std::acos(std::clamp(a_R.dot(d_R), -1.0, 1.0));
      msg << " axis " << frame_label(t.frame_a) << " -> " << frame_label(t.frame_b) << " off by "
          << ang * 180.0 / kPi << " deg (tolerance " << t.tolerance_rad * 180.0 / kPi << " deg);";
    }
    msg << " the target is out of reach of the chosen dofs within their limits";
    best.reason = msg.str();
  }
  return best;
}

}  // namespace periskin::robot
