// The pps learner plugin on a small slab world (the Monte Carlo skin, a few throws at the
// centre taxel): positives only on the touched representative and negatives on the others,
// learning off (parameter or bus command) changes no count, the model saved at finish
// reloads to the same counts and serves as an initial model, activations carry the layout's
// frames, and bad parameters give located errors.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <unistd.h>
#include <set>

#include "engine/bus/msgs/pps_aggregate.h"
#include "engine/bus/msgs/pps_command.h"
#include "engine/bus/msgs/pps_learning_event.h"
#include "engine/bus/msgs/taxel_activations.h"
#include "engine/core/error.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "plugins/pps/events_csv.h"
#include "plugins/pps/model_file.h"
#include "tests/support/test_paths.h"

namespace periskin {
namespace {

// The output folders of the running test, removed after it when it passed.
std::vector<std::filesystem::path> g_dirs;

class pps_plugin : public ::testing::Test {
 protected:
  void TearDown() override {
    if (!HasFailure())
      for (const auto& d : g_dirs) std::filesystem::remove_all(d);
    g_dirs.clear();
  }
};

std::filesystem::path out_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("periskin_pps_plugin_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  g_dirs.push_back(d);
  return d;
}

// A slab world: `throws` spheres at the centre taxel (no scatter), the skin at 20 Hz and one
// learner with the extra parameters `pps_params` (YAML map entries, one per line).
std::filesystem::path write_world(const std::filesystem::path& dir, int throws, const std::string& pps_params,
                                  double sigma = 0.0) {
  const std::string layout = (test::source_dir() / "robots/taxel_slab/montecarlo_skin.txt").string();
  std::ofstream f(dir / "world.yaml");
  f << "name: pps_slab\nseed: 3\nduration: " << 5.0 * throws + 0.5 << "\n"
    << "physics: {time_step: 0.01, substeps: 1}\n"
    << "objects:\n  - {name: slab, box: {size: [0.2, 0.2, 0.02]}, position: [0, 0, -0.01], motion: static}\n"
    << "plugins:\n"
    << "  - type: shower\n    params: {count: " << throws << ", landing_sigma_m: " << sigma
    << ", start_distance_m: [0.22, 0.24], speed_mps: [0.06, 0.06]}\n"
    << "  - type: skin\n    rate_hz: 20\n    params:\n      pressure_gain: 200\n      parts:\n"
    << "        mc: {layout: " << layout << ", frame: slab, position: [0, 0, 0.01]}\n"
    << "  - type: pps\n    rate_hz: 20\n    priority: 10\n    params:\n      parts:\n"
    << "        mc: {layout: " << layout << ", frame: slab, position: [0, 0, 0.01]}\n"
    << "      stimulus_radius_m: 0.005\n"
    << pps_params;
  return dir / "world.yaml";
}

struct RunResult {
  nlohmann::json summary;
  std::vector<msgs::PpsLearningEvent> events;
  std::vector<msgs::TaxelActivations> activations;
  std::vector<msgs::PpsAggregate> aggregates;
};

RunResult run_world(const std::filesystem::path& world, const std::filesystem::path& out,
              const std::vector<std::pair<double, msgs::PpsCommand>>& commands = {}) {
  auto spec = world::load_world_file(world);
  runner::Simulation sim(spec, out);
  auto ev = sim.bus().subscribe<msgs::PpsLearningEvent>("pps/mc/learning_events");
  auto act = sim.bus().subscribe<msgs::TaxelActivations>("pps/mc/activations");
  auto agg = sim.bus().subscribe<msgs::PpsAggregate>("pps/mc/aggregate");
  auto cmd = sim.bus().advertise<msgs::PpsCommand>("pps/command");
  RunResult r;
  size_t next_cmd = 0;
  while (sim.world().time() < spec.duration - 1e-9) {
    while (next_cmd < commands.size() && commands[next_cmd].first <= sim.world().time() + 1e-9) {
      cmd.publish(commands[next_cmd].second);
      ++next_cmd;
    }
    sim.step();
    for (const auto& e : ev.take()) r.events.push_back(*e.msg);
    for (const auto& a : act.take()) r.activations.push_back(*a.msg);
    for (const auto& a : agg.take()) r.aggregates.push_back(*a.msg);
  }
  sim.finish();
  r.summary = sim.summary()["plugins"];
  return r;
}

uint64_t total(const pps::PpsModel& m, bool positive) {
  uint64_t n = 0;
  for (const auto& p : m.parts())
    for (const auto& t : p.taxels)
      for (int i = 0; i < t.histogram.size(); ++i) n += positive ? t.histogram.positive(i) : t.histogram.negative(i);
  return n;
}

TEST_F(pps_plugin, LearnsPositivesOnTouchedAndNegativesOnOthers) {
  const auto dir = out_dir("learn");
  const RunResult r = run_world(write_world(dir, 3, ""), dir);
  ASSERT_EQ(r.events.size(), 3u) << r.summary.dump(1);
  for (const auto& e : r.events) {
    EXPECT_EQ(e.part, "mc");
    EXPECT_EQ(e.positive_taxels, std::vector<int>({0}));
    EXPECT_FALSE(e.negative_taxels.empty());
    for (int id : e.negative_taxels) EXPECT_TRUE(id == 45 || id == 90 || id == 135) << id;
    EXPECT_GT(e.positive_samples, 20u);  // ~3 s of samples at 20 Hz inside the ranges
    EXPECT_GT(e.negative_samples, 0u);
    EXPECT_FALSE(e.touched_taxels.empty());
  }
  const auto& s = r.summary["pps"];
  EXPECT_EQ(s["parts"]["mc"]["learning_events"], 3);
  // The model saved at finish holds exactly what the events counted.
  const pps::PpsModel m = pps::load_model(dir / "pps_model.json");
  const auto& part = m.part("mc");
  uint64_t pos0 = 0, pos_others = 0, neg0 = 0;
  for (const auto& t : part.taxels) {
    for (int i = 0; i < t.histogram.size(); ++i) {
      (t.id == 0 ? pos0 : pos_others) += t.histogram.positive(i);
      if (t.id == 0) neg0 += t.histogram.negative(i);
    }
  }
  EXPECT_EQ(pos0, s["parts"]["mc"]["positive_samples"].get<uint64_t>());
  EXPECT_EQ(pos_others, 0u);
  EXPECT_EQ(neg0, 0u);
  EXPECT_EQ(total(m, false), s["parts"]["mc"]["negative_samples"].get<uint64_t>());
  EXPECT_TRUE(std::filesystem::exists(dir / "pps_histograms.csv"));
  // Activations: every representative, with the layout's positions and normals in F.
  ASSERT_FALSE(r.activations.empty());
  const auto& a = r.activations.back();
  EXPECT_EQ(a.frame, "slab");
  EXPECT_EQ(a.robot, "");
  ASSERT_EQ(a.taxel_ids, std::vector<int>({0, 45, 90, 135}));
  EXPECT_NEAR(a.p_F[0].z(), 0.01, 1e-12);
  EXPECT_NEAR(a.p_F[1].x(), 0.04, 1e-4);
  EXPECT_NEAR(a.n_F[2].z(), 1.0, 1e-12);
  // After the first throw trained, the next approaching sphere activates the centre taxel.
  double max_a = 0.0;
  for (const auto& x : r.activations) max_a = std::max(max_a, x.activation[0]);
  EXPECT_GT(max_a, 0.3);
  bool active = false;
  for (const auto& g : r.aggregates) active = active || (g.active && g.num_active >= 1);
  EXPECT_TRUE(active);
}

TEST_F(pps_plugin, LearningOffChangesNoCount) {
  const auto dir = out_dir("off");
  const RunResult r = run_world(write_world(dir, 2, "      learning: false\n"), dir);
  EXPECT_TRUE(r.events.empty());
  EXPECT_EQ(r.summary["pps"]["parts"]["mc"]["samples"], 0);
  const pps::PpsModel m = pps::load_model(dir / "pps_model.json");
  EXPECT_EQ(total(m, true) + total(m, false), 0u);
  // The same through the command topic: off at the start, on again before the second throw
  // lands (only the second one trains, with the samples buffered after the command).
  const auto dir2 = out_dir("command");
  const RunResult c = run_world(write_world(dir2, 2, ""), dir2, {{0.0, {"learning_off"}}});
  EXPECT_TRUE(c.events.empty());
  const auto dir3 = out_dir("command_on");
  const RunResult d = run_world(write_world(dir3, 2, ""), dir3, {{0.0, {"learning_off"}}, {5.0, {"learning_on"}}});
  EXPECT_EQ(d.events.size(), 1u);
}

TEST_F(pps_plugin, SaveAndLoadCommandsAtRunTime) {
  // save: after the first of two throws the file holds that throw's counts only.
  const auto dir = out_dir("save_command");
  run_world(write_world(dir, 2, ""), dir, {{5.0, {"save", "", "after_one.json"}}});
  const pps::PpsModel one = pps::load_model(dir / "after_one.json");
  const pps::PpsModel two = pps::load_model(dir / "pps_model.json");
  EXPECT_GT(total(one, true), 0u);
  EXPECT_GT(total(two, true), total(one, true));
  // load: an empty learner with learning off takes the saved model and activates at once.
  const auto dir2 = out_dir("load_command");
  const RunResult r = run_world(write_world(dir2, 1, "      learning: false\n"), dir2,
                                {{0.0, {"load", "", (dir / "pps_model.json").string()}}});
  const pps::PpsModel loaded = pps::load_model(dir2 / "pps_model.json");
  EXPECT_EQ(total(loaded, true), total(two, true));
  EXPECT_EQ(total(loaded, false), total(two, false));
  double max_a = 0.0;
  for (const auto& x : r.activations) max_a = std::max(max_a, x.activation[0]);
  EXPECT_GT(max_a, 0.3);
  // A model without the learner's part is refused: the model stays empty.
  const auto dir3 = out_dir("load_refused");
  pps::save_model(pps::make_single_taxel_model(), dir3 / "other.json");
  run_world(write_world(dir3, 1, "      learning: false\n"), dir3, {{0.0, {"load", "", "other.json"}}});
  EXPECT_EQ(total(pps::load_model(dir3 / "pps_model.json"), true), 0u);
}

TEST_F(pps_plugin, SavedModelReloadsAndSeedsANewRun) {
  const auto dir = out_dir("save");
  run_world(write_world(dir, 2, ""), dir);
  const pps::PpsModel first = pps::load_model(dir / "pps_model.json");
  ASSERT_GT(total(first, true), 0u);
  // Reloaded as the initial model with learning off: saved again unchanged.
  const auto dir2 = out_dir("reload");
  const std::string params = "      model: " + (dir / "pps_model.json").string() +
                             "\n      learning: false\n      model_out: again.json\n";
  const RunResult r = run_world(write_world(dir2, 1, params), dir2);
  const pps::PpsModel again = pps::load_model(dir2 / "again.json");
  ASSERT_EQ(again.parts().size(), first.parts().size());
  for (size_t p = 0; p < first.parts().size(); ++p) {
    ASSERT_EQ(again.parts()[p].taxels.size(), first.parts()[p].taxels.size());
    for (size_t k = 0; k < first.parts()[p].taxels.size(); ++k) {
      const auto& a = first.parts()[p].taxels[k].histogram;
      const auto& b = again.parts()[p].taxels[k].histogram;
      for (int i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a.positive(i), b.positive(i));
        EXPECT_EQ(a.negative(i), b.negative(i));
      }
    }
  }
  // A loaded model activates the taxel from the first approach on.
  double max_a = 0.0;
  for (const auto& x : r.activations) max_a = std::max(max_a, x.activation[0]);
  EXPECT_GT(max_a, 0.3);
}

void expect_error(const std::filesystem::path& world, const std::string& what) {
  try {
    auto spec = world::load_world_file(world);
    runner::Simulation sim(spec, world.parent_path());
    FAIL() << "no error, expected " << what;
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_NE(msg.find("world.yaml:"), std::string::npos) << msg;  // located
  }
}

TEST_F(pps_plugin, BadParametersAreLocatedErrors) {
  const auto dir = out_dir("bad");
  // A model file without the configured part.
  {
    pps::PpsModel m;
    m.add_part("other", {0});
    pps::save_model(m, dir / "other.json");
    expect_error(write_world(dir, 1, "      model: " + (dir / "other.json").string() + "\n"), "part 'mc'");
  }
  // A model file that is not one.
  {
    std::ofstream(dir / "broken.json") << "{\"format\": \"periskin-pps-model\", \"version\": 1, \"par";
    expect_error(write_world(dir, 1, "      model: " + (dir / "broken.json").string() + "\n"), "model");
  }
  expect_error(write_world(dir, 1, "      model: " + (dir / "missing.json").string() + "\n"), "existing model file");
  // A part the skin does not have.
  {
    std::string text;
    {
      std::ifstream in(write_world(dir, 1, ""));
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const auto last = text.rfind("        mc: {layout");
    ASSERT_NE(last, std::string::npos);
    text.replace(last, 10, "        arm");
    std::ofstream(dir / "world.yaml") << text;
    expect_error(dir / "world.yaml", "a part of the world's skin plugin (its parts: mc)");
  }
  // An unknown part in plot_taxels, an unknown representative, an unknown key.
  expect_error(write_world(dir, 1, "      plot_taxels: [\"arm/0\"]\n"), "plot_taxels");
  expect_error(write_world(dir, 1, "      plot_taxels: [\"7\"]\n"), "plot_taxels");
  expect_error(write_world(dir, 1, "      representation: fancy\n"), "representation");
}

}  // namespace
}  // namespace periskin
