// The periskin CLI end to end: run a world, reproducibility, exit codes and messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace periskin::test {
namespace {

namespace fs = std::filesystem;

std::string cli() { return quoted((binary_dir() / "bin/periskin").string()); }

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("periskin_cli_test_" + name);
  fs::remove_all(d);
  return d;
}

nlohmann::json without_wall_clock(nlohmann::json j) {
  j.erase("wall_time_s");
  j.erase("realtime_factor");
  j.erase("cpu_time_s");
  j.erase("cpu_realtime_factor");
  return j;
}

TEST(Cli, RunsTheDefaultWorldAndWritesSummaryAndRecording) {
  const fs::path out = fresh_dir("default");
  const auto r = run_command(cli() + " run " + quoted((source_dir() / "worlds/drop.yaml").string()) +
                             " --out " + quoted(out.string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("results: "), std::string::npos);
  const auto summary = nlohmann::json::parse(core::read_file(out / "summary.json"));
  for (const char* key : {"world", "seed", "steps", "sim_time_s", "wall_time_s", "realtime_factor",
                          "plugins"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(summary["world"], "drop");
  EXPECT_EQ(summary["steps"], 4000);
  EXPECT_DOUBLE_EQ(summary["sim_time_s"].get<double>(), 4.0);
  EXPECT_EQ(summary["plugins"]["dropper"]["released"], 10);
  // Spheres that rest on the table sit on its top (z = 0.52) plus their radius.
  const double z = summary["plugins"]["dropper"]["mean_rest_z_m"].get<double>();
  EXPECT_GT(z, 0.52 + 0.02 - 1e-3);
  EXPECT_LT(z, 0.52 + 0.04 + 1e-3);
  EXPECT_TRUE(fs::exists(out / "topics.jsonl"));
  EXPECT_FALSE(fs::exists(out / "topics.jsonl.partial"));
  EXPECT_TRUE(fs::exists(out / "dropper_drops.csv"));
}

TEST(Cli, SameWorldAndSeedGiveIdenticalOutputsAndAnotherSeedDoesNot) {
  const std::string world = quoted((source_dir() / "worlds/drop.yaml").string());
  const fs::path a = fresh_dir("seed_a"), b = fresh_dir("seed_b"), c = fresh_dir("seed_c");
  ASSERT_EQ(run_command(cli() + " run " + world + " --duration 1.5 --out " + quoted(a)).rc, 0);
  ASSERT_EQ(run_command(cli() + " run " + world + " --duration 1.5 --out " + quoted(b)).rc, 0);
  ASSERT_EQ(run_command(cli() + " run " + world + " --duration 1.5 --seed 2 --out " + quoted(c)).rc, 0);
  const std::string rec_a = core::read_file(a / "topics.jsonl");
  EXPECT_GT(rec_a.size(), 1000u);
  EXPECT_EQ(rec_a, core::read_file(b / "topics.jsonl"));
  EXPECT_EQ(core::read_file(a / "dropper_drops.csv"), core::read_file(b / "dropper_drops.csv"));
  EXPECT_EQ(without_wall_clock(nlohmann::json::parse(core::read_file(a / "summary.json"))),
            without_wall_clock(nlohmann::json::parse(core::read_file(b / "summary.json"))));
  EXPECT_NE(rec_a, core::read_file(c / "topics.jsonl"));
  EXPECT_NE(core::read_file(a / "dropper_drops.csv"), core::read_file(c / "dropper_drops.csv"));
}

TEST(Cli, ReplayRepublishesARecordingIdentically) {
  const fs::path src = fresh_dir("replay_src"), dst = fresh_dir("replay_dst");
  ASSERT_EQ(run_command(cli() + " run " + quoted((source_dir() / "worlds/drop.yaml").string()) +
                        " --duration 0.5 --out " + quoted(src)).rc, 0);
  fs::create_directories(dst);
  std::ofstream(dst / "replay.yaml") << "name: replay\nduration: 0.5\nplugins:\n"
                                        "  - type: replay\n    params: {file: "
                                     << (src / "topics.jsonl").string()
                                     << "}\n  - type: recorder\n    priority: 1\n";
  const auto r = run_command(cli() + " run " + quoted(dst / "replay.yaml") + " --out " + quoted(dst));
  ASSERT_EQ(r.rc, 0) << r.output;
  // Same messages, same order, same steps (sequence numbers differ: a new bus).
  auto strip = [](const std::string& text) {
    std::vector<nlohmann::json> out;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      auto j = nlohmann::json::parse(line);
      j.erase("seq");
      j.erase("t");
      out.push_back(j);
    }
    return out;
  };
  const auto original = strip(core::read_file(src / "topics.jsonl"));
  const auto replayed = strip(core::read_file(dst / "topics.jsonl"));
  ASSERT_FALSE(original.empty());
  EXPECT_EQ(original, replayed);
}

TEST(Cli, EveryMalformedWorldExitsWithTwoAndOneMessage) {
  const fs::path dir = source_dir() / "tests/fixtures/bad_worlds";
  int checked = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    SCOPED_TRACE(e.path().filename().string());
    const auto r = run_command(cli() + " run " + quoted(e.path()) + " --out " +
                                   quoted(fresh_dir("bad")), 20);
    EXPECT_EQ(r.rc, 2) << r.output;  // not 124 (hang), not a signal (crash)
    EXPECT_EQ(r.output.rfind("periskin: error: " + e.path().string(), 0), 0u) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

TEST(Cli, ArgumentsAndHelp) {
  EXPECT_EQ(run_command(cli() + " --version").output, "periskin 0.1.0\n");
  const auto help = run_command(cli() + " --help");
  EXPECT_EQ(help.rc, 0);
  EXPECT_NE(help.output.find("run"), std::string::npos);
  const auto run_help = run_command(cli() + " run --help");
  EXPECT_EQ(run_help.rc, 0);
  for (const char* opt : {"--seed", "--duration", "--out", "--realtime"}) {
    EXPECT_NE(run_help.output.find(opt), std::string::npos) << opt;
  }
  EXPECT_EQ(run_command(cli()).rc, 2);
  EXPECT_EQ(run_command(cli() + " run").rc, 2);
  EXPECT_EQ(run_command(cli() + " frobnicate").rc, 2);
  EXPECT_EQ(run_command(cli() + " run worlds/drop.yaml --duration -3").rc, 2);
  const auto missing = run_command(cli() + " run no_such_world.yaml");
  EXPECT_EQ(missing.rc, 2);
  EXPECT_EQ(missing.output, "periskin: error: no_such_world.yaml: no such file\n");
}

TEST(Cli, PluginsAreListedWithTheirParameters) {
  const auto r = run_command(cli() + " plugins --json");
  ASSERT_EQ(r.rc, 0) << r.output;
  const auto all = nlohmann::json::parse(r.output);
  bool found = false;
  for (const auto& p : all) {
    if (p["name"] == "drop") {
      found = true;
      EXPECT_EQ(p["origin"], "built-in");
      EXPECT_EQ(p["params"][0]["name"], "count");
    }
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace periskin::test
