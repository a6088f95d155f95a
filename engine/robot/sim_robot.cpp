// SimRobot: RobotModel -> btMultiBody (bodies in depth-first order: body k+1 is multibody
// link k, hanging on joint k), with limits, motors, PD torques and link colliders.
//
// Bullet's link frame is the body's centre of mass with principal axes (frame B here);
// X_LB maps it to the URDF link frame L.
#include "engine/robot/sim_robot.h"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "engine/core/error.h"
#include "engine/robot/link_shape_builder.h"

namespace periskin::robot {

namespace {

btVector3 bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
btQuaternion bt(const Quat& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
btTransform bt(const Pose& X) { return btTransform(bt(Quat(X.linear())), bt(X.translation())); }
Vec3 to_eigen(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
Pose to_eigen(const btTransform& X) {
  const btQuaternion q = X.getRotation();
  return make_pose(to_eigen(X.getOrigin()), Quat(q.w(), q.x(), q.y(), q.z()).toRotationMatrix());
}

// A link collider that knows its robot and link, and which links of its robot it may touch.
class LinkCollider : public btMultiBodyLinkCollider {
 public:
  LinkCollider(btMultiBody* mb, int mb_link, const SimRobot* robot, int body,
               const std::string* name, const std::vector<std::vector<char>>* may_collide)
      : btMultiBodyLinkCollider(mb, mb_link),
        robot_(robot), body_(body), name_(name), may_collide_(may_collide) {}

  bool checkCollideWithOverride(const btCollisionObject* co) const override {
    const btMultiBodyLinkCollider* other = btMultiBodyLinkCollider::upcast(co);
    if (!other || other->m_multiBody != m_multiBody) return true;
    const auto* mine = dynamic_cast<const LinkCollider*>(other);
    if (!mine) return false;
    return (*may_collide_)[body_][mine->body_] != 0;
  }

  const SimRobot* robot_;
  int body_;
  const std::string* name_;
  const std::vector<std::vector<char>>* may_collide_;
};

// Mass properties as simulated (placeholders clamped).
struct BodyDynamics {
  double mass = 0;
  Vec3 p_LCm = Vec3::Zero();
  Mat3 R_LB = Mat3::Identity();   // principal axes in L
  Vec3 principal = Vec3::Zero();  // principal moments about Cm
  Pose X_LB = Pose::Identity();
  Mat3 I_Cm_L() const { return R_LB * principal.asDiagonal() * R_LB.transpose(); }
};

BodyDynamics body_dynamics(const Link& link, const SimRobotOptions& o) {
  BodyDynamics d;
  d.mass = std::max(link.has_inertial ? link.inertial.mass : 0.0, o.min_link_mass);
  if (link.has_inertial) {
    d.p_LCm = link.inertial.p_LCm;
    Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (link.inertial.I_Cm_L + link.inertial.I_Cm_L.transpose()));
    d.R_LB = eig.eigenvectors();
    if (d.R_LB.determinant() < 0) d.R_LB.col(2) *= -1;
    d.principal = eig.eigenvalues();
  }
  d.principal = d.principal.cwiseMax(o.min_link_inertia);
  d.X_LB = make_pose(d.p_LCm, d.R_LB);
  return d;
}

// Motion of a joint at q: the child frame in the joint frame.
Pose joint_motion(const Joint& j, double q) {
  Pose X = Pose::Identity();
  if (j.type == JointType::kPrismatic) {
    X.translation() = j.axis * q;
  } else if (j.is_movable()) {
    X.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  }
  return X;
}

}  // namespace

struct SimRobot::Impl {
  struct Dof {
    int joint = -1;        // index in model.joints (== multibody link)
    bool locked = false;
    double lock_value = 0;
    bool velocity_mode = false;
    double q_target = 0, v_target = 0, q_ref = 0;
    double kp = 0, kd = 0;
    double max_torque = 0, max_speed = 0;
    double damping = 0;
    double last_torque = 0;
    std::unique_ptr<btMultiBodyJointMotor> motor;
    std::unique_ptr<btMultiBodyJointLimitConstraint> limit;
  };

  RobotModel model;
  Kinematics kin;
  SimRobotOptions options;
  btMultiBodyDynamicsWorld* world = nullptr;
  std::unique_ptr<btMultiBody> mb;
  std::vector<BodyDynamics> bodies;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCompoundShape>> compounds;
  std::vector<std::unique_ptr<LinkCollider>> colliders;  // per body, may be null
  std::vector<std::vector<char>> may_collide;
  std::vector<Dof> dofs;
  std::vector<int> dof_of_joint;  // per model joint, -1 when fixed
  ControlMode mode = ControlMode::kMotor;
  bool motors_in_world = false;
  double dt = 0.001;

  Impl(const RobotModel& m, btMultiBodyDynamicsWorld& w, SimRobotOptions o)
      : model(m), kin(m), options(std::move(o)), world(&w) {}

  int mb_link(int body) const { return body - 1; }

  Eigen::VectorXd q() const {
    Eigen::VectorXd out(kin.num_dofs());
    for (int i = 0; i < kin.num_dofs(); ++i) {
      out[i] = dofs[i].locked ? dofs[i].lock_value : mb->getJointPos(dofs[i].joint);
    }
    return out;
  }

  Eigen::VectorXd v() const {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(kin.num_dofs());
    for (int i = 0; i < kin.num_dofs(); ++i) {
      if (!dofs[i].locked) out[i] = mb->getJointVel(dofs[i].joint);
    }
    return out;
  }

  Pose X_WR() const {
    return to_eigen(mb->getBaseWorldTransform()) * bodies[0].X_LB.inverse();
  }

  // Generalised gravity forces Q (tau = -Q holds the robot still), in the root frame.
  Eigen::VectorXd gravity_forces(const std::vector<Pose>& X_RB) const {
    const Vec3 g_R = X_WR().linear().transpose() * to_eigen(world->getGravity());
    const std::size_t n = bodies.size();
    std::vector<double> m(n);
    std::vector<Vec3> mc(n);
    for (std::size_t b = 0; b < n; ++b) {
      m[b] = bodies[b].mass;
      mc[b] = bodies[b].mass * (X_RB[b] * bodies[b].p_LCm);
    }
    // Subtree sums, children before parents.
    for (std::size_t b = n - 1; b > 0; --b) {
      const int parent = model.joints[model.links[b].parent_joint].parent_link;
      m[parent] += m[b];
      mc[parent] += mc[b];
    }
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(kin.num_dofs());
    for (int i = 0; i < kin.num_dofs(); ++i) {
      const Joint& j = model.joints[dofs[i].joint];
      const int b = j.child_link;
      const Vec3 a = X_RB[b].linear() * j.axis;
      if (j.type == JointType::kPrismatic) {
        Q[i] = a.dot(m[b] * g_R);
      } else {
        Q[i] = a.dot((mc[b] - m[b] * X_RB[b].translation()).cross(g_R));
      }
    }
    return Q;
  }

  // The joint-space inertia diagonal: each joint's subtree about (along) its axis.
  Eigen::VectorXd inertia_diagonal(const std::vector<Pose>& X_RB) const {
    Eigen::VectorXd M = Eigen::VectorXd::Zero(kin.num_dofs());
    for (int i = 0; i < kin.num_dofs(); ++i) {
      const Joint& j = model.joints[dofs[i].joint];
      const int s = j.child_link;
      const Vec3 a = X_RB[s].linear() * j.axis;
      const Vec3 o = X_RB[s].translation();
      for (std::size_t b = 1; b < bodies.size(); ++b) {
        bool inside = false;
        for (int c = static_cast<int>(b); c > 0 && !inside;
             c = model.joints[model.links[c].parent_joint].parent_link) {
          inside = c == s;
        }
        if (!inside) continue;
        if (j.type == JointType::kPrismatic) {
          M[i] += bodies[b].mass;
        } else {
          const Vec3 c = X_RB[b] * bodies[b].p_LCm;
          const Mat3 R = X_RB[b].linear();
          M[i] += bodies[b].mass * a.cross(c - o).squaredNorm() +
                  a.dot(R * bodies[b].I_Cm_L() * R.transpose() * a);
        }
      }
    }
    return M;
  }

  void add_motors() {
    if (motors_in_world) return;
    for (auto& d : dofs) {
      if (d.motor) world->addMultiBodyConstraint(d.motor.get());
    }
    motors_in_world = true;
  }

  void remove_motors() {
    if (!motors_in_world) return;
    for (auto& d : dofs) {
      if (d.motor) world->removeMultiBodyConstraint(d.motor.get());
    }
    motors_in_world = false;
  }

  void configure_motor(Dof& d) {
    if (!d.motor) return;
    d.motor->setMaxAppliedImpulse(d.max_torque * dt);
    if (d.velocity_mode) {
      d.motor->setPositionTarget(0, 0);
      d.motor->setVelocityTarget(d.v_target, 1.0);
      d.motor->setRhsClamp(SIMD_INFINITY);
    } else {
      d.motor->setPositionTarget(d.q_target, options.motor_position_gain);
      d.motor->setVelocityTarget(0, options.motor_velocity_gain);
      d.motor->setRhsClamp(d.max_speed);
    }
  }

  Dof& unlocked(int dof, const char* what) {
    if (dof < 0 || dof >= kin.num_dofs()) {
      throw core::InputError("robot '" + options.name + "': " + what + ": no dof " + std::to_string(dof) +
                             " (the robot has " + std::to_string(kin.num_dofs()) + ")");
    }
    if (dofs[dof].locked) {
      throw core::InputError("robot '" + options.name + "': " + what + ": joint '" +
                             kin.dof_names()[dof] + "' is locked");
    }
    return dofs[dof];
  }
};

SimRobot::SimRobot(const RobotModel& model, btMultiBodyDynamicsWorld& world, SimRobotOptions options)
    : impl_(std::make_unique<Impl>(model, world, std::move(options))) {
  Impl& s = *impl_;
  const SimRobotOptions& o = s.options;
  if (s.options.name.empty()) s.options.name = model.name;
  s.mode = o.control_mode;
  s.dt = o.time_step;
  const int n_dofs = s.kin.num_dofs();
  const std::string who = model.urdf_file.string() + " (robot '" + s.options.name + "')";

  // Initial positions and locks.
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n_dofs);
  for (const auto& [name, value] : o.initial_positions) q0[s.kin.dof_index(name)] = value;
  q0 = s.kin.clamp_to_limits(q0);
  s.dofs.resize(n_dofs);
  s.dof_of_joint.assign(model.joints.size(), -1);
  for (int i = 0; i < n_dofs; ++i) {
    Impl::Dof& d = s.dofs[i];
    d.joint = s.kin.dof_joint(i);
    s.dof_of_joint[d.joint] = i;
    const Joint& j = model.joints[d.joint];
    d.q_target = d.q_ref = q0[i];
    d.lock_value = q0[i];
    d.locked = j.limits.has_position_limits && j.limits.lower == j.limits.upper;
    d.max_torque = j.limits.effort > 0 ? std::min(j.limits.effort, o.max_joint_torque) : o.max_joint_torque;
    d.max_speed = j.limits.velocity > 0 && j.limits.velocity < 1000 ? j.limits.velocity : o.max_joint_speed;
    d.damping = j.damping;
  }
  for (const auto& name : o.locked_joints) s.dofs[s.kin.dof_index(name)].locked = true;
  for (const auto& [name, gains] : o.pd_gains) s.kin.dof_index(name);  // unknown names are errors

  // Bodies.
  const bool fixed = o.fixed_base.value_or(model.fixed_to_world);
  if (!fixed && !model.links[0].has_inertial) {
    throw core::InputError(who + ": a floating base needs a root link with mass ('" +
                           model.links[0].name + "' has none): fix the base (fixed_base, or a "
                           "massless 'world' link with a fixed joint to the root in the URDF) "
                           "or give the root an <inertial>");
  }
  for (const auto& l : model.links) s.bodies.push_back(body_dynamics(l, o));
  const int n_links = static_cast<int>(model.links.size()) - 1;
  s.mb = std::make_unique<btMultiBody>(n_links, s.bodies[0].mass, bt(s.bodies[0].principal), fixed,
                                       /*canSleep=*/false);
  for (int k = 0; k < n_links; ++k) {
    const Joint& j = model.joints[k];
    if (j.child_link != k + 1) throw core::Error(who + ": internal: bodies not in joint order");
    const BodyDynamics& parent = s.bodies[j.parent_link];
    const BodyDynamics& child = s.bodies[j.child_link];
    const int dof = s.dof_of_joint[k];
    const bool locked = dof >= 0 && s.dofs[dof].locked;
    // Joint frame in the parent's B frame; the child's B frame in the joint frame at q = 0.
    const Pose X_PJ = locked ? j.X_PJ * joint_motion(j, s.dofs[dof].lock_value) : j.X_PJ;
    const Pose X_BpJ = parent.X_LB.inverse() * X_PJ;
    const Mat3 R_BcBp = (X_BpJ.linear() * child.R_LB).transpose();
    const btQuaternion rot_parent_to_this = bt(Quat(R_BcBp));
    const btVector3 parent_com_to_pivot = bt(X_BpJ.translation());
    const btVector3 pivot_to_com = bt(child.R_LB.transpose() * child.p_LCm);
    const btVector3 axis = bt(child.R_LB.transpose() * j.axis);
    const int parent_index = s.mb_link(j.parent_link);
    if (dof < 0 || locked) {
      s.mb->setupFixed(k, child.mass, bt(child.principal), parent_index, rot_parent_to_this,
                       parent_com_to_pivot, pivot_to_com, true);
    } else if (j.type == JointType::kPrismatic) {
      s.mb->setupPrismatic(k, child.mass, bt(child.principal), parent_index, rot_parent_to_this, axis,
                           parent_com_to_pivot, pivot_to_com, true);
    } else {
      s.mb->setupRevolute(k, child.mass, bt(child.principal), parent_index, rot_parent_to_this, axis,
                          parent_com_to_pivot, pivot_to_com, true);
    }
    s.mb->getLink(k).m_jointDamping = j.damping;
    s.mb->getLink(k).m_jointFriction = j.friction;
  }
  s.mb->finalizeMultiDof();
  s.mb->setLinearDamping(0);
  s.mb->setAngularDamping(0);
  s.mb->setHasSelfCollision(o.self_collision);
  const Pose X_WR = o.X_WR.value_or(model.X_WR);
  s.mb->setBaseWorldTransform(bt(X_WR * s.bodies[0].X_LB));
  for (int i = 0; i < n_dofs; ++i) {
    if (!s.dofs[i].locked) s.mb->setJointPos(s.dofs[i].joint, q0[i]);
  }

  // Which link pairs of this robot may collide: movable joints between them.
  const std::size_t n_bodies = model.links.size();
  std::vector<int> depth(n_bodies, 0), parent(n_bodies, -1), movable_up(n_bodies, 0);
  for (std::size_t b = 1; b < n_bodies; ++b) {
    const Joint& j = model.joints[model.links[b].parent_joint];
    parent[b] = j.parent_link;
    depth[b] = depth[parent[b]] + 1;
    movable_up[b] = movable_up[parent[b]] + (j.is_movable() ? 1 : 0);
  }
  std::set<std::pair<int, int>> disabled;
  for (const auto& [a, b] : o.disabled_collision_pairs) {
    const int ia = model.find_link(a), ib = model.find_link(b);
    if (ia < 0 || ib < 0) {
      throw core::InputError(who + ": disabled collision pair names unknown link '" + (ia < 0 ? a : b) + "'");
    }
    disabled.insert({std::min(ia, ib), std::max(ia, ib)});
  }
  std::set<std::pair<int, int>> only;
  for (const auto& [a, b] : o.self_collision_pairs) {
    const int ia = model.find_link(a), ib = model.find_link(b);
    if (ia < 0 || ib < 0) {
      throw core::InputError(who + ": self-collision pair names unknown link '" + (ia < 0 ? a : b) + "'");
    }
    if (ia == ib) throw core::InputError(who + ": self-collision pair '" + a + "' names one link twice");
    only.insert({std::min(ia, ib), std::max(ia, ib)});
  }
  s.may_collide.assign(n_bodies, std::vector<char>(n_bodies, 0));
  if (o.self_collision && !only.empty()) {
    for (const auto& [a, b] : only) s.may_collide[a][b] = s.may_collide[b][a] = 1;
  } else if (o.self_collision) {
    for (std::size_t a = 0; a < n_bodies; ++a) {
      for (std::size_t b = a + 1; b < n_bodies; ++b) {
        int x = static_cast<int>(a), y = static_cast<int>(b);
        while (x != y) {  // lowest common ancestor
          if (depth[x] >= depth[y]) x = parent[x]; else y = parent[y];
        }
        const int joints_apart = movable_up[a] + movable_up[b] - 2 * movable_up[x];
        const bool rigid = joints_apart == 0;
        const bool ok = !rigid && joints_apart > o.self_collision_min_joint_distance &&
                        !disabled.count({static_cast<int>(a), static_cast<int>(b)});
        s.may_collide[a][b] = s.may_collide[b][a] = ok;
      }
    }
  }

  // Colliders: all built before anything enters the world, so that a failure leaves the
  // world untouched.
  LinkShapeOptions shape_options;
  shape_options.margin = o.collision_margin;
  shape_options.max_hull_vertices = o.max_hull_vertices;
  s.colliders.resize(n_bodies);
  for (std::size_t b = 0; b < n_bodies; ++b) {
    auto compound = build_link_shape(model.links[b], s.bodies[b].X_LB.inverse(), shape_options, s.shapes);
    if (!compound) continue;
    const int link = s.mb_link(static_cast<int>(b));
    auto col = std::make_unique<LinkCollider>(s.mb.get(), link, this, static_cast<int>(b),
                                              &s.model.links[b].name, &s.may_collide);
    col->setCollisionShape(compound.get());
    col->setFriction(o.friction);
    if (link < 0) {
      s.mb->setBaseCollider(col.get());
    } else {
      s.mb->getLink(link).m_collider = col.get();
    }
    s.compounds.push_back(std::move(compound));
    s.colliders[b] = std::move(col);
  }
  for (std::size_t b = 0; b < n_bodies; ++b) {
    if (!s.colliders[b]) continue;
    const bool static_body = fixed && b == 0;
    const int group = static_body ? int(btBroadphaseProxy::StaticFilter) : int(btBroadphaseProxy::DefaultFilter);
    const int mask = static_body ? int(btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter)
                                 : int(btBroadphaseProxy::AllFilter);
    world.addCollisionObject(s.colliders[b].get(), group, mask);
  }
  world.addMultiBody(s.mb.get());

  // Limits, motors, PD gains.
  std::vector<Pose> X_RB = s.kin.body_poses(q0);
  const Eigen::VectorXd M = s.inertia_diagonal(X_RB);
  const double w = 2 * M_PI * o.pd_bandwidth_hz;
  for (int i = 0; i < n_dofs; ++i) {
    Impl::Dof& d = s.dofs[i];
    if (d.locked) continue;
    const Joint& j = model.joints[d.joint];
    if (j.limits.has_position_limits) {
      d.limit = std::make_unique<btMultiBodyJointLimitConstraint>(s.mb.get(), d.joint, j.limits.lower,
                                                                  j.limits.upper);
      world.addMultiBodyConstraint(d.limit.get());
    }
    d.motor = std::make_unique<btMultiBodyJointMotor>(s.mb.get(), d.joint, 0.0, d.max_torque * s.dt);
    d.motor->finalizeMultiDof();  // allocates the applied-impulse storage read by pre_step
    s.configure_motor(d);
    d.kp = M[i] * w * w;
    d.kd = 2 * o.pd_damping_ratio * M[i] * w;
    auto it = o.pd_gains.find(j.name);
    if (it != o.pd_gains.end()) std::tie(d.kp, d.kd) = it->second;
  }
  if (s.mode == ControlMode::kMotor) s.add_motors();

  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  s.mb->forwardKinematics(scratch_q, scratch_v);
  s.mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
}

SimRobot::~SimRobot() {
  Impl& s = *impl_;
  s.remove_motors();
  for (auto& d : s.dofs) {
    if (d.limit) s.world->removeMultiBodyConstraint(d.limit.get());
  }
  for (auto& c : s.colliders) {
    if (c) s.world->removeCollisionObject(c.get());
  }
  s.world->removeMultiBody(s.mb.get());
}

const std::string& SimRobot::name() const { return impl_->options.name; }
const RobotModel& SimRobot::model() const { return impl_->model; }
const Kinematics& SimRobot::kinematics() const { return impl_->kin; }
int SimRobot::num_dofs() const { return impl_->kin.num_dofs(); }
bool SimRobot::is_locked(int dof) const { return impl_->dofs.at(dof).locked; }
ControlMode SimRobot::control_mode() const { return impl_->mode; }
btMultiBody* SimRobot::multibody() { return impl_->mb.get(); }

void SimRobot::set_control_mode(ControlMode mode) {
  Impl& s = *impl_;
  if (mode == s.mode) return;
  s.mode = mode;
  const Eigen::VectorXd q = s.q();
  for (int i = 0; i < num_dofs(); ++i) s.dofs[i].q_ref = s.dofs[i].velocity_mode ? q[i] : s.dofs[i].q_target;
  if (mode == ControlMode::kMotor) s.add_motors(); else s.remove_motors();
}

void SimRobot::set_position_target(int dof, double q) {
  Impl::Dof& d = impl_->unlocked(dof, "position target");
  d.velocity_mode = false;
  d.q_target = d.q_ref = q;
  d.v_target = 0;
  impl_->configure_motor(d);
}

void SimRobot::set_velocity_target(int dof, double v) {
  Impl::Dof& d = impl_->unlocked(dof, "velocity target");
  if (!d.velocity_mode) d.q_ref = impl_->mb->getJointPos(d.joint);
  d.velocity_mode = true;
  d.v_target = v;
  impl_->configure_motor(d);
}

Eigen::VectorXd SimRobot::velocity_targets() const {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(num_dofs());
  for (int i = 0; i < num_dofs(); ++i) {
    const Impl::Dof& d = impl_->dofs[i];
    if (!d.locked && d.velocity_mode) v[i] = d.v_target;
  }
  return v;
}

void SimRobot::set_position_targets(const Eigen::VectorXd& q) {
  impl_->kin.clamp_to_limits(q);  // checks the size
  for (int i = 0; i < num_dofs(); ++i) {
    if (!impl_->dofs[i].locked) set_position_target(i, q[i]);
  }
}

void SimRobot::set_velocity_targets(const Eigen::VectorXd& v) {
  impl_->kin.clamp_to_limits(Eigen::VectorXd::Zero(v.size()));  // checks the size
  for (int i = 0; i < num_dofs(); ++i) {
    if (!impl_->dofs[i].locked) set_velocity_target(i, v[i]);
  }
}

void SimRobot::set_pd_gains(int dof, double kp, double kd) {
  Impl::Dof& d = impl_->unlocked(dof, "PD gains");
  d.kp = kp;
  d.kd = kd;
}

std::pair<double, double> SimRobot::pd_gains(int dof) const {
  return {impl_->dofs.at(dof).kp, impl_->dofs.at(dof).kd};
}

void SimRobot::reset_joint_positions(const Eigen::VectorXd& q) {
  Impl& s = *impl_;
  s.kin.clamp_to_limits(q);
  for (int i = 0; i < num_dofs(); ++i) {
    Impl::Dof& d = s.dofs[i];
    if (d.locked) continue;
    s.mb->setJointPos(d.joint, q[i]);
    s.mb->setJointVel(d.joint, 0);
    d.velocity_mode = false;
    d.q_target = d.q_ref = q[i];
    d.v_target = 0;
    s.configure_motor(d);
  }
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  s.mb->forwardKinematics(scratch_q, scratch_v);
  s.mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
}

void SimRobot::pre_step(double dt) {
  Impl& s = *impl_;
  s.dt = dt;
  const bool pd = s.mode == ControlMode::kPdTorque;
  Eigen::VectorXd q, v, Q;
  q = s.q();
  v = s.v();
  if (pd && s.options.gravity_compensation) Q = s.gravity_forces(s.kin.body_poses(q));
  for (int i = 0; i < num_dofs(); ++i) {
    Impl::Dof& d = s.dofs[i];
    if (d.locked) continue;
    double tau = -d.damping * v[i];
    if (pd) {
      if (d.velocity_mode) {
        // The reference integrates the velocity target, held inside the limits.
        d.q_ref += d.v_target * dt;
        const int k = i;
        d.q_ref = std::clamp(d.q_ref, s.kin.dof_lower()[k], s.kin.dof_upper()[k]);
      }
      const double v_ref = d.velocity_mode ? d.v_target : 0.0;
      double u = d.kp * (d.q_ref - q[i]) + d.kd * (v_ref - v[i]);
      if (Q.size()) u -= Q[i];
      tau += std::clamp(u, -d.max_torque, d.max_torque);
      d.last_torque = tau;
    } else {
      d.motor->setMaxAppliedImpulse(d.max_torque * dt);
      d.last_torque = d.motor->getAppliedImpulse(0) / dt;
    }
    if (tau != 0) s.mb->addJointTorque(d.joint, tau);
  }
}

Eigen::VectorXd SimRobot::joint_positions() const { return impl_->q(); }
Eigen::VectorXd SimRobot::joint_velocities() const { return impl_->v(); }

Eigen::VectorXd SimRobot::joint_torques() const {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(num_dofs());
  for (int i = 0; i < num_dofs(); ++i) tau[i] = impl_->dofs[i].last_torque;
  return tau;
}

Pose SimRobot::root_pose() const { return impl_->X_WR(); }

std::vector<Pose> SimRobot::link_poses() const {
  std::vector<Pose> X = impl_->kin.body_poses(impl_->q());
  const Pose X_WR = impl_->X_WR();
  for (auto& x : X) x = X_WR * x;
  return X;
}

Pose SimRobot::link_pose(int link) const { return link_poses().at(link); }

Pose SimRobot::frame_pose(const std::string& frame) const {
  return impl_->X_WR() * impl_->kin.frame_pose(impl_->q(), frame);
}

const btCollisionObject* SimRobot::collision_object(int link) const {
  return impl_->colliders.at(link).get();
}

std::optional<LinkRef> SimRobot::find_link(const btCollisionObject* object) {
  const btMultiBodyLinkCollider* col = btMultiBodyLinkCollider::upcast(object);
  const auto* mine = dynamic_cast<const LinkCollider*>(col);
  if (!mine) return std::nullopt;
  return LinkRef{mine->robot_, mine->body_, mine->name_};
}

}  // namespace periskin::robot
