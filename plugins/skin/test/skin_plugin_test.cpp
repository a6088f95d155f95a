// The skin plugin end to end: worlds/skin_slab_demo.yaml (a ball dropped onto a taxel slab)
// gives proximity at the true distance while the ball falls, then pressure under the ball
// only and one contact event at its centre; bad part blocks give located errors.
#include <gtest/gtest.h>

#include <fstream>

#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/skin_pressure.h"
#include "engine/bus/msgs/skin_proximity.h"
#include "engine/bus/msgs/skin_stimuli.h"
#include "engine/bus/msgs/stimulus_sources.h"
#include "engine/core/error.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "tests/support/test_paths.h"

namespace periskin {
namespace {

constexpr double kPitch = 0.0065;
constexpr double kBallRadius = 0.02;
constexpr double kSurface = 0.51;  // slab top face, m

std::filesystem::path out_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("periskin_skin_" + name);
  std::filesystem::create_directories(d);
  return d;
}

TEST(skin_plugin, SlabDemoShowsProximityThenContact) {
  auto spec = world::load_world_file(test::source_dir() / "worlds/skin_slab_demo.yaml");
  runner::Simulation sim(spec, out_dir("demo"));
  auto prox = sim.bus().subscribe<msgs::SkinProximity>("skin/slab/proximity");
  auto stim = sim.bus().subscribe<msgs::SkinStimuli>("skin/slab/stimuli");
  auto pres = sim.bus().subscribe<msgs::SkinPressure>("skin/slab/pressure");
  auto cont = sim.bus().subscribe<msgs::SkinContacts>("skin/slab/contacts");
  const auto ball = *sim.world().find("ball");
  int proximity_checks = 0, stimulus_checks = 0, contact_checks = 0, updates = 0;
  double first_hit_t = -1, first_contact_t = -1;
  while (sim.world().time() < spec.duration - 1e-9) {
    sim.step();
    auto p = prox.take();
    if (p.empty()) continue;
    ++updates;
    ASSERT_EQ(p.size(), 1u);
    const Vec3 c = sim.world().pose(ball).translation();
    const double t = sim.world().time();
    // Proximity: the taxel nearest below the ball reports the ray distance to it.
    const auto& m = *p[0];
    EXPECT_EQ(m.part, "slab");
    const int ix = static_cast<int>(std::lround(c.x() / kPitch)) + 2;
    const int iy = static_cast<int>(std::lround(c.y() / kPitch)) + 2;
    const int centre = iy * 5 + ix;
    const Vec3 p_taxel((ix - 2) * kPitch, (iy - 2) * kPitch, kSurface);
    const double rho = std::hypot(c.x() - p_taxel.x(), c.y() - p_taxel.y());
    const double truth = c.z() - kSurface - std::sqrt(kBallRadius * kBallRadius - rho * rho);
    if (c.z() - kSurface > kBallRadius + 1e-3 && truth < 0.2 - 1e-6) {  // falling, in range
      auto it = std::find_if(m.hits.begin(), m.hits.end(), [&](const msgs::ProximityHit& h) { return h.taxel == centre; });
      ASSERT_NE(it, m.hits.end()) << "t " << t;
      EXPECT_NEAR(it->distance, truth, 1e-3) << "t " << t;
      EXPECT_EQ(it->object, "ball");
      if (first_hit_t < 0) first_hit_t = t;
      ++proximity_checks;
      // Stimuli: the centre taxel sees the ball centre at D = |c - p|.
      auto s = stim.take_latest();
      ASSERT_TRUE(s);
      auto st = std::find_if(s->stimuli.begin(), s->stimuli.end(),
                             [&](const msgs::TaxelStimulus& x) { return x.taxel == centre; });
      ASSERT_NE(st, s->stimuli.end());
      EXPECT_NEAR(st->D, (c - p_taxel).norm(), 1e-3);
      EXPECT_EQ(st->representative, 12);
      EXPECT_LT(st->v_TS_T.z(), 0.0);  // falling toward the taxel
      EXPECT_GT(st->TTC, 0.0);
      ++stimulus_checks;
    }
    auto pr = pres.take_latest();
    auto co = cont.take_latest();
    ASSERT_TRUE(pr && co);
    ASSERT_EQ(pr->values.size(), 26u);
    if (t > 0.5) {  // resting on the slab
      ASSERT_EQ(co->contacts.size(), 1u) << "t " << t;
      const auto& e = co->contacts[0];
      EXPECT_LT(std::hypot(e.cop_W.x() - c.x(), e.cop_W.y() - c.y()), kPitch);
      EXPECT_EQ(e.objects, std::vector<std::string>{"ball"});
      EXPECT_NEAR(e.force, 0.1 * 9.81, 0.05);
      EXPECT_GT(e.pressure, 7.0);
      for (int id = 0; id < 25; ++id) {
        const Vec3 q(((id % 5) - 2) * kPitch, ((id / 5) - 2) * kPitch, kSurface);
        const double d = std::hypot(q.x() - c.x(), q.y() - c.y());
        if (d >= 0.01) EXPECT_EQ(pr->values[static_cast<size_t>(id)], 0.0) << id;
      }
      EXPECT_GT(pr->values[static_cast<size_t>(centre)], 30.0);
      if (first_contact_t < 0) first_contact_t = t;
      ++contact_checks;
    }
  }
  EXPECT_EQ(updates, 50);  // 50 Hz for 1 s
  EXPECT_GE(proximity_checks, 6);  // a 0.15 s fall through the 0.2 m field at 50 Hz
  EXPECT_EQ(stimulus_checks, proximity_checks);
  EXPECT_GT(contact_checks, 20);
  EXPECT_GT(first_hit_t, 0.0);
  EXPECT_LT(first_hit_t, first_contact_t);
  const auto summary = sim.summary()["plugins"]["skin"];
  EXPECT_EQ(summary["parts"]["slab"]["taxels"], 25);
  EXPECT_GT(summary["parts"]["slab"]["contact_events"].get<int>(), 20);
}

// Writes a world with one skin block; returns the error message of building it.
std::string error_of(const std::string& part_block, const std::string& extra = "") {
  const auto dir = out_dir("bad");
  std::ofstream(dir / "slab.txt") << "name s\n[calibration]\n0 0 0 0 0 1\n";
  const auto file = dir / "w.yaml";
  std::ofstream(file) << "objects:\n  - name: slab\n    box: {size: [0.1, 0.1, 0.02]}\n    motion: static\n"
                         "plugins:\n  - type: skin\n    params:\n" + extra + "      parts:\n        slab: " + part_block + "\n";
  try {
    runner::Simulation sim(world::load_world_file(file), dir);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(skin_plugin, BadPartBlocksAreLocated) {
  EXPECT_EQ(error_of("{layout: slab.txt, frame: slab}"), "(no error)");
  EXPECT_NE(error_of("{layout: slab.txt, frame: slob}").find("parts.slab.frame: expected a body or frame of the world for 'slob' (known: slab)"),
            std::string::npos);
  EXPECT_NE(error_of("{layout: nope.txt, frame: slab}").find("parts.slab.layout: expected an existing skin position file"),
            std::string::npos);
  EXPECT_NE(error_of("{layout: slab.txt, frame: slab, colour: red}").find("colour"), std::string::npos);
  EXPECT_NE(error_of("{layout: slab.txt, frame: slab, rays: 0}").find("parts.slab.rays"), std::string::npos);
  EXPECT_NE(error_of("{layout: slab.txt}").find("parts.slab: expected a 'frame' (the position file has no frameName)"),
            std::string::npos);
  EXPECT_NE(error_of("{layout: slab.txt, frame: slab}", "      rays: 2000\n").find("rays"), std::string::npos);
}

TEST(skin_plugin, DefaultRateIs50Hz) {
  const auto dir = out_dir("rate");
  std::ofstream(dir / "slab.txt") << "name s\n[calibration]\n0 0 0 0 0 1\n";
  std::ofstream(dir / "w.yaml") << "objects:\n  - name: slab\n    box: {size: [0.1, 0.1, 0.02]}\n    motion: static\n"
                                   "plugins:\n  - type: skin\n    params:\n      parts:\n        slab: {layout: slab.txt, frame: slab}\n";
  runner::Simulation sim(world::load_world_file(dir / "w.yaml"), dir);
  auto prox = sim.bus().subscribe<msgs::SkinProximity>("skin/slab/proximity");
  for (int k = 0; k < 1000; ++k) sim.step();
  EXPECT_EQ(prox.take().size(), 50u);
}

}  // namespace
}  // namespace periskin

namespace periskin {
namespace {

// A world with the demo slab layout and given skin params; objects block replaced when given.
std::filesystem::path write_world(const std::string& name, const std::string& objects, const std::string& params) {
  const auto dir = out_dir(name);
  const auto file = dir / "w.yaml";
  std::ofstream(file) << "duration: 1.0\nobjects:\n" + objects + "plugins:\n  - type: skin\n    params:\n" + params +
                             "      parts:\n        slab: {layout: " +
                             (test::source_dir() / "robots/taxel_slab/slab_skin.txt").string() +
                             ", frame: slab, position: [0, 0, 0.01]}\n";
  return file;
}

const char* kDropObjects =
    "  - {name: slab, box: {size: [0.1, 0.1, 0.02]}, position: [0, 0, 0.5], motion: static}\n"
    "  - {name: ball, sphere: {radius: 0.02}, position: [0.002, 0.001, 0.75], mass: 0.1, stimulus: true}\n";

std::vector<std::string> proximity_dump(const std::filesystem::path& file, int* pressure_msgs = nullptr,
                                        nlohmann::json* summary = nullptr) {
  runner::Simulation sim(world::load_world_file(file), file.parent_path());
  auto prox = sim.bus().subscribe<msgs::SkinProximity>("skin/slab/proximity");
  auto pres = sim.bus().subscribe<msgs::SkinPressure>("skin/slab/pressure");
  std::vector<std::string> out;
  int n = 0;
  for (int k = 0; k < 1000; ++k) {
    sim.step();
    for (const auto& e : prox.take()) out.push_back(nlohmann::json(*e).dump());
    n += static_cast<int>(pres.take().size());
  }
  if (pressure_msgs) *pressure_msgs = n;
  if (summary) *summary = sim.summary()["plugins"]["skin"];
  return out;
}

TEST(skin_plugin, LatencyDelaysEveryOutputByWholeUpdates) {
  const auto now = proximity_dump(write_world("lat0", kDropObjects, ""));
  int pressure = 0;
  const auto late = proximity_dump(write_world("lat40", kDropObjects, "      latency: 0.04\n"), &pressure);
  ASSERT_EQ(now.size(), 50u);
  ASSERT_EQ(late.size(), 48u);  // two 20 ms updates still in flight at the end
  EXPECT_EQ(pressure, 48);
  for (size_t i = 0; i < late.size(); ++i) EXPECT_EQ(late[i], now[i]) << i;
}

// publish_touch: false (real-robot mode, the robot's own skin comes from an adapter): the
// same proximity, but no pressure or contact messages although the ball lands on the slab.
TEST(skin_plugin, PublishTouchFalseLeavesPressureAndContactsToTheAdapter) {
  int with_touch = 0, without_touch = 0;
  nlohmann::json summary;
  const auto now = proximity_dump(write_world("touch_on", kDropObjects, ""), &with_touch);
  const auto off = proximity_dump(write_world("touch_off", kDropObjects, "      publish_touch: false\n"), &without_touch,
                                  &summary);
  EXPECT_EQ(with_touch, 50);
  EXPECT_EQ(without_touch, 0);
  EXPECT_EQ(off, now);
  EXPECT_GT(summary["parts"]["slab"]["contact_events"].get<int>(), 0);  // still sensed, not published
}

TEST(skin_plugin, DeadTaxelsReadZero) {
  nlohmann::json summary;
  const auto file = write_world("dead", kDropObjects, "      dead_fraction: 1.0\n");
  runner::Simulation sim(world::load_world_file(file), file.parent_path());
  auto pres = sim.bus().subscribe<msgs::SkinPressure>("skin/slab/pressure");
  auto cont = sim.bus().subscribe<msgs::SkinContacts>("skin/slab/contacts");
  for (int k = 0; k < 1000; ++k) sim.step();
  for (const auto& e : pres.take()) {
    for (double v : e->values) EXPECT_EQ(v, 0.0);
  }
  for (const auto& e : cont.take()) EXPECT_TRUE(e->contacts.empty());
  EXPECT_EQ(sim.summary()["plugins"]["skin"]["parts"]["slab"]["dead_taxels"], 25);
}

// The skin moves (a kinematic slab rising at 0.1 m/s) toward a still ball: the relative
// velocity approaches at 0.1 m/s; the stimulus's own velocity is 0.
TEST(skin_plugin, MovingSkinSeesRelativeVelocity) {
  const std::string objects =
      "  - {name: slab, box: {size: [0.1, 0.1, 0.02]}, position: [0, 0, 0.5], motion: kinematic, velocity: [0, 0, 0.1]}\n"
      "  - {name: ball, sphere: {radius: 0.02}, position: [0, 0, 0.65], motion: static, stimulus: true}\n";
  for (const std::string mode : {"relative", "world"}) {
    const auto file = write_world("moving_" + mode, objects, "      stimulus_velocity: " + mode + "\n");
    runner::Simulation sim(world::load_world_file(file), file.parent_path());
    auto stim = sim.bus().subscribe<msgs::SkinStimuli>("skin/slab/stimuli");
    auto prox = sim.bus().subscribe<msgs::SkinProximity>("skin/slab/proximity");
    int seen = 0;
    for (int k = 0; k < 500; ++k) {
      sim.step();
      const auto s = stim.take_latest();
      const auto p = prox.take_latest();
      if (!s) continue;
      const double gap = 0.65 - 0.02 - (0.51 + 0.1 * sim.world().time());  // ball bottom above the taxels
      for (const auto& h : p->hits) {
        if (h.taxel == 12) EXPECT_NEAR(h.distance, gap, 1e-3);
      }
      for (const auto& x : s->stimuli) {
        if (x.taxel != 12) continue;
        EXPECT_NEAR(x.v_TS_T.z(), mode == "relative" ? -0.1 : 0.0, 1e-6);
        if (mode == "relative") EXPECT_NEAR(x.TTC, x.p_TS.z() / 0.1, 1e-3);
        ++seen;
      }
    }
    EXPECT_GT(seen, 10) << mode;
  }
}

// Stimuli from a sources topic instead of the world's bodies: a point published at 30 Hz
// descending at 0.1 m/s onto the slab's centre taxel is sensed at its position moved on by
// its velocity to each 50 Hz update; the world's stimulus ball is ignored.
TEST(skin_plugin, SourcesTopicReplacesWorldStimuli) {
  const std::string objects =
      "  - {name: slab, box: {size: [0.1, 0.1, 0.02]}, position: [0, 0, 0.5], motion: static}\n"
      "  - {name: ball, sphere: {radius: 0.02}, position: [0, 0, 0.6], motion: static, stimulus: true}\n";
  const auto file = write_world("sources", objects,
                                "      world_stimuli: false\n      sources: [test/sources]\n");
  runner::Simulation sim(world::load_world_file(file), file.parent_path());
  auto pub = sim.bus().advertise<msgs::StimulusSources>("test/sources");
  auto stim = sim.bus().subscribe<msgs::SkinStimuli>("skin/slab/stimuli");
  const double top = 0.51;  // taxel plane (slab top + 0.01 offset - 0.01 half height... = 0.51)
  int seen = 0;
  for (int k = 0; k < 500; ++k) {
    const double t = sim.world().time();
    if (k % 33 == 0) {  // ~30 Hz, published before the step: stamped at t
      msgs::StimulusSources src;
      msgs::StimulusSource p;
      p.name = "estimate";
      p.p_W = Vec3(0, 0, top + 0.15 - 0.1 * t);
      p.v_W = Vec3(0, 0, -0.1);
      p.radius_m = 0.01;
      src.sources.push_back(p);
      pub.publish(src);
    }
    sim.step();
    for (const auto& e : stim.take()) {
      for (const auto& x : e->stimuli) {
        EXPECT_EQ(x.object, "estimate");
        if (x.taxel != 12) continue;
        EXPECT_NEAR(x.p_TS.z(), 0.15 - 0.1 * e.stamp.t, 1e-9);
        EXPECT_NEAR(x.v_TS_T.z(), -0.1, 1e-9);
        ++seen;
      }
    }
  }
  EXPECT_GE(seen, 24);  // 50 Hz over 0.5 s
}

TEST(skin_plugin, StaleSourcesAreIgnored) {
  const std::string objects = "  - {name: slab, box: {size: [0.1, 0.1, 0.02]}, position: [0, 0, 0.5], motion: static}\n";
  const auto file = write_world("stale", objects, "      sources: [test/sources]\n      source_timeout_s: 0.05\n");
  runner::Simulation sim(world::load_world_file(file), file.parent_path());
  auto pub = sim.bus().advertise<msgs::StimulusSources>("test/sources");
  auto stim = sim.bus().subscribe<msgs::SkinStimuli>("skin/slab/stimuli");
  msgs::StimulusSources src;
  msgs::StimulusSource p;
  p.name = "once";
  p.p_W = Vec3(0, 0, 0.6);
  p.radius_m = 0.01;
  src.sources.push_back(p);
  pub.publish(src);
  std::vector<size_t> counts;
  for (int k = 0; k < 200; ++k) {
    sim.step();
    for (const auto& e : stim.take()) counts.push_back(e->stimuli.size());
  }
  ASSERT_EQ(counts.size(), 10u);
  EXPECT_GT(counts[0], 0u);   // t = 0.001: fresh
  EXPECT_EQ(counts[3], 0u);   // t = 0.061: older than 0.05 s
  EXPECT_EQ(counts.back(), 0u);
}

}  // namespace
}  // namespace periskin
