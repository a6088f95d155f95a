#include "engine/world/physics_world.h"

#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <map>

#include "engine/core/error.h"
#include "engine/robot/model_search_path.h"
#include "engine/robot/robot_model.h"
#include "engine/robot/sim_robot.h"

namespace periskin::world {

namespace {

btVector3 to_bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 from_bt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

btTransform to_bt(const Pose& X) {
  const Mat3& R = X.linear();
  btMatrix3x3 m(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
  return btTransform(m, to_bt(X.translation()));
}

Pose from_bt(const btTransform& T) {
  const btMatrix3x3& m = T.getBasis();
  Mat3 R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R(i, j) = m[i][j];
  }
  return make_pose(from_bt(T.getOrigin()), R);
}

// Collision margin of boxes and cylinders: Bullet rounds their edges by the margin (default
// 4 cm, far too much for hand-sized objects); spheres and capsules are exact anyway.
constexpr double kShapeMargin = 0.0005;

std::unique_ptr<btCollisionShape> make_shape(const ShapeSpec& s) {
  switch (s.type) {
    case ShapeType::kSphere: return std::make_unique<btSphereShape>(s.radius);
    case ShapeType::kBox: {
      auto box = std::make_unique<btBoxShape>(to_bt(s.size * 0.5));
      box->setMargin(kShapeMargin);
      return box;
    }
    case ShapeType::kCylinder: {
      auto c = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, s.length * 0.5));
      c->setMargin(kShapeMargin);
      return c;
    }
    case ShapeType::kCapsule: return std::make_unique<btCapsuleShapeZ>(s.radius, s.length);
  }
  throw core::Error("unknown shape");
}

}  // namespace

struct PhysicsWorld::Impl {
  struct Entry {
    BodyInfo info;
    btCollisionObject* object = nullptr;  // owned here for objects, elsewhere for robot links
    std::unique_ptr<btRigidBody> rigid;
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btDefaultMotionState> motion_state;
    // Kinematic bodies: commanded twist, and a pose set for the end of the next step.
    Vec3 v_cmd = Vec3::Zero();
    Vec3 w_cmd = Vec3::Zero();
    std::optional<Pose> pose_target;
    // Forces for the next step: (f_W, point relative to the centre of mass), applied in
    // every substep (Bullet clears forces after each of its steps).
    std::vector<std::pair<btVector3, btVector3>> forces;
  };

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::map<BodyId, Entry> bodies;
  std::vector<std::unique_ptr<robot::SimRobot>> robots;
  std::map<std::string, BodyId> by_name;
  BodyId next_id = 0;

  Entry& entry(BodyId id) {
    auto it = bodies.find(id);
    if (it == bodies.end()) throw core::Error("unknown body id " + std::to_string(id));
    return it->second;
  }
};

PhysicsWorld::PhysicsWorld(const PhysicsSpec& spec) : spec_(spec), impl_(std::make_unique<Impl>()) {
  impl_->world.setGravity(to_bt(spec.gravity));
  impl_->world.getSolverInfo().m_numIterations = spec.solver_iterations;
  // Deterministic solver order (no randomised constraint order).
  impl_->world.getSolverInfo().m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
}

PhysicsWorld::~PhysicsWorld() {
  impl_->robots.clear();  // removes the multibodies from the world
  for (auto& [id, e] : impl_->bodies) {
    if (e.rigid) impl_->world.removeRigidBody(e.rigid.get());
  }
}

robot::SimRobot& PhysicsWorld::add_robot(const RobotSpec& spec,
                                         const std::vector<std::filesystem::path>& model_paths) {
  if (has_robot(spec.name)) throw core::InputError("robot name '" + spec.name + "' is already taken");
  robot::ModelSearchPath search;
  search.dirs = model_paths;
  search = search.with_environment();
  std::filesystem::path urdf = spec.urdf;
  const std::string uri = spec.urdf.string();
  if (uri.rfind("package://", 0) == 0 || uri.rfind("model://", 0) == 0) {
    urdf = robot::resolve_model_uri(uri, std::filesystem::current_path() / "world.urdf", search);
  }
  const robot::RobotModel model = robot::load_robot_model(urdf, search);
  robot::SimRobotOptions options;
  options.name = spec.name;
  options.fixed_base = spec.fixed_base;
  options.X_WR = spec.X_WR;
  options.initial_positions = spec.initial_joints;
  options.locked_joints = spec.locked_joints;
  options.control_mode = spec.control == "pd" ? robot::ControlMode::kPdTorque : robot::ControlMode::kMotor;
  options.time_step = spec_.time_step / spec_.substeps;
  options.self_collision = spec.self_collision;
  options.self_collision_pairs = spec.self_collision_pairs;
  auto sim = std::make_unique<robot::SimRobot>(model, impl_->world, options);
  const auto& links = sim->model().links;
  for (int i = 0; i < static_cast<int>(links.size()); ++i) {
    const btCollisionObject* obj = sim->collision_object(i);
    if (!obj) continue;
    BodyInfo info;
    info.name = spec.name + "/" + links[i].name;
    info.kind = BodyKind::kRobotLink;
    info.motion = Motion::kDynamic;
    info.robot = spec.name;
    info.link = links[i].name;
    info.link_index = i;
    register_body(const_cast<btCollisionObject*>(obj), info);
  }
  // Stimulus frames: a sphere fixed in the body that carries the frame.
  for (const auto& sf : spec.stimulus_frames) {
    const robot::Kinematics& kin = sim->kinematics();
    if (!kin.has_frame(sf.frame)) {
      throw core::InputError("stimulus_frames: '" + sf.frame + "' is not a frame of robot '" +
                             spec.name + "'");
    }
    const std::string body = spec.name + "/" + links[kin.frame_body(sf.frame)].name;
    const auto id = find(body);
    if (!id) throw core::InputError("stimulus_frames: '" + sf.frame + "' is on a link without collision geometry");
    BodyInfo& info = impl_->entry(*id).info;
    if (info.stimulus) throw core::InputError("stimulus_frames: link " + body + " has a stimulus already");
    info.stimulus = true;
    info.shape.type = ShapeType::kSphere;
    info.shape.radius = sf.radius;
    info.X_BS = kin.frame_in_body(sf.frame);
  }
  impl_->robots.push_back(std::move(sim));
  return *impl_->robots.back();
}

bool PhysicsWorld::has_robot(const std::string& name) const {
  for (const auto& r : impl_->robots) {
    if (r->name() == name) return true;
  }
  return false;
}

std::vector<std::string> PhysicsWorld::robot_names() const {
  std::vector<std::string> out;
  for (const auto& r : impl_->robots) out.push_back(r->name());
  return out;
}

robot::SimRobot& PhysicsWorld::robot(const std::string& name) {
  for (auto& r : impl_->robots) {
    if (r->name() == name) return *r;
  }
  std::string names;
  for (const auto& r : impl_->robots) names += (names.empty() ? "" : ", ") + r->name();
  throw core::InputError("no robot named '" + name + "' in the world (robots: " +
                         (names.empty() ? "none" : names) + ")");
}

const robot::SimRobot& PhysicsWorld::robot(const std::string& name) const {
  return const_cast<PhysicsWorld*>(this)->robot(name);
}

Pose PhysicsWorld::frame_pose(const std::string& robot_name, const std::string& frame) const {
  return robot(robot_name).frame_pose(frame);
}

Vec3 PhysicsWorld::point_velocity(const std::string& robot_name, const std::string& frame,
                                  const Vec3& p_FP) const {
  const robot::SimRobot& r = robot(robot_name);
  const Eigen::VectorXd q = r.joint_positions();
  const Eigen::MatrixXd J_R = r.kinematics().point_jacobian(q, frame, p_FP);
  return r.root_pose().linear() * (J_R * r.joint_velocities());
}

btMultiBodyDynamicsWorld& PhysicsWorld::bullet_world() { return impl_->world; }

BodyId PhysicsWorld::add_object(const ObjectSpec& spec) {
  if (impl_->by_name.count(spec.name)) {
    throw core::InputError("object name '" + spec.name + "' is already taken");
  }
  Impl::Entry e;
  e.info.name = spec.name;
  e.info.kind = BodyKind::kObject;
  e.info.motion = spec.motion;
  e.info.shape = spec.shape;
  e.info.rgba = spec.rgba;
  e.info.stimulus = spec.stimulus;
  e.shape = make_shape(spec.shape);
  const double mass = spec.motion == Motion::kDynamic ? spec.mass : 0.0;
  btVector3 inertia(0, 0, 0);
  if (mass > 0.0) e.shape->calculateLocalInertia(mass, inertia);
  e.motion_state = std::make_unique<btDefaultMotionState>(to_bt(spec.X_WB));
  btRigidBody::btRigidBodyConstructionInfo ci(mass, e.motion_state.get(), e.shape.get(), inertia);
  ci.m_friction = spec.friction;
  ci.m_restitution = spec.restitution;
  ci.m_rollingFriction = spec.rolling_friction;
  ci.m_spinningFriction = spec.rolling_friction;
  e.rigid = std::make_unique<btRigidBody>(ci);
  if (spec.motion == Motion::kKinematic) {
    e.rigid->setCollisionFlags(e.rigid->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    e.v_cmd = spec.v_WB;
    e.w_cmd = spec.w_WB;
  } else if (spec.motion == Motion::kDynamic) {
    e.rigid->setLinearVelocity(to_bt(spec.v_WB));
    e.rigid->setAngularVelocity(to_bt(spec.w_WB));
  }
  // Bodies never sleep: sleeping would make results depend on thresholds, not physics.
  e.rigid->setActivationState(DISABLE_DEACTIVATION);
  e.object = e.rigid.get();
  const BodyId id = impl_->next_id++;
  e.info.id = id;
  e.object->setUserIndex(id);
  if (spec.collides) {
    impl_->world.addRigidBody(e.rigid.get());
  } else {
    impl_->world.addRigidBody(e.rigid.get(), 0, 0);  // in no collision group: never meets anything
  }
  impl_->by_name[spec.name] = id;
  impl_->bodies.emplace(id, std::move(e));
  return id;
}

BodyId PhysicsWorld::register_body(btCollisionObject* object, BodyInfo info) {
  if (impl_->by_name.count(info.name)) {
    throw core::InputError("body name '" + info.name + "' is already taken");
  }
  Impl::Entry e;
  const BodyId id = impl_->next_id++;
  info.id = id;
  e.info = std::move(info);
  e.object = object;
  object->setUserIndex(id);
  impl_->by_name[e.info.name] = id;
  impl_->bodies.emplace(id, std::move(e));
  return id;
}

std::optional<BodyId> PhysicsWorld::body_of(const btCollisionObject* object) const {
  const int id = object->getUserIndex();
  if (id >= 0 && impl_->bodies.count(id) && impl_->bodies.at(id).object == object) return id;
  return std::nullopt;
}

void PhysicsWorld::remove_body(BodyId id) {
  auto& e = impl_->entry(id);
  if (e.info.kind != BodyKind::kObject) throw core::Error("robot links cannot be removed");
  impl_->world.removeRigidBody(e.rigid.get());
  impl_->by_name.erase(e.info.name);
  impl_->bodies.erase(id);
}

std::vector<BodyId> PhysicsWorld::body_ids() const {
  std::vector<BodyId> out;
  out.reserve(impl_->bodies.size());
  for (const auto& [id, e] : impl_->bodies) out.push_back(id);
  return out;
}

bool PhysicsWorld::exists(BodyId id) const { return impl_->bodies.count(id) > 0; }

const BodyInfo& PhysicsWorld::info(BodyId id) const { return impl_->entry(id).info; }

std::optional<BodyId> PhysicsWorld::find(const std::string& name) const {
  auto it = impl_->by_name.find(name);
  if (it == impl_->by_name.end()) return std::nullopt;
  return it->second;
}

Pose PhysicsWorld::pose(BodyId id) const {
  const auto& e = impl_->entry(id);
  if (e.info.kind == BodyKind::kRobotLink) return robot(e.info.robot).link_pose(e.info.link_index);
  return from_bt(e.object->getWorldTransform());
}

Vec3 PhysicsWorld::linear_velocity(BodyId id) const {
  const auto& e = impl_->entry(id);
  if (e.rigid) return from_bt(e.rigid->getLinearVelocity());
  if (e.info.kind == BodyKind::kRobotLink) return point_velocity(e.info.robot, e.info.link, Vec3::Zero());
  return from_bt(e.object->getInterpolationLinearVelocity());
}

Vec3 PhysicsWorld::angular_velocity(BodyId id) const {
  const auto& e = impl_->entry(id);
  if (e.rigid) return from_bt(e.rigid->getAngularVelocity());
  if (e.info.kind == BodyKind::kRobotLink) {
    const robot::SimRobot& r = robot(e.info.robot);
    const Eigen::MatrixXd J = r.kinematics().frame_jacobian(r.joint_positions(), e.info.link);
    return r.root_pose().linear() * (J.topRows(3) * r.joint_velocities());
  }
  return from_bt(e.object->getInterpolationAngularVelocity());
}

void PhysicsWorld::set_pose(BodyId id, const Pose& X_WB) {
  auto& e = impl_->entry(id);
  if (!e.rigid) throw core::Error("set_pose: '" + e.info.name + "' is not an object");
  if (e.info.motion == Motion::kKinematic) {
    e.pose_target = X_WB;
  } else {
    e.rigid->setWorldTransform(to_bt(X_WB));
    e.motion_state->setWorldTransform(to_bt(X_WB));
    e.rigid->setInterpolationWorldTransform(to_bt(X_WB));
  }
}

void PhysicsWorld::set_velocity(BodyId id, const Vec3& v_WB, const Vec3& w_WB) {
  auto& e = impl_->entry(id);
  if (!e.rigid) throw core::Error("set_velocity: '" + e.info.name + "' is not an object");
  if (e.info.motion == Motion::kKinematic) {
    e.v_cmd = v_WB;
    e.w_cmd = w_WB;
  } else if (e.info.motion == Motion::kDynamic) {
    e.rigid->setLinearVelocity(to_bt(v_WB));
    e.rigid->setAngularVelocity(to_bt(w_WB));
  }
}

void PhysicsWorld::apply_force(BodyId id, const Vec3& f_W, const Vec3& p_W) {
  auto& e = impl_->entry(id);
  if (!e.rigid || e.info.motion != Motion::kDynamic) return;
  e.forces.emplace_back(to_bt(f_W), to_bt(p_W) - e.rigid->getCenterOfMassPosition());
}

void PhysicsWorld::step() {
  const double h = spec_.time_step / spec_.substeps;
  // Kinematic bodies: start and end pose of this step.
  struct KinematicMove {
    Impl::Entry* e;
    Pose X0, X1;
  };
  std::vector<KinematicMove> moves;
  for (auto& [id, e] : impl_->bodies) {
    if (!e.rigid || e.info.motion != Motion::kKinematic) continue;
    const Pose X0 = from_bt(e.rigid->getWorldTransform());
    Pose X1 = X0;
    if (e.pose_target) {
      X1 = *e.pose_target;
      e.pose_target.reset();
    } else {
      X1.translation() += e.v_cmd * spec_.time_step;
      const double angle = e.w_cmd.norm() * spec_.time_step;
      if (angle > 0.0) {
        X1.linear() = Eigen::AngleAxisd(angle, e.w_cmd.normalized()).toRotationMatrix() * X0.linear();
      }
    }
    moves.push_back({&e, X0, X1});
  }
  for (int s = 1; s <= spec_.substeps; ++s) {
    const double f = static_cast<double>(s) / spec_.substeps;
    for (auto& m : moves) {
      Pose X = m.X0;
      X.translation() = (1.0 - f) * m.X0.translation() + f * m.X1.translation();
      X.linear() = Quat(m.X0.linear()).slerp(f, Quat(m.X1.linear())).toRotationMatrix();
      m.e->motion_state->setWorldTransform(to_bt(X));
    }
    for (auto& [id, e] : impl_->bodies) {
      for (const auto& [f, rel] : e.forces) e.rigid->applyForce(f, rel);
    }
    for (auto& r : impl_->robots) r->pre_step(h);
    // maxSubSteps = 0: exactly one Bullet step of length h (no accumulator rounding).
    impl_->world.stepSimulation(h, 0, h);
  }
  for (auto& [id, e] : impl_->bodies) e.forces.clear();
  ++step_count_;

  // Contacts, in dispatcher manifold order (deterministic for a deterministic world).
  contacts_.clear();
  const int n = impl_->dispatcher.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* mf = impl_->dispatcher.getManifoldByIndexInternal(i);
    const auto a = body_of(mf->getBody0());
    const auto b = body_of(mf->getBody1());
    if (!a || !b) continue;
    for (int k = 0; k < mf->getNumContacts(); ++k) {
      const btManifoldPoint& pt = mf->getContactPoint(k);
      if (pt.getDistance() > spec_.contact_report_distance) continue;
      ContactPoint c;
      c.a = *a;
      c.b = *b;
      c.p_W = from_bt(pt.getPositionWorldOnB());
      c.n_W = from_bt(pt.m_normalWorldOnB);
      c.depth = std::max(0.0, -static_cast<double>(pt.getDistance()));
      c.impulse = pt.getAppliedImpulse();
      contacts_.push_back(c);
    }
  }
}

void PhysicsWorld::advance_clock() {
  ++step_count_;
  contacts_.clear();
}

RayHit PhysicsWorld::ray_cast(const Vec3& from, const Vec3& to, BodyId ignore) const {
  struct Callback : btCollisionWorld::ClosestRayResultCallback {
    Callback(const btVector3& f, const btVector3& t, int ig) : ClosestRayResultCallback(f, t), ignore(ig) {}
    bool needsCollision(btBroadphaseProxy* proxy) const override {
      const auto* obj = static_cast<const btCollisionObject*>(proxy->m_clientObject);
      if (ignore >= 0 && obj->getUserIndex() == ignore) return false;
      return ClosestRayResultCallback::needsCollision(proxy);
    }
    int ignore;
  };
  Callback cb(to_bt(from), to_bt(to), ignore);
  impl_->world.rayTest(cb.m_rayFromWorld, cb.m_rayToWorld, cb);
  RayHit hit;
  if (!cb.hasHit()) return hit;
  const auto id = body_of(cb.m_collisionObject);
  if (!id) return hit;
  hit.hit = true;
  hit.body = *id;
  hit.distance = cb.m_closestHitFraction * (to - from).norm();
  hit.p_W = from_bt(cb.m_hitPointWorld);
  hit.n_W = from_bt(cb.m_hitNormalWorld);
  return hit;
}

}  // namespace periskin::world
