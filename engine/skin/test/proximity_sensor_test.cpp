// Proximity sensing: distances along receptive-field rays, the cone, D and TTC (paper
// eqs. 1-2) against analytic values, and exact ray entries against ray-marched ground truth.
#include "engine/skin/shape_sdf.h"
#include "engine/skin/proximity_sensor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/rng.h"
#include "engine/skin/shape_queries.h"
#include "engine/skin/taxel_frame.h"
#include "engine/world/physics_world.h"

namespace periskin::skin {
namespace {

SkinLayout one_taxel(const Vec3& p = Vec3::Zero(), const Vec3& n = Vec3::UnitZ()) {
  Taxel t;
  t.id = 0;
  t.p_PT = p;
  t.n_P = n.normalized();
  t.representative = 0;
  return SkinLayout("single", "", 1, {t});
}

world::ShapeSpec sphere(double r) {
  world::ShapeSpec s;
  s.type = world::ShapeType::kSphere;
  s.radius = r;
  return s;
}

Stimulus stimulus(const world::ShapeSpec& shape, const Pose& X_WS, const Vec3& v = Vec3::Zero()) {
  Stimulus s;
  s.body = 7;
  s.name = "ball";
  s.shape = shape;
  s.X_WS = X_WS;
  s.v_WS = v;
  s.bounding_radius = bounding_radius(shape);
  return s;
}

// A kinematic sphere in a physics world moving at constant velocity toward a flat taxel on
// a static slab: reported distance, D and TTC at every step of the approach.
TEST(skin_proximity, SphereApproachingAlongTheNormalInPhysics) {
  world::PhysicsSpec spec;
  world::PhysicsWorld w(spec);
  world::ObjectSpec ball;
  ball.name = "ball";
  ball.shape = sphere(0.03);
  ball.motion = world::Motion::kKinematic;
  ball.stimulus = true;
  const Vec3 p_taxel(0.1, -0.2, 0.5);
  ball.X_WB = make_pose(p_taxel + Vec3(0, 0, 0.25));
  ball.v_WB = Vec3(0, 0, -0.2);
  w.add_object(ball);
  const auto layout = one_taxel();
  ProximitySensor sensor(layout, {});
  const Pose X_WP = make_pose(p_taxel);
  std::vector<Stimulus> stimuli;
  ProximityResult out;
  int seen = 0;
  for (int k = 0; k < 1100; ++k) {
    w.step();
    collect_stimuli(w, {}, stimuli);
    ASSERT_EQ(stimuli.size(), 1u);
    sensor.sense(X_WP, Vec3::Zero(), Vec3::Zero(), stimuli, out);
    const double z = 0.25 - 0.2 * w.time();  // centre height above the taxel
    if (z - 0.03 > 0.2 - 1e-6 || z < 0.03) continue;
    ASSERT_EQ(out.hits.size(), 1u) << "z " << z;
    EXPECT_NEAR(out.hits[0].distance, z - 0.03, 1e-3);
    ASSERT_EQ(out.states.size(), 1u);
    const auto& s = out.states[0];
    EXPECT_NEAR(s.D, z, 1e-3);
    EXPECT_NEAR(s.v_TS_T.z(), -0.2, 1e-9);
    const double ttc = z / 0.2;  // the centre reaches the taxel after z / |v|
    EXPECT_NEAR(s.TTC, ttc, 0.01 * ttc);
    ++seen;
  }
  EXPECT_GT(seen, 800);
}

TEST(skin_proximity, OutsideTheConeOrBehindTheSkinIsNotSeen) {
  const auto layout = one_taxel();
  ProximitySensor sensor(layout, {});  // 50 deg half-angle, 0.2 m
  ProximityResult out;
  const auto ball = sphere(0.01);
  auto sense = [&](const Vec3& c) {
    sensor.sense(Pose::Identity(), Vec3::Zero(), Vec3::Zero(), {stimulus(ball, make_pose(c))}, out);
  };
  const double far = 0.1;
  // 60 degrees off the normal: outside the 50 degree cone, clear of the axial ray.
  sense(far * Vec3(std::sin(M_PI / 3), 0, std::cos(M_PI / 3)));
  EXPECT_TRUE(out.hits.empty());
  EXPECT_TRUE(out.states.empty());
  // 40 degrees: inside the cone (a state) but the single axial ray misses.
  sense(far * Vec3(std::sin(0.7), 0, std::cos(0.7)));
  EXPECT_TRUE(out.hits.empty());
  EXPECT_EQ(out.states.size(), 1u);
  // Behind the skin.
  sense(Vec3(0, 0, -0.05));
  EXPECT_TRUE(out.hits.empty());
  EXPECT_TRUE(out.states.empty());
  // Beyond the range.
  sense(Vec3(0, 0, 0.25));
  EXPECT_TRUE(out.hits.empty());
  EXPECT_TRUE(out.states.empty());
  // A 10-ray cone sees a ball on one of its off-axis rays, which the axial ray misses.
  ProximityOptions o;
  o.rf.rays = 10;
  ProximitySensor cone(layout, o);
  const Vec3 d_T = o.rf.ray_directions()[9];
  const Vec3 d = taxel_pose(Vec3::Zero(), Vec3::UnitZ()).linear() * d_T;  // in P
  EXPECT_NEAR(std::acos(d_T.z()), o.rf.half_angle, 1e-12);  // the last ray is on the rim
  cone.sense(Pose::Identity(), Vec3::Zero(), Vec3::Zero(), {stimulus(sphere(0.01), make_pose(far * d))}, out);
  ASSERT_EQ(out.hits.size(), 1u);
  EXPECT_NEAR(out.hits[0].distance, far - 0.01, 1e-12);
  sensor.sense(Pose::Identity(), Vec3::Zero(), Vec3::Zero(), {stimulus(sphere(0.01), make_pose(far * d))}, out);
  EXPECT_TRUE(out.hits.empty());
}

// Oblique straight-line motion, a tilted taxel on a moved part: p_TS, v_TS_T, D and TTC
// against values computed independently (projection of v on d, eq. 2's first form).
TEST(skin_proximity, DAndTtcForObliqueMotionMatchTheAnalyticValues) {
  const Vec3 n = Vec3(0.3, -0.2, 1.0).normalized();
  const auto layout = one_taxel(Vec3(0.01, 0.02, 0.0), n);
  ProximitySensor sensor(layout, {});
  const Pose X_WP = make_pose(Vec3(0.4, 0.1, 0.8), rotation_from_rpy(Vec3(0.3, -0.5, 1.2)));
  const Pose X_WT = X_WP * taxel_pose(layout.taxels()[0].p_PT, n);
  const Vec3 v_W = X_WT.linear() * Vec3(0.05, -0.02, -0.15);
  const Vec3 start_W = X_WT * Vec3(-0.03, 0.04, 0.19);
  ProximityResult out;
  int checked = 0;
  for (double t = 0.0; t < 1.2; t += 0.02) {
    const Vec3 c_W = start_W + v_W * t;
    sensor.sense(X_WP, Vec3::Zero(), Vec3::Zero(), {stimulus(sphere(0.02), make_pose(c_W), v_W)}, out);
    const Vec3 d_T = X_WT.inverse() * c_W;
    if (!(d_T.z() > 0 && d_T.norm() <= 0.2 && d_T.z() >= d_T.norm() * std::cos(50 * M_PI / 180))) continue;
    ASSERT_EQ(out.states.size(), 1u) << t;
    const auto& s = out.states[0];
    EXPECT_LT((s.p_TS - d_T).norm(), 1e-9);
    const Vec3 v_T = X_WT.linear().transpose() * v_W;
    EXPECT_LT((s.v_TS_T - v_T).norm(), 1e-12);
    EXPECT_NEAR(s.D, d_T.norm(), 1e-3);
    const Vec3 v_d = v_T.dot(d_T.normalized()) * d_T.normalized();
    const double ttc = -(d_T.dot(v_T) > 0 ? 1.0 : -1.0) * d_T.norm() / v_d.norm();
    EXPECT_NEAR(s.TTC, ttc, 0.01 * std::abs(ttc));
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(skin_proximity, MovingSkinGivesRelativeVelocityAndNearestPoint) {
  const auto layout = one_taxel();
  ProximityOptions o;
  o.point = StimulusPoint::kNearest;
  ProximitySensor sensor(layout, o);
  ProximityResult out;
  // Skin moving up at 0.1 m/s, ball at rest 0.1 m above: relative approach at 0.1 m/s.
  sensor.sense(Pose::Identity(), Vec3(0, 0, 0.1), Vec3::Zero(),
               {stimulus(sphere(0.03), make_pose(Vec3(0, 0, 0.1)))}, out);
  ASSERT_EQ(out.states.size(), 1u);
  EXPECT_NEAR(out.states[0].p_TS.z(), 0.07, 1e-12);  // nearest point of the ball
  EXPECT_NEAR(out.states[0].v_TS_T.z(), -0.1, 1e-12);
  EXPECT_NEAR(out.states[0].TTC, 0.7, 1e-9);
}

// Ray-marched first hit along o + t d in [0, t_max], or +inf (engine/skin/shape_sdf.h,
// independent of the analytic code).
double march(const world::ShapeSpec& s, const Pose& X_WS, const Vec3& o_W, const Vec3& d_W, double t_max) {
  return march_ray(s, X_WS, o_W, d_W, t_max, 1e-8, 200000);
}

Mat3 random_rotation(core::RngStream& rng) {
  Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  return q.normalized().toRotationMatrix();
}

// 1000 seeded cases; `states` switches the culling path (wide field cones vs ray cones).
void oblique_cases(world::ShapeType type, int* hits_out, bool states = false) {
  core::RngStream rng(20161, std::string("oblique/") + world::to_string(type));
  ProximityOptions o;
  o.rf.rays = 10;
  o.states = states;
  int hits = 0;
  for (int c = 0; c < 1000; ++c) {
    // A random taxel on a random part pose.
    const Vec3 n = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
    const auto layout = one_taxel(Vec3(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), 0), n);
    ProximitySensor sensor(layout, o);
    const Pose X_WP = make_pose(Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1)), random_rotation(rng));
    const Pose X_WT = X_WP * taxel_pose(layout.taxels()[0].p_PT, n);
    world::ShapeSpec s;
    s.type = type;
    s.radius = rng.uniform(0.01, 0.05);
    s.length = rng.uniform(0.02, 0.15);
    s.size = Vec3(rng.uniform(0.01, 0.1), rng.uniform(0.01, 0.1), rng.uniform(0.01, 0.1));
    // Centre somewhere in or near the field, approaching obliquely.
    const double polar = rng.uniform(0.0, 1.0);
    const double az = rng.uniform(0.0, 2 * M_PI);
    const double r = rng.uniform(0.04, 0.25);
    const Vec3 c_T = r * Vec3(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az), std::cos(polar));
    const Pose X_WS = make_pose(X_WT * c_T, random_rotation(rng));
    ProximityResult out;
    sensor.sense(X_WP, Vec3::Zero(), Vec3::Zero(), {stimulus(s, X_WS)}, out);
    double truth = std::numeric_limits<double>::infinity();
    for (const auto& d_T : o.rf.ray_directions()) {
      truth = std::min(truth, march(s, X_WS, X_WT.translation(), X_WT.linear() * d_T, o.rf.range));
    }
    if (!std::isfinite(truth)) {
      EXPECT_TRUE(out.hits.empty()) << "case " << c << " reported " << out.hits[0].distance;
      continue;
    }
    ASSERT_EQ(out.hits.size(), 1u) << "case " << c << " truth " << truth;
    EXPECT_NEAR(out.hits[0].distance, truth, 1e-3) << "case " << c;
    ++hits;
  }
  *hits_out = hits;
}

TEST(skin_proximity, BoxApproachingObliquelyMatchesRayMarching) {
  int hits = 0;
  oblique_cases(world::ShapeType::kBox, &hits);
  EXPECT_GT(hits, 200);
}

TEST(skin_proximity, CylinderApproachingObliquelyMatchesRayMarching) {
  int hits = 0;
  oblique_cases(world::ShapeType::kCylinder, &hits);
  EXPECT_GT(hits, 200);
}

TEST(skin_proximity, CapsuleAndSphereMatchRayMarching) {
  int hits = 0;
  oblique_cases(world::ShapeType::kCapsule, &hits);
  EXPECT_GT(hits, 200);
  oblique_cases(world::ShapeType::kSphere, &hits);
  EXPECT_GT(hits, 200);
}

TEST(skin_proximity, CullingWithStimulusStatesKeepsEveryHit) {
  for (auto type : {world::ShapeType::kBox, world::ShapeType::kCylinder, world::ShapeType::kCapsule}) {
    int hits = 0;
    oblique_cases(type, &hits, true);
    EXPECT_GT(hits, 200);
  }
}

TEST(skin_shape_queries, ClosestPointAndInside) {
  world::ShapeSpec box;
  box.type = world::ShapeType::kBox;
  box.size = Vec3(0.2, 0.4, 0.6);
  EXPECT_TRUE(closest_point(box, Vec3(1, 0, 0)).isApprox(Vec3(0.1, 0, 0)));
  EXPECT_EQ(*ray_entry(box, Vec3(0, 0, 0), Vec3::UnitX(), 1.0), 0.0);  // inside
  EXPECT_NEAR(*ray_entry(box, Vec3(-1, 0, 0), Vec3::UnitX(), 2.0), 0.9, 1e-15);
  EXPECT_FALSE(ray_entry(box, Vec3(-1, 0, 0), -Vec3::UnitX(), 2.0));
  EXPECT_FALSE(ray_entry(box, Vec3(-1, 0, 0), Vec3::UnitX(), 0.5));  // beyond t_max
}

}  // namespace
}  // namespace periskin::skin

namespace periskin::skin {
namespace {

// Culling never loses anything: a skin on a cylinder (normals spread around), random
// stimuli of every shape around it, against a brute-force evaluation of every taxel, ray
// and stimulus without any culling.
TEST(skin_proximity, CullingMatchesBruteForceOnACylinderSkin) {
  std::vector<Taxel> taxels;
  for (int z = 0; z < 30; ++z) {
    for (int a = 0; a < 36; ++a) {
      Taxel t;
      t.id = static_cast<int>(taxels.size());
      const double phi = 2 * M_PI * a / 36;
      t.n_P = Vec3(std::cos(phi), std::sin(phi), 0);
      t.p_PT = 0.04 * t.n_P + Vec3(0, 0, -0.1 + z * 0.0065);
      taxels.push_back(t);
    }
  }
  const SkinLayout layout("cyl", "", static_cast<int>(taxels.size()), taxels);
  core::RngStream rng(7, "brute");
  for (int rays : {1, 10}) {
    ProximityOptions o;
    o.rf.rays = rays;
    ProximitySensor sensor(layout, o);
    const auto dirs = o.rf.ray_directions();
    int total_hits = 0, total_states = 0;
    for (int c = 0; c < 40; ++c) {
      std::vector<Stimulus> stimuli;
      for (int k = 0; k < 5; ++k) {
        world::ShapeSpec s;
        s.type = static_cast<world::ShapeType>(k % 4);
        s.radius = rng.uniform(0.01, 0.04);
        s.length = rng.uniform(0.02, 0.1);
        s.size = Vec3(rng.uniform(0.01, 0.08), rng.uniform(0.01, 0.08), rng.uniform(0.01, 0.08));
        const Vec3 c_P(rng.uniform(-0.25, 0.25), rng.uniform(-0.25, 0.25), rng.uniform(-0.3, 0.3));
        stimuli.push_back(stimulus(s, make_pose(c_P, random_rotation(rng))));
      }
      ProximityResult out;
      sensor.sense(Pose::Identity(), Vec3::Zero(), Vec3::Zero(), stimuli, out);
      std::vector<TaxelHit> want;
      int want_states = 0;
      for (const auto& t : layout.taxels()) {
        const Pose X_PT = taxel_pose(t.p_PT, t.n_P);
        TaxelHit best{t.id, -1, std::numeric_limits<double>::infinity()};
        for (size_t k = 0; k < stimuli.size(); ++k) {
          const Pose X_SP = stimuli[k].X_WS.inverse();
          double t_min = std::numeric_limits<double>::infinity();
          for (const auto& d : dirs) {
            if (auto h = ray_entry(stimuli[k].shape, X_SP * t.p_PT, X_SP.linear() * (X_PT.linear() * d), o.rf.range))
              t_min = std::min(t_min, *h);
          }
          if (t_min < best.distance) best = {t.id, static_cast<int>(k), t_min};
          if (std::isfinite(t_min) || o.rf.contains(X_PT.inverse() * stimuli[k].X_WS.translation())) ++want_states;
        }
        if (best.stimulus >= 0) want.push_back(best);
      }
      ASSERT_EQ(out.hits.size(), want.size()) << "case " << c;
      for (size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(out.hits[i].taxel, want[i].taxel);
        EXPECT_EQ(out.hits[i].stimulus, want[i].stimulus);
        EXPECT_NEAR(out.hits[i].distance, want[i].distance, 1e-12);
      }
      EXPECT_EQ(static_cast<int>(out.states.size()), want_states) << "case " << c;
      total_hits += static_cast<int>(want.size());
      total_states += want_states;
    }
    EXPECT_GT(total_hits, 500) << rays;
    EXPECT_GT(total_states, 1000) << rays;
  }
}

}  // namespace
}  // namespace periskin::skin
