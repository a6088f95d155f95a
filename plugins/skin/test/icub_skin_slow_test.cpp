// The skin plugin on robots/icub with its generated skin (robots/icub/skin/): a kinematic
// sphere approaches the left forearm along a taxel's normal — that taxel sees it at the true
// distance (within 1 mm) at every skin update — then presses onto the skin: pressure rises
// on the taxels under it and only there (no other part), and one contact event is centred
// within one taxel pitch (6.5 mm) of the pressed point; the same for a dynamic ball resting
// on a taxel (gravity along its -normal); and worlds/icub_skin.yaml runs. The arm holds its
// pose with its joint motors (a fully locked chain would be static, and Bullet does not
// collide kinematic with static bodies).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/skin_pressure.h"
#include "engine/bus/msgs/skin_proximity.h"
#include "engine/robot/sim_robot.h"
#include "engine/runner/simulation.h"
#include "engine/skin/skin_layout.h"
#include "engine/world/world_file.h"
#include "tests/support/test_paths.h"

namespace periskin {
namespace {

constexpr double kPitch = 0.0065;
constexpr double kRadius = 0.02;   // ball, m
constexpr double kSpeed = 0.2;     // approach speed, m/s
constexpr double kStart = 0.15;    // start gap between ball and taxel, m
constexpr double kDepth = 0.0001;  // press depth, m

// The robot with the left-arm skin parts and a ball: kinematic, or dynamic (mass 0.1 kg) at
// `ball_at` under `gravity`.
std::filesystem::path write_world(const std::string& ball = "    motion: kinematic\n",
                                  const std::string& gravity = "[0, 0, -9.81]") {
  const auto dir = std::filesystem::temp_directory_path() / "periskin_skin_icub";
  std::filesystem::create_directories(dir);
  const auto src = test::source_dir();
  std::ofstream(dir / "w.yaml")
      << "duration: 1.0\nphysics: {time_step: 0.001, substeps: 2, gravity: " << gravity << "}\n"
      << "robots:\n  - name: icub\n    urdf: " << (src / "robots/icub/icub.urdf").string() << "\n"
      << "    control: motor\n"
      << "    initial_joints: {l_shoulder_pitch: -0.5236, l_shoulder_roll: 0.5236, l_elbow: 1.2}\n"
      << "    locked_joints: [torso_pitch, torso_roll, torso_yaw]\n"
      << "objects:\n  - name: ball\n    sphere: {radius: " << kRadius << "}\n" << ball
      << "    stimulus: true\n"
      << "plugins:\n  - type: skin\n    params:\n      parts:\n"
      << "        l_forearm: {layout: " << (src / "robots/icub/skin/left_forearm.txt").string()
      << ", frame: icub/l_forearm_dh_frame}\n"
      << "        l_upper_arm: {layout: " << (src / "robots/icub/skin/left_upper_arm.txt").string()
      << ", frame: icub/l_upper_arm}\n"
      << "        l_hand: {layout: " << (src / "robots/icub/skin/left_hand.txt").string()
      << ", frame: icub/l_hand_dh_frame}\n";
  return dir;
}

TEST(skin_icub, SphereApproachesThenPressesTheForearm) {
  const auto dir = write_world();
  runner::Simulation sim(world::load_world_file(dir / "w.yaml"), dir);
  auto& world = sim.world();
  const auto ball = *world.find("ball");
  world.set_pose(ball, make_pose(Vec3(1, 1, 1)));
  const auto& kin = world.robot("icub").kinematics();
  const Pose X_WP = world.pose(*world.find("icub/l_forearm")) * kin.frame_in_body("l_forearm_dh_frame");
  // The module centre taxel whose normal points most upward: the ball comes from above.
  const auto layout = skin::load_skin_layout(test::source_dir() / "robots/icub/skin/left_forearm.txt");
  const skin::Taxel* target = nullptr;
  for (const auto& t : layout.taxels()) {
    if (t.id % 12 == 3 && (!target || (X_WP.linear() * t.n_P).z() > (X_WP.linear() * target->n_P).z())) target = &t;
  }
  ASSERT_TRUE(target);
  const Vec3 p_W = X_WP * target->p_PT, n_W = X_WP.linear() * target->n_P;
  world.set_pose(ball, make_pose(p_W + n_W * (kRadius + kStart)));
  world.set_velocity(ball, -kSpeed * n_W, Vec3::Zero());

  auto prox = sim.bus().subscribe<msgs::SkinProximity>("skin/l_forearm/proximity");
  auto pres = sim.bus().subscribe<msgs::SkinPressure>("skin/l_forearm/pressure");
  auto cont = sim.bus().subscribe<msgs::SkinContacts>("skin/l_forearm/contacts");
  auto pres_arm = sim.bus().subscribe<msgs::SkinPressure>("skin/l_upper_arm/pressure");
  auto pres_hand = sim.bus().subscribe<msgs::SkinPressure>("skin/l_hand/pressure");
  int seen = 0, pressed_updates = 0;
  double worst = 0;
  bool holding = false;
  for (int k = 0; k < 1000; ++k) {
    sim.step();
    const Vec3 c = world.pose(ball).translation();
    const double gap = (c - p_W).norm() - kRadius;
    if (!holding && gap <= -kDepth + kSpeed * 0.001) {  // press kDepth deep and hold
      world.set_velocity(ball, Vec3::Zero(), Vec3::Zero());
      world.set_pose(ball, make_pose(p_W + n_W * (kRadius - kDepth)));
      holding = true;
    }
    auto p = prox.take();
    if (p.empty()) continue;
    // Approach: the taxel's normal ray meets the ball at the gap.
    if (gap > 1e-3) {
      auto it = std::find_if(p[0]->hits.begin(), p[0]->hits.end(),
                             [&](const msgs::ProximityHit& h) { return h.taxel == target->id; });
      ASSERT_NE(it, p[0]->hits.end()) << "gap " << gap;
      EXPECT_NEAR(it->distance, gap, 1e-3);
      EXPECT_EQ(it->object, "ball");
      worst = std::max(worst, std::abs(it->distance - gap));
      ++seen;
    }
    // Pressed (after it settles): pressure under the ball only, one event at the point.
    auto pr = pres.take_latest();
    auto co = cont.take_latest();
    auto pa = pres_arm.take_latest();
    auto ph = pres_hand.take_latest();
    ASSERT_TRUE(pr && co && pa && ph);
    if (holding && world.time() > 0.85) {
      ++pressed_updates;
      ASSERT_EQ(co->contacts.size(), 1u) << "t " << world.time();
      const auto& e = co->contacts[0];
      EXPECT_LT((e.cop_W - p_W).norm(), kPitch);
      EXPECT_EQ(e.objects, std::vector<std::string>{"ball"});
      EXPECT_GT(pr->values[static_cast<size_t>(target->id)], 7.0);
      int active = 0;
      for (const auto& t : layout.taxels()) {
        const double v = pr->values[static_cast<size_t>(t.id)];
        if (v > 0) {
          ++active;
          EXPECT_LT((X_WP * t.p_PT - p_W).norm(), 0.012) << "taxel " << t.id << " reads " << v;
        }
      }
      EXPECT_GE(active, 1);
      for (double v : pa->values) EXPECT_EQ(v, 0.0);
      for (double v : ph->values) EXPECT_EQ(v, 0.0);
      std::printf("t %.3f: %d taxels pressed, centre taxel %d reads %.0f, cop %.2f mm from the point, force %.3g N\n",
                  world.time(), active, target->id, pr->values[static_cast<size_t>(target->id)],
                  1e3 * (e.cop_W - p_W).norm(), e.force);
    }
  }
  EXPECT_GE(seen, 30);  // 0.75 s of approach at 50 Hz
  EXPECT_GE(pressed_updates, 4);
  std::printf("approach: %d updates, worst |distance - truth| %.3g m\n", seen, worst);
}

// A dynamic 0.1 kg ball resting on a forearm taxel under gravity along that taxel's −normal:
// ~0.98 N, pressure on the taxels under it only, one contact event at the point.
TEST(skin_icub, RestingBallPressesTheForearmSkin) {
  Vec3 p_W, n_W;
  int target = -1;
  {
    const auto dir = write_world();
    runner::Simulation sim(world::load_world_file(dir / "w.yaml"), dir);
    const auto& w = sim.world();
    const Pose X_WP = w.pose(*w.find("icub/l_forearm")) * w.robot("icub").kinematics().frame_in_body("l_forearm_dh_frame");
    const auto layout = skin::load_skin_layout(test::source_dir() / "robots/icub/skin/left_forearm.txt");
    const auto& t = layout.taxels()[static_cast<size_t>(layout.index_of(12 * 10 + 3))];  // a middle module
    p_W = X_WP * t.p_PT;
    n_W = X_WP.linear() * t.n_P;
    target = t.id;
  }
  std::ostringstream ball, g;
  const Vec3 c = p_W + n_W * (kRadius + 0.0002), gv = -9.81 * n_W;
  ball.precision(17);
  g.precision(17);
  ball << "    position: [" << c.x() << ", " << c.y() << ", " << c.z() << "]\n    mass: 0.1\n";
  g << "[" << gv.x() << ", " << gv.y() << ", " << gv.z() << "]";
  const auto dir = write_world(ball.str(), g.str());
  runner::Simulation sim(world::load_world_file(dir / "w.yaml"), dir);
  const auto layout = skin::load_skin_layout(test::source_dir() / "robots/icub/skin/left_forearm.txt");
  auto pres = sim.bus().subscribe<msgs::SkinPressure>("skin/l_forearm/pressure");
  auto cont = sim.bus().subscribe<msgs::SkinContacts>("skin/l_forearm/contacts");
  auto pres_arm = sim.bus().subscribe<msgs::SkinPressure>("skin/l_upper_arm/pressure");
  int checked = 0;
  for (int k = 0; k < 400; ++k) {
    sim.step();
    auto pr = pres.take_latest();
    auto co = cont.take_latest();
    auto pa = pres_arm.take_latest();
    if (!pr || sim.world().time() < 0.2) continue;
    auto& w = sim.world();
    const Pose X_WP = w.pose(*w.find("icub/l_forearm")) * w.robot("icub").kinematics().frame_in_body("l_forearm_dh_frame");
    const Vec3 p_now = X_WP * layout.taxels()[static_cast<size_t>(layout.index_of(target))].p_PT;
    ASSERT_EQ(co->contacts.size(), 1u) << "t " << w.time();
    const auto& e = co->contacts[0];
    EXPECT_LT((e.cop_W - p_now).norm(), kPitch);
    EXPECT_NEAR(e.force, 0.981, 0.1);
    EXPECT_GT(pr->values[static_cast<size_t>(target)], 7.0);
    for (const auto& t : layout.taxels()) {
      if (pr->values[static_cast<size_t>(t.id)] > 0) EXPECT_LT((X_WP * t.p_PT - p_now).norm(), 0.012) << t.id;
    }
    for (double v : pa->values) EXPECT_EQ(v, 0.0);
    if (++checked == 1 || k == 399)
      std::printf("resting ball, t %.3f: centre taxel %d reads %.0f, cop %.2f mm from it, force %.3f N\n", w.time(),
                  target, pr->values[static_cast<size_t>(target)], 1e3 * (e.cop_W - p_now).norm(), e.force);
  }
  EXPECT_GE(checked, 8);
}

}  // namespace
}  // namespace periskin

namespace periskin {
namespace {

// worlds/icub_skin.yaml: the whole generated skin (7 parts, 2028 taxels) loads on the robot;
// the thrown ball is seen by the left forearm before it touches it there, at about 0.1 s.
TEST(skin_icub, WholeSkinWorldSeesThenFeelsTheBall) {
  const auto dir = std::filesystem::temp_directory_path() / "periskin_skin_icub_world";
  const auto spec = world::load_world_file(test::source_dir() / "worlds/icub_skin.yaml");
  runner::Simulation sim(spec, dir);
  for (int k = 0; k < 300; ++k) sim.step();
  const auto parts = sim.summary()["plugins"]["skin"]["parts"];
  int taxels = 0;
  for (const auto& [name, p] : parts.items()) taxels += p["taxels"].get<int>();
  EXPECT_EQ(parts.size(), 7u);
  EXPECT_EQ(taxels, 2028);
  const auto& f = parts["l_forearm"];
  EXPECT_GE(f["first_proximity_t"].get<double>(), 0.0);
  EXPECT_LT(f["first_proximity_t"].get<double>(), f["first_contact_t"].get<double>());
  EXPECT_NEAR(f["first_contact_t"].get<double>(), 0.1, 0.025);
  EXPECT_GE(f["contact_events"].get<int>(), 1);
  for (const char* other : {"r_forearm", "r_hand", "r_upper_arm"}) EXPECT_LT(parts[other]["first_contact_t"].get<double>(), 0.0);
}

}  // namespace
}  // namespace periskin
