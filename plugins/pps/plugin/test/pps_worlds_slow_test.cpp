// The shipped PPS worlds end to end (label slow):
// - worlds/single_taxel_montecarlo.yaml (paper Figs 2-3, 500 throws on the bus): the clean
//   learner's regression crosses TTC = 0 within 1 cm of D = 0; the learner with the -10 cm
//   systematic offset and noise within 2 cm of -10 cm, with a broader landscape; both
//   landscape plots are written (when matplotlib is there).
// - worlds/distance_only_vs_ttc.yaml (Fig S2): after the sphere turns, the 2D taxel is silent
//   while the 1D taxel stays active until the sphere leaves the 0.2 m field.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <unistd.h>
#include <map>
#include <sstream>

#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "tests/support/test_paths.h"

namespace periskin {
namespace {

std::filesystem::path out_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("periskin_pps_world_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

nlohmann::json run(const std::string& world, const std::filesystem::path& out, double* wall_s) {
  auto spec = world::load_world_file(test::source_dir() / world);
  const auto t0 = std::chrono::steady_clock::now();
  runner::Simulation sim(spec, out);
  sim.run(spec.duration);
  sim.finish();
  *wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sim.summary()["plugins"];
}

TEST(pps_worlds, SingleTaxelMonteCarloCrossingsAndWidths) {
  const auto out = out_dir("montecarlo");
  double wall = 0.0;
  const auto s = run("worlds/single_taxel_montecarlo.yaml", out, &wall);
  std::cout << "single_taxel_montecarlo: " << wall << " s wall\n";
  EXPECT_EQ(s["shower"]["landed"], 500);
  const auto& clean = s["pps"]["taxels"]["0"];
  const auto& offset = s["pps_offset"]["taxels"]["0"];
  ASSERT_TRUE(clean["valid"].get<bool>()) << s.dump(1);
  ASSERT_TRUE(offset["valid"].get<bool>()) << s.dump(1);
  const double c = clean["regression_offset_m"], o = offset["regression_offset_m"];
  const double wc = clean["width_m"], wo = offset["width_m"];
  std::cout << "clean crossing " << c << " m, width " << wc << " m; offset crossing " << o << " m, width " << wo
            << " m; learning events " << s["pps"]["parts"]["mc"]["learning_events"] << "\n";
  EXPECT_NEAR(c, 0.0, 0.01);
  EXPECT_NEAR(o, -0.10, 0.02);
  EXPECT_GT(wo, wc);
  EXPECT_GT(s["pps"]["parts"]["mc"]["learning_events"].get<int>(), 400);
  EXPECT_TRUE(s["pps"]["parts"]["mc"].contains("mean_offset_m"));
  EXPECT_TRUE(std::filesystem::exists(out / "pps_model.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "pps_offset_model.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "pps_landscapes" / "mc_0_grid.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "pps_offset_landscapes" / "mc_0_grid.csv"));
  if (!s["pps"]["plots"].empty()) {
    EXPECT_TRUE(std::filesystem::exists(out / "pps_landscapes" / "mc_0_heatmap.png"));
    EXPECT_TRUE(std::filesystem::exists(out / "pps_offset_landscapes" / "mc_0_heatmap.png"));
  }
  EXPECT_LT(wall, 60.0);
  if (!HasFailure()) std::filesystem::remove_all(out);
}

TEST(pps_worlds, DistanceOnlyStaysActiveWhileTtcGoesSilent) {
  const auto out = out_dir("fig_s2");
  double wall = 0.0;
  const auto s = run("worlds/distance_only_vs_ttc.yaml", out, &wall);
  std::cout << "distance_only_vs_ttc: " << wall << " s wall\n";
  const double t_start = s["pass"]["t_start_s"], t_turn = s["pass"]["t_turn_s"];
  EXPECT_GT(s["pps_2d"]["parts"]["mc"]["learning_events"].get<int>(), 50);
  // The timeline: t,series,value.
  std::ifstream f(out / "pass_timeline.csv");
  ASSERT_TRUE(f);
  std::string line;
  std::getline(f, line);
  std::map<double, double> distance, a2, a1;
  while (std::getline(f, line)) {
    std::stringstream ls(line);
    std::string t, series, v;
    std::getline(ls, t, ',');
    std::getline(ls, series, ',');
    std::getline(ls, v, ',');
    const double tt = std::stod(t), vv = std::stod(v);
    if (series == "distance_m") distance[tt] = vv;
    if (series == "pps_2d/mc/activations") a2[tt] = vv;
    if (series == "pps_1d/mc/activations") a1[tt] = vv;
  }
  ASSERT_FALSE(a2.empty());
  ASSERT_FALSE(a1.empty());
  int approach_2d = 0, approach_1d = 0, recede_2d = 0, recede_1d = 0, outside_1d = 0, recede_samples = 0;
  for (const auto& [t, a] : a2) {
    if (t < t_start || !distance.count(t)) continue;
    const double d = distance.at(t);
    const double b = a1.count(t) ? a1.at(t) : 0.0;
    if (t < t_turn - 0.1 && d < 0.15) {
      approach_2d += a > 0.05;
      approach_1d += b > 0.05;
    }
    if (t > t_turn + 0.2) {
      if (d < 0.18) {
        ++recede_samples;
        recede_2d += a > 0.0;
        recede_1d += b > 0.05;
      }
      if (d > 0.22) outside_1d += b > 0.0;
    }
  }
  EXPECT_GT(approach_2d, 10);                 // both active while it approaches
  EXPECT_GT(approach_1d, 10);
  EXPECT_GT(recede_samples, 10);
  EXPECT_EQ(recede_2d, 0);                    // 2D: silent as soon as it recedes
  EXPECT_GE(recede_1d, recede_samples - 2);   // 1D: active until it leaves the field
  EXPECT_EQ(outside_1d, 0);                   // and silent outside it
  EXPECT_LT(wall, 60.0);
  if (!HasFailure()) std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace periskin
