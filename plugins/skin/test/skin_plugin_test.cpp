// The skin plugin end to end: worlds/skin_slab_demo.yaml (a ball dropped onto a taxel slab)
// gives proximity at the true distance while the ball falls, then pressure under the ball
// only and one contact event at its centre; bad part blocks give located errors.
#include <gtest/gtest.h>

#include <fstream>

#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/skin_pressure.h"
#include "engine/bus/msgs/skin_proximity.h"
#include "engine/bus/msgs/skin_stimuli.h"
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

TEST(SkinPlugin, SlabDemoShowsProximityThenContact) {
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

TEST(SkinPlugin, BadPartBlocksAreLocated) {
  EXPECT_EQ(error_of("{layout: slab.txt, frame: slab}"), "(no error)");
  EXPECT_NE(error_of("{layout: slab.txt, frame: slob}").find("parts.slab.frame: expected a body or frame of the world (known: slab)"),
            std::string::npos);
  EXPECT_NE(error_of("{layout: nope.txt, frame: slab}").find("parts.slab.layout: expected an existing skin position file"),
            std::string::npos);
  EXPECT_NE(error_of("{layout: slab.txt, frame: slab, colour: red}").find("colour"), std::string::npos);
  EXPECT_NE(error_of("{layout: slab.txt, frame: slab, rays: 0}").find("parts.slab.rays"), std::string::npos);
}

TEST(SkinPlugin, DefaultRateIs50Hz) {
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
