// periskin bench engine: step rate of an empty world and of 100 falling bodies through the
// runner, each against raw Bullet stepping the same scene in the same run; and the bus's
// cost per message against a plain std::vector hand-over of the same struct.
#ifndef BT_USE_DOUBLE_PRECISION
#define BT_USE_DOUBLE_PRECISION  // libbullet *-float64
#endif
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include "engine/bus/bus.h"
#include "engine/bus/msgs/object_event.h"
#include "engine/runner/simulation.h"
#include "tools/bench/bench_registry.h"

namespace periskin::bench {
namespace {

world::WorldSpec falling_world(int bodies) {
  world::WorldSpec w;
  w.name = "bench";
  w.file = "bench.yaml";
  world::ObjectSpec floor;
  floor.name = "floor";
  floor.shape.type = world::ShapeType::kBox;
  floor.shape.size = Vec3(20, 20, 0.1);
  floor.motion = world::Motion::kStatic;
  floor.X_WB = make_pose(Vec3(0, 0, -0.05));
  if (bodies > 0) w.objects.push_back(floor);
  for (int i = 0; i < bodies; ++i) {
    world::ObjectSpec s;
    s.name = "s" + std::to_string(i);
    s.shape.radius = 0.05;
    s.mass = 0.1;
    s.X_WB = make_pose(Vec3((i % 10) * 0.3 - 1.5, (i / 10) * 0.3 - 1.5, 0.5 + 0.01 * i));
    w.objects.push_back(s);
  }
  return w;
}

// The same scene in a bare btMultiBodyDynamicsWorld, stepped the same way. Returns the
// wall time of `steps` steps.
double raw_bullet_seconds(int bodies, int steps) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.81));
  world.getSolverInfo().m_numIterations = world::PhysicsSpec{}.solver_iterations;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> rigid;
  std::vector<std::unique_ptr<btDefaultMotionState>> states;
  auto add = [&](btCollisionShape* shape, double mass, const btVector3& p) {
    shapes.emplace_back(shape);
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    states.push_back(std::make_unique<btDefaultMotionState>(btTransform(btQuaternion::getIdentity(), p)));
    btRigidBody::btRigidBodyConstructionInfo ci(mass, states.back().get(), shape, inertia);
    ci.m_friction = 0.5;
    rigid.push_back(std::make_unique<btRigidBody>(ci));
    rigid.back()->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(rigid.back().get());
  };
  if (bodies > 0) {
    auto* box = new btBoxShape(btVector3(10, 10, 0.05));
    box->setMargin(0.0005);
    add(box, 0.0, btVector3(0, 0, -0.05));
  }
  for (int i = 0; i < bodies; ++i) {
    add(new btSphereShape(0.05), 0.1, btVector3((i % 10) * 0.3 - 1.5, (i / 10) * 0.3 - 1.5, 0.5 + 0.01 * i));
  }
  const auto t = time_repeated(1, [&] {
    for (int k = 0; k < steps * 2; ++k) world.stepSimulation(0.0005, 0, 0.0005);
  });
  for (auto& r : rigid) world.removeRigidBody(r.get());
  return t.median_s;
}

double periskin_seconds(int bodies, int steps) {
  runner::Simulation sim(falling_world(bodies), "/tmp");
  return time_repeated(1, [&] {
           for (int k = 0; k < steps; ++k) sim.step();
         }).median_s;
}

nlohmann::json engine_bench(const BenchOptions& opt) {
  const int repeats = 5;
  nlohmann::json j;
  for (const int bodies : {0, 100}) {
    const int steps = std::max(50, static_cast<int>((bodies ? 1500 : 20000) * opt.scale));
    // Interleaved, so that load from elsewhere on the machine hits both alike.
    std::vector<double> t_ours, t_raw;
    for (int r = 0; r < repeats; ++r) {
      t_ours.push_back(periskin_seconds(bodies, steps));
      t_raw.push_back(raw_bullet_seconds(bodies, steps));
    }
    std::sort(t_ours.begin(), t_ours.end());
    std::sort(t_raw.begin(), t_raw.end());
    const double ours = steps / t_ours[repeats / 2];
    const double raw = steps / t_raw[repeats / 2];
    const std::string key = bodies == 0 ? "empty_world" : "falling_bodies_100";
    j[key] = {{"steps_per_s", ours},
              {"realtime_factor", ours * 0.001},
              {"baseline_raw_bullet_steps_per_s", raw},
              {"ratio_to_baseline", ours / raw},
              {"time_step_s", 0.001},
              {"substeps", 2},
              {"steps", steps},
              {"repeats", repeats}};
  }
  // Bus: publish + take of one small message with one subscriber.
  const int n = std::max(10000, static_cast<int>(1000000 * opt.scale));
  bus::Bus bus;
  auto pub = bus.advertise<msgs::ObjectEvent>("bench");
  auto sub = bus.subscribe<msgs::ObjectEvent>("bench");
  size_t received = 0;
  const auto tb = time_repeated(repeats, [&] {
    for (int i = 0; i < n; i += 100) {
      for (int k = 0; k < 100; ++k) pub.publish({"ball", "released", Vec3(i, k, 0)});
      received += sub.take().size();
    }
  });
  std::vector<msgs::ObjectEvent> plain;
  size_t plain_received = 0;
  const auto tp = time_repeated(repeats, [&] {
    for (int i = 0; i < n; i += 100) {
      for (int k = 0; k < 100; ++k) plain.push_back({"ball", "released", Vec3(i, k, 0)});
      std::vector<msgs::ObjectEvent> taken;
      taken.swap(plain);
      plain_received += taken.size();
    }
  });
  j["bus"] = {{"ns_per_message", tb.median_s / n * 1e9},
              {"baseline_vector_ns_per_message", tp.median_s / n * 1e9},
              {"ratio_to_baseline", tb.median_s / tp.median_s},
              {"messages", n},
              {"received_check", received == static_cast<size_t>(n) * repeats}};
  return j;
}

PERISKIN_BENCH("engine", "step rate (empty world, 100 falling bodies) and bus cost per message",
               engine_bench);

}  // namespace
}  // namespace periskin::bench
