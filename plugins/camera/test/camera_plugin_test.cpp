// The camera plugin in worlds with robots/icub: topics, intrinsics from cameras.yaml and
// overrides, poses that follow the eyes, stereo baseline, a sphere where the pinhole model
// puts it, the robot's own hand where its kinematics puts it (checked against Bullet ray
// casts), and parameter errors.
#include <gtest/gtest.h>

#include "engine/bus/msgs/image.h"
#include "engine/core/error.h"
#include "engine/core/rng.h"
#include "engine/render/camera_intrinsics.h"
#include "engine/robot/sim_robot.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "tests/support/test_paths.h"

namespace periskin::test {
namespace {

world::WorldSpec icub_world(const std::map<std::string, double>& joints, YAML::Node params,
                            double rate_hz = 0) {
  world::WorldSpec w;
  w.name = "camera_test";
  w.file = source_dir() / "worlds/camera_test.yaml";  // relative paths resolve in worlds/
  world::RobotSpec r;
  r.name = "icub";
  r.urdf = source_dir() / "robots/icub/icub.urdf";
  r.initial_joints = joints;
  w.robots.push_back(r);
  world::PluginSpec p;
  p.type = "camera";
  p.name = "camera";
  p.rate_hz = rate_hz;
  p.params = params;
  w.plugins.push_back(p);
  return w;
}

render::CameraIntrinsics intrinsics_of(const msgs::Image& m) {
  render::CameraIntrinsics k;
  k.width = m.intrinsics.width;
  k.height = m.intrinsics.height;
  k.fx = m.intrinsics.fx;
  k.fy = m.intrinsics.fy;
  k.cx = m.intrinsics.cx;
  k.cy = m.intrinsics.cy;
  return k;
}

Pose X_WC_of(const msgs::Image& m) { return make_pose(m.p_WC, m.q_WC.toRotationMatrix()); }

struct Blob {
  double area = 0, u = 0, v = 0;
};

// Pixels where `pred(rgb)` holds.
template <class Pred>
Blob blob(const msgs::Image& m, Pred pred) {
  Blob b;
  for (int j = 0; j < m.height; ++j) {
    for (int i = 0; i < m.width; ++i) {
      if (pred(m.rgb_at(i, j))) {
        b.area += 1;
        b.u += i + 0.5;
        b.v += j + 0.5;
      }
    }
  }
  if (b.area > 0) {
    b.u /= b.area;
    b.v /= b.area;
  }
  return b;
}

TEST(CameraPlugin, PublishesStereoColourAndDepthAtThirtyHertz) {
  runner::Simulation sim(icub_world({}, YAML::Node(YAML::NodeType::Map)), "/tmp/periskin_camera_test");
  auto left = sim.bus().subscribe<msgs::Image>("camera/left/image");
  auto right = sim.bus().subscribe<msgs::Image>("camera/right/image");
  auto depth = sim.bus().subscribe<msgs::Image>("camera/left/depth");
  for (int k = 0; k < 1000; ++k) sim.step();
  const auto l = left.take(), r = right.take(), d = depth.take();
  ASSERT_EQ(l.size(), 30u);  // 30 Hz over 1 s of sim time (steps 0, 34, 67, ...)
  ASSERT_EQ(r.size(), 30u);
  ASSERT_EQ(d.size(), 30u);
  const msgs::Image& m = *l.back();
  EXPECT_EQ(m.encoding, "rgb8");
  EXPECT_EQ(m.width, 320);
  EXPECT_EQ(m.height, 240);
  EXPECT_EQ(m.step, 960);
  EXPECT_EQ(m.data.size(), 960u * 240u);
  EXPECT_DOUBLE_EQ(m.intrinsics.fx, 257.34);
  EXPECT_DOUBLE_EQ(m.intrinsics.cx, 160.0);
  EXPECT_EQ(m.frame, "l_eye");
  EXPECT_EQ(m.frame_index, 29);
  EXPECT_EQ(d.back()->encoding, "32FC1");
  EXPECT_EQ(d.back()->data.size(), 320u * 240u * 4u);
  // Same stamp for the pair; the eyes are the optical frames; baseline 0.068 m along +x_C.
  EXPECT_EQ(l.back().stamp.step, r.back().stamp.step);
  const Pose X_WL = X_WC_of(*l.back()), X_WR = X_WC_of(*r.back());
  EXPECT_TRUE(X_WL.isApprox(sim.world().frame_pose("icub", "l_eye"), 1e-9));
  const Vec3 p_LR = X_WL.inverse() * X_WR.translation();
  EXPECT_NEAR(p_LR.x(), 0.068, 1e-4);
  EXPECT_NEAR(p_LR.y(), 0.0, 1e-4);
  EXPECT_NEAR(p_LR.z(), 0.0, 1e-4);
  // JSON round trip (recordings).
  const nlohmann::json j = m;
  EXPECT_TRUE(j.contains("data_base64"));
  const msgs::Image back = j.get<msgs::Image>();
  EXPECT_EQ(back.data, m.data);
  EXPECT_TRUE(back.q_WC.isApprox(m.q_WC));
  const auto s = sim.summary()["plugins"]["camera"];
  EXPECT_EQ(s["renders"].get<int>(), 30);
}

TEST(CameraPlugin, WorldRateAndIntrinsicOverrides) {
  YAML::Node params = YAML::Load("{cameras: [right], width: 160, height: 120, fx: 100, fy: 100, "
                                 "cx: 80, cy: 60, depth: false}");
  runner::Simulation sim(icub_world({}, params, 10.0), "/tmp/periskin_camera_test");
  auto right = sim.bus().subscribe<msgs::Image>("camera/right/image");
  for (int k = 0; k < 1000; ++k) sim.step();
  const auto r = right.take();
  ASSERT_EQ(r.size(), 10u);
  EXPECT_EQ(r.back()->width, 160);
  EXPECT_DOUBLE_EQ(r.back()->intrinsics.fx, 100);
  EXPECT_EQ(r.back()->data.size(), 160u * 120u * 3u);
  EXPECT_EQ(sim.bus().find("camera/left/image"), nullptr);
  EXPECT_EQ(sim.bus().find("camera/right/depth"), nullptr);
}

TEST(CameraPlugin, SphereAppearsWhereThePinholeModelPutsIt) {
  world::WorldSpec spec = icub_world({{"neck_pitch", -0.2}, {"l_eye_pan_joint", 0.1}},
                                     YAML::Load("{lighting: false}"));
  // The sphere 0.4 m in front of the left eye, off its axis; positions from kinematics.
  runner::Simulation probe(spec, "/tmp/periskin_camera_test");
  const Pose X_WC = probe.world().frame_pose("icub", "l_eye");
  const Vec3 p_C(0.04, -0.03, 0.4);
  world::ObjectSpec ball;
  ball.name = "ball";
  ball.shape.radius = 0.02;
  ball.motion = world::Motion::kStatic;
  ball.X_WB = make_pose(X_WC * p_C);
  ball.rgba = Eigen::Vector4d(1, 0, 0, 1);
  spec.objects.push_back(ball);
  runner::Simulation sim(spec, "/tmp/periskin_camera_test");
  auto left = sim.bus().subscribe<msgs::Image>("camera/left/image");
  auto depth = sim.bus().subscribe<msgs::Image>("camera/left/depth");
  sim.step();
  const auto l = left.take();
  ASSERT_EQ(l.size(), 1u);
  const msgs::Image& m = *l.back();
  // The published pose is the eye's after the step (joints held: it barely moved).
  const Pose X_WC_msg = X_WC_of(m);
  EXPECT_LT((X_WC_msg.translation() - X_WC.translation()).norm(), 1e-4);
  const Vec3 p_C_msg = X_WC_msg.inverse() * ball.X_WB.translation();
  const Eigen::Vector2d uv = intrinsics_of(m).project(p_C_msg);
  const Blob b = blob(m, [](const std::uint8_t* p) { return p[0] > 200 && p[1] < 30 && p[2] < 30; });
  ASSERT_GT(b.area, 100);
  EXPECT_NEAR(b.u, uv.x(), 1.0);
  EXPECT_NEAR(b.v, uv.y(), 1.0);
  EXPECT_NEAR(std::sqrt(b.area / M_PI), 257.34 * 0.02 / p_C_msg.norm(), 1.0);
  // Depth at the centre pixel: the sphere's near surface along that ray.
  const auto d = depth.take();
  ASSERT_EQ(d.size(), 1u);
  const int i = static_cast<int>(uv.x()), j = static_cast<int>(uv.y());
  const Vec3 ray = intrinsics_of(m).unproject(i + 0.5, j + 0.5, 1.0);
  const double bq = -2 * ray.dot(p_C_msg), aq = ray.squaredNorm();
  const double cq = p_C_msg.squaredNorm() - 0.02 * 0.02;
  const double z_true = (-bq - std::sqrt(bq * bq - 4 * aq * cq)) / (2 * aq);
  EXPECT_NEAR(d.back()->depth_at(i, j), z_true, 5e-4);
}

// A pose with the left hand in front of the eyes (found with the kinematics: the palm is
// ~0.25 m from the left eye, near the image centre).
const std::map<std::string, double> kHandInView = {
    {"l_shoulder_pitch", -1.2}, {"l_shoulder_roll", 0.35}, {"l_shoulder_yaw", 0.6},
    {"l_elbow", 1.5},           {"neck_pitch", -0.4},      {"eyes_tilt", -0.2},
    {"l_eye_pan_joint", 0.15}};

TEST(CameraPlugin, OwnHandAppearsWhereTheKinematicsProjectsIt) {
  auto run_once = [&](YAML::Node params, runner::Simulation** keep = nullptr) {
    auto* sim = new runner::Simulation(icub_world(kHandInView, params), "/tmp/periskin_camera_test");
    auto img = sim->bus().subscribe<msgs::Image>("camera/left/image");
    auto dep = sim->bus().subscribe<msgs::Image>("camera/left/depth");
    sim->step();
    auto out = std::make_pair(img.take().back(), dep.take().back());
    if (keep) {
      *keep = sim;
    } else {
      delete sim;
    }
    return out;
  };
  runner::Simulation* sim = nullptr;
  const auto [with_hand, depth] = run_once(YAML::Node(YAML::NodeType::Map), &sim);
  std::unique_ptr<runner::Simulation> owner(sim);
  const auto [without_hand, depth_without] =
      run_once(YAML::Load("{hidden: [icub/l_hand, icub/l_hand_index]}"));
  const render::CameraIntrinsics k = intrinsics_of(*with_hand);
  const Pose X_WC = X_WC_of(*with_hand);
  // Where the kinematics puts the palm centre (hand frame: palm box x -0.05..0.005, y +-0.03,
  // z 0..0.03 for the left hand).
  const Pose X_WH = sim->world().frame_pose("icub", "l_hand_dh_frame");
  const Vec3 p_C = X_WC.inverse() * (X_WH * Vec3(-0.0225, 0, 0.015));
  ASSERT_GT(p_C.z(), 0.1);
  const Eigen::Vector2d uv = k.project(p_C);
  ASSERT_GT(uv.x(), 20);
  ASSERT_LT(uv.x(), 300);
  ASSERT_GT(uv.y(), 20);
  ASSERT_LT(uv.y(), 220);
  // The hand's pixels: those that change when the hand is hidden. Their centroid lies near
  // the projected palm centre (the palm plus its fingers; within a few pixels).
  Blob hand;
  for (int j = 0; j < k.height; ++j) {
    for (int i = 0; i < k.width; ++i) {
      if (std::memcmp(with_hand->rgb_at(i, j), without_hand->rgb_at(i, j), 3) != 0) {
        hand.area += 1;
        hand.u += i + 0.5;
        hand.v += j + 0.5;
      }
    }
  }
  ASSERT_GT(hand.area, 200) << "hand not visible";
  hand.u /= hand.area;
  hand.v /= hand.area;
  std::cout << "hand: " << hand.area << " px, centroid (" << hand.u << ", " << hand.v
            << "), projected palm centre (" << uv.x() << ", " << uv.y() << "), z " << p_C.z()
            << " m\n";
  const int i = static_cast<int>(uv.x()), j = static_cast<int>(uv.y());
  EXPECT_NE(std::memcmp(with_hand->rgb_at(i, j), without_hand->rgb_at(i, j), 3), 0)
      << "the projected palm centre is a hand pixel";
  EXPECT_LT(std::hypot(hand.u - uv.x(), hand.v - uv.y()), 25.0);
  // Depth there: the hand's surface, as Bullet's ray cast against the collision primitives
  // (the same primitives; 1 mm collision margin) finds it.
  const Vec3 dir_W = X_WC.linear() * k.unproject(i + 0.5, j + 0.5, 1.0);
  const world::RayHit hit = sim->world().ray_cast(X_WC.translation(), X_WC.translation() + 2.0 * dir_W);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(sim->world().info(hit.body).name, "icub/l_hand");
  const double z_hit = (X_WC.inverse() * hit.p_W).z();
  EXPECT_NEAR(depth->depth_at(i, j), z_hit, 2.5e-3);
  EXPECT_GT(depth_without->depth_at(i, j) == 0 ? 1e9 : depth_without->depth_at(i, j), z_hit + 0.01);
}

// The point closest to two rays (midpoint of their common perpendicular).
Vec3 triangulate(const Vec3& o1, const Vec3& d1, const Vec3& o2, const Vec3& d2) {
  const Vec3 w = o1 - o2;
  const double a = d1.dot(d1), b = d1.dot(d2), c = d2.dot(d2), d = d1.dot(w), e = d2.dot(w);
  const double den = a * c - b * b;
  const double s = (b * e - c * d) / den, t = (a * e - b * d) / den;
  return 0.5 * ((o1 + s * d1) + (o2 + t * d2));
}

TEST(CameraPlugin, StereoTriangulationOfAMarkerThroughTheIcubEyes) {
  // A 1 cm red marker at 0.25-0.6 m from the eyes (verged eyes: general two-ray
  // triangulation with the published intrinsics and X_WC of both images).
  const std::map<std::string, double> joints = {{"neck_pitch", -0.2}, {"l_eye_pan_joint", 0.05},
                                                {"r_eye_pan_joint", -0.05}};
  runner::Simulation probe(icub_world(joints, YAML::Node(YAML::NodeType::Map)), "/tmp/periskin_camera_test");
  const Pose X_WL0 = probe.world().frame_pose("icub", "l_eye");
  const Pose X_WR0 = probe.world().frame_pose("icub", "r_eye");
  const Vec3 mid = 0.5 * (X_WL0.translation() + X_WR0.translation());
  const Mat3 R = X_WL0.linear();
  core::RngStream rng(3, "camera_test/markers");
  std::vector<double> errors;
  for (int n = 0; n < 12; ++n) {
    const double range = 0.25 + 0.35 * n / 11.0;
    const Vec3 p_W = mid + R * Vec3(rng.uniform(-0.3, 0.3) * range, rng.uniform(-0.25, 0.25) * range, range);
    world::WorldSpec spec = icub_world(joints, YAML::Load("{lighting: false}"));
    world::ObjectSpec m;
    m.name = "marker";
    m.shape.radius = 0.005;
    m.motion = world::Motion::kStatic;
    m.X_WB = make_pose(p_W);
    m.rgba = Eigen::Vector4d(1, 0, 0, 1);
    spec.objects.push_back(m);
    runner::Simulation sim(spec, "/tmp/periskin_camera_test");
    auto l = sim.bus().subscribe<msgs::Image>("camera/left/image");
    auto r = sim.bus().subscribe<msgs::Image>("camera/right/image");
    sim.step();
    const auto li = l.take().back(), ri = r.take().back();
    auto red = [](const std::uint8_t* p) { return p[0] > 200 && p[1] < 30 && p[2] < 30; };
    const Blob bl = blob(*li, red), br = blob(*ri, red);
    ASSERT_GT(bl.area, 3) << "marker " << n;
    ASSERT_GT(br.area, 3) << "marker " << n;
    const Pose X_WCl = X_WC_of(*li), X_WCr = X_WC_of(*ri);
    const Vec3 dl = X_WCl.linear() * intrinsics_of(*li).unproject(bl.u, bl.v, 1.0);
    const Vec3 dr = X_WCr.linear() * intrinsics_of(*ri).unproject(br.u, br.v, 1.0);
    const Vec3 est = triangulate(X_WCl.translation(), dl, X_WCr.translation(), dr);
    errors.push_back((est - p_W).norm());
    EXPECT_LT(errors.back(), 0.01) << "marker at " << range << " m";
  }
  std::sort(errors.begin(), errors.end());
  std::cout << "stereo triangulation error over " << errors.size() << " markers at 0.25-0.6 m: median "
            << errors[errors.size() / 2] * 1e3 << " mm, max " << errors.back() * 1e3 << " mm\n";
}

TEST(CameraPlugin, BadParametersAreLocatedErrors) {
  auto fails = [](YAML::Node params, const std::string& needle) {
    try {
      runner::Simulation sim(icub_world({}, params), "/tmp/periskin_camera_test");
      ADD_FAILURE() << "no error";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  fails(YAML::Load("{robot: nao}"), "robot");
  fails(YAML::Load("{cameras: [middle]}"), "middle");
  fails(YAML::Load("{camera_file: missing.yaml}"), "missing.yaml");
  fails(YAML::Load("{near_clip: 5, far_clip: 1}"), "far_clip");
  fails(YAML::Load("{exposure: 3}"), "exposure");
}

}  // namespace
}  // namespace periskin::test
