// Unit tests of the viewer's parts that need no display: the orbit camera, the input
// script parser, the colour maps, the skin overlay on the iCub forearm, object dragging,
// and the demo world's generated PPS model.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "plugins/pps/model_file.h"
#include "tests/support/test_paths.h"
#include "tools/viewer/input_script.h"
#include "tools/viewer/object_drag.h"
#include "tools/viewer/orbit_camera.h"
#include "tools/viewer/skin_overlay.h"
#include "tools/viewer/test/viewer_test_world.h"

namespace periskin::viewer {
namespace {

using periskin::test::source_dir;

TEST(OrbitCamera, RaysThroughPixelsProjectBackAndTheWorldIsUpright) {
  OrbitCamera c;
  c.target_W = Vec3(0.1, -0.2, 0.3);
  c.distance = 0.8;
  c.yaw = 2.5;
  c.pitch = 0.4;
  EXPECT_NEAR((c.eye_W() - c.target_W).norm(), 0.8, 1e-12);
  const Pose X = c.X_WC();
  EXPECT_NEAR((X.linear().transpose() * X.linear() - Mat3::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
  // The target is at the image centre; a point above it is higher in the picture (smaller v).
  const auto centre = c.project(640, 480, c.target_W);
  EXPECT_NEAR(centre.x(), 320.0, 1e-9);
  EXPECT_NEAR(centre.y(), 240.0, 1e-9);
  EXPECT_LT(c.project(640, 480, c.target_W + Vec3(0, 0, 0.05)).y(), 240.0 - 10.0);
  for (const auto& uv : {Eigen::Vector2d(10.5, 20.25), Eigen::Vector2d(600, 400), Eigen::Vector2d(320, 1)}) {
    const Ray r = c.ray(640, 480, uv.x(), uv.y());
    EXPECT_NEAR(r.direction_W.norm(), 1.0, 1e-12);
    const auto back = c.project(640, 480, r.origin_W + 0.7 * r.direction_W);
    EXPECT_NEAR(back.x(), uv.x(), 1e-9);
    EXPECT_NEAR(back.y(), uv.y(), 1e-9);
  }
  double z = 0;
  c.project(640, 480, c.eye_W() - (c.target_W - c.eye_W()), &z);
  EXPECT_LT(z, 0.0);  // behind the eye
}

TEST(OrbitCamera, PanMovesTheTargetWithTheCursorAndZoomScalesTheDistance) {
  OrbitCamera c;
  c.distance = 1.0;
  const Vec3 p = c.target_W;
  const auto before = c.project(640, 480, p);
  c.pan(480, 50.0, 0.0);
  // The old target point moved right with the cursor by the same number of pixels.
  EXPECT_NEAR(c.project(640, 480, p).x() - before.x(), 50.0, 0.5);
  c.zoom(1.0);
  EXPECT_NEAR(c.distance, 0.9, 1e-12);
  c.zoom(-1000.0);
  EXPECT_TRUE(std::isfinite(c.distance));
  c.zoom(1000.0);
  EXPECT_GE(c.distance, OrbitCamera::kMinDistance);
  c.orbit(0.0, 1e6);
  EXPECT_LT(c.pitch, M_PI / 2);
}

TEST(InputScript, ParsesEveryEventKind) {
  const auto ev = parse_input_script(
      "# a drag\n0.5 mouse_down 10 20\n0.6 mouse_move 30.5 40 # comment\n\n0.7 mouse_up\n"
      "0.7 mouse_down 1 2 right\n0.8 key space\n1 select l_forearm/205\n1.5 screenshot a.png\n2 close\n"
      "2 mouse_down_at 0.1 -0.2 0.3 middle\n2 mouse_move_at 1 2 3\n",
      "s.txt");
  ASSERT_EQ(ev.size(), 10u);
  EXPECT_TRUE(ev[8].at_world_point);
  EXPECT_EQ(ev[8].kind, ScriptEvent::Kind::kMouseDown);
  EXPECT_EQ(ev[8].button, MouseButton::kMiddle);
  EXPECT_DOUBLE_EQ(ev[8].y, -0.2);
  EXPECT_EQ(ev[9].kind, ScriptEvent::Kind::kMouseMove);
  EXPECT_DOUBLE_EQ(ev[9].z, 3.0);
  EXPECT_FALSE(ev[0].at_world_point);
  EXPECT_EQ(ev[0].kind, ScriptEvent::Kind::kMouseDown);
  EXPECT_DOUBLE_EQ(ev[0].t, 0.5);
  EXPECT_DOUBLE_EQ(ev[0].v, 20.0);
  EXPECT_EQ(ev[1].kind, ScriptEvent::Kind::kMouseMove);
  EXPECT_DOUBLE_EQ(ev[1].u, 30.5);
  EXPECT_EQ(ev[1].line, 3);
  EXPECT_EQ(ev[2].kind, ScriptEvent::Kind::kMouseUp);
  EXPECT_EQ(ev[3].button, MouseButton::kRight);
  EXPECT_EQ(ev[4].arg, "space");
  EXPECT_EQ(ev[5].arg, "l_forearm/205");
  EXPECT_EQ(ev[6].arg, "a.png");
  EXPECT_EQ(ev[7].kind, ScriptEvent::Kind::kClose);
}

TEST(InputScript, BadLinesAreLocatedErrors) {
  auto message = [](const std::string& text) {
    try {
      parse_input_script(text, "s.txt");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("0 close\nx close\n").find("s.txt:2: expected a time in s, got 'x'"), std::string::npos);
  EXPECT_NE(message("1 close\n0.5 close\n").find("s.txt:2: expected times in non-decreasing order"), std::string::npos);
  EXPECT_NE(message("1 jump\n").find("s.txt:1: expected an event"), std::string::npos);
  EXPECT_NE(message("1 key F13\n").find("s.txt:1: expected a key"), std::string::npos);
  EXPECT_NE(message("1 mouse_down 3\n").find("s.txt:1: expected '<t> mouse_down"), std::string::npos);
  EXPECT_NE(message("1 mouse_up sideways\n").find("expected a mouse button"), std::string::npos);
  EXPECT_NE(message("-1 close\n").find("expected a time >= 0"), std::string::npos);
  EXPECT_NE(message("1 select 205\n").find("expected <part>/<id>"), std::string::npos);
  EXPECT_NE(message("1 mouse_move_at 1 2 z\n").find("s.txt:1: expected a world z in m, got 'z'"), std::string::npos);
  EXPECT_THROW(read_input_script("/nonexistent/script.txt"), core::InputError);
}

TEST(ColourMaps, ActivationRunsBlueToRedAndPressureIsMagenta) {
  EXPECT_TRUE(activation_colour(0.0).isApprox(Eigen::Vector3f(0.0f, 0.25f, 1.0f)));
  EXPECT_TRUE(activation_colour(1.0).isApprox(Eigen::Vector3f(1.0f, 0.10f, 0.0f)));
  EXPECT_TRUE(activation_colour(2.0).isApprox(activation_colour(1.0)));
  EXPECT_TRUE(activation_colour(-1.0).isApprox(activation_colour(0.0)));
  EXPECT_TRUE(activation_colour(std::nan("")).isApprox(activation_colour(0.0)));
  // Red rises and blue falls along the map: a redder colour means a higher activation.
  double last = -10;
  for (int i = 0; i <= 100; ++i) {
    const Eigen::Vector3f c = activation_colour(i / 100.0);
    const double redness = c.x() - c.z();
    EXPECT_GE(redness, last - 1e-6) << i;
    last = redness;
  }
  EXPECT_TRUE(pressure_colour(255).isApprox(Eigen::Vector3f(0.85f, 0.0f, 0.85f)));
  EXPECT_GT((activation_colour(0.0) - kSilentColour).norm(), 0.3f);
}

class ForearmWorld : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / "periskin_viewer_unit";
    world_ = new test::TestWorld(test::write_test_world(dir_));
  }
  static void TearDownTestSuite() { delete world_; }
  static std::filesystem::path dir_;
  static test::TestWorld* world_;
};
std::filesystem::path ForearmWorld::dir_;
test::TestWorld* ForearmWorld::world_ = nullptr;

TEST_F(ForearmWorld, OverlayHasTheLayoutAndColoursTaxelsByTheirRepresentative) {
  runner::Simulation sim(world::load_world_file(world_->file), dir_ / "out_overlay");
  SkinOverlay o(sim.spec(), sim.world());
  ASSERT_EQ(o.parts().size(), 1u);
  const auto& part = o.parts()[0];
  EXPECT_EQ(part.name, "l_forearm");
  const auto layout = skin::load_skin_layout(source_dir() / "robots/icub/skin/left_forearm.txt");
  EXPECT_EQ(part.layout.taxels().size(), layout.taxels().size());
  EXPECT_EQ(part.mesh->num_triangles(), 6 * layout.taxels().size());
  // The marker centre is lifted off the taxel along its normal.
  Vec3 p, n;
  const auto t = o.find("l_forearm", world_->taxel_id);
  ASSERT_TRUE(t);
  o.taxel_W(sim.world(), *t, p, n);
  EXPECT_NEAR((p - world_->p_W).norm(), 0.0, 1e-9);
  EXPECT_NEAR(n.norm(), 1.0, 1e-9);
  // An activation of one representative colours exactly its members.
  const int rep = part.layout.taxels()[static_cast<size_t>(t->taxel)].representative;
  msgs::TaxelActivations m;
  m.part = "l_forearm";
  m.taxel_ids = {rep};
  m.activation = {0.75};
  o.on_activations(m);
  int coloured = 0;
  for (size_t i = 0; i < part.layout.taxels().size(); ++i) {
    const TaxelRef r{0, static_cast<int>(i)};
    const bool member = part.layout.taxels()[i].representative == rep;
    EXPECT_DOUBLE_EQ(o.activation(r), member ? 0.75 : 0.0);
    EXPECT_TRUE(o.colour(r).isApprox(member ? activation_colour(0.75) : kSilentColour));
    coloured += member;
  }
  EXPECT_GT(coloured, 1);
  EXPECT_DOUBLE_EQ(o.max_activation(0), 0.75);
  // Pressure wins over activation on contact; switching it off shows the activation again.
  msgs::SkinPressure pr;
  pr.part = "l_forearm";
  pr.values.assign(static_cast<size_t>(part.layout.channels()), 0.0);
  pr.values[static_cast<size_t>(world_->taxel_id)] = 200.0;
  o.on_pressure(pr);
  EXPECT_TRUE(o.colour(*t).isApprox(pressure_colour(200.0)));
  EXPECT_DOUBLE_EQ(o.max_pressure(0), 200.0);
  o.show_pressure = false;
  EXPECT_TRUE(o.colour(*t).isApprox(activation_colour(0.75)));
  // The scene item is the part's markers, unlit, at the part frame.
  render::Scene s;
  o.append_items(sim.world(), s);
  ASSERT_EQ(s.items.size(), 1u);
  EXPECT_FALSE(s.items[0].lit);
  EXPECT_TRUE(s.items[0].mesh->rgba[static_cast<size_t>(t->taxel) * 7].head<3>().isApprox(activation_colour(0.75)));
  // Picking: the nearest taxel to a point just off taxel 205 is 205.
  const auto near = o.nearest(sim.world(), world_->p_W + 0.002 * world_->n_W, 0.02);
  ASSERT_TRUE(near);
  EXPECT_EQ(o.label(*near), "l_forearm/" + std::to_string(world_->taxel_id));
  EXPECT_FALSE(o.nearest(sim.world(), world_->p_W + 0.5 * world_->n_W, 0.02));
}

TEST_F(ForearmWorld, DraggingMovesTheBallTowardsTheCursorButNotTheRobot) {
  runner::Simulation sim(world::load_world_file(world_->file), dir_ / "out_drag");
  auto& w = sim.world();
  const world::BodyId ball = *w.find("ball");
  // Look at the ball from 0.5 m across the taxel normal.
  OrbitCamera cam;
  cam.target_W = world_->ball_W;
  cam.distance = 0.5;
  const Vec3 side = world_->n_W.cross(Vec3::UnitZ()).normalized();
  cam.yaw = std::atan2(side.y(), side.x());
  cam.pitch = std::asin(std::clamp(side.z(), -0.9, 0.9));
  const Vec3 fwd = cam.X_WC().linear().col(2);
  ObjectDrag drag;
  ASSERT_TRUE(drag.begin(w, cam.ray(640, 480, 320, 240), fwd));
  EXPECT_EQ(drag.body(), ball);
  // The grabbed point (on the ball's surface facing the camera) is the drag-plane point;
  // target: 10 cm further towards the taxel in that plane (the normal lies in it).
  const Vec3 grab0 = drag.grabbed_point_W(w);
  EXPECT_NEAR((grab0 - (world_->ball_W - 0.02 * fwd)).norm(), 0.0, 1e-3);
  const Vec3 goal = grab0 - 0.1 * world_->n_W;
  const auto uv = cam.project(640, 480, goal);
  drag.move(cam.ray(640, 480, uv.x(), uv.y()));
  EXPECT_LT((drag.target_W() - goal).norm(), 1e-6);
  for (int k = 0; k < 500; ++k) {
    drag.apply(w);
    sim.step();
  }
  EXPECT_LT((drag.grabbed_point_W(w) - goal).norm(), 0.002);
  EXPECT_LT((w.pose(ball).translation() - (world_->ball_W - 0.1 * world_->n_W)).norm(), 0.002);
  drag.end(w);
  EXPECT_FALSE(drag.active());
  sim.step();
  const Vec3 rest = w.pose(ball).translation();
  sim.step();
  EXPECT_LT((w.pose(ball).translation() - rest).norm(), 1e-9);  // kinematic: stopped on release
  // The robot is not draggable: a ray at the taxel hits the forearm.
  OrbitCamera at_arm = cam;
  at_arm.target_W = world_->p_W;
  EXPECT_FALSE(drag.begin(w, at_arm.ray(640, 480, 320, 240), fwd));
  EXPECT_FALSE(drag.active());
}

TEST(DemoModel, TheCommittedModelIsTheGeneratorsOutput) {
  const auto committed = pps::load_model(source_dir() / "worlds/viewer_demo_pps_model.json");
  const auto generated = test::make_forearm_model(source_dir() / "robots/icub/skin/left_forearm.txt", "l_forearm");
  EXPECT_EQ(pps::model_to_json(committed)["parts"], pps::model_to_json(generated)["parts"])
      << "regenerate it: build/bin/viewer_test --gtest_also_run_disabled_tests "
         "--gtest_filter=DemoModel.DISABLED_Write";
  // Every representative learned something close to the skin.
  for (const auto& t : generated.parts()[0].taxels) EXPECT_GT(t.histogram.total_positive(), 0u) << t.id;
}

TEST(DemoModel, DISABLED_Write) {
  pps::save_model(test::make_forearm_model(source_dir() / "robots/icub/skin/left_forearm.txt", "l_forearm"),
                  source_dir() / "worlds/viewer_demo_pps_model.json",
                  {{"generated_by", "tools/viewer/test/viewer_test_world.cpp make_forearm_model (seed 1): "
                                    "the Fig 2 single-taxel Monte Carlo, learned, given to every representative"}});
}

}  // namespace
}  // namespace periskin::viewer
