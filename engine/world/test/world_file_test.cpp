// World files: a valid file parses into the spec; each malformed fixture in
// tests/fixtures/bad_worlds gives its expected message (first line `# expect: ...`) at its
// expected position (`# at: line:col`), as a core::InputError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "tests/support/test_paths.h"

namespace periskin::world {
namespace {

namespace fs = std::filesystem;

TEST(WorldFile, ParsesTheDefaultWorld) {
  const WorldSpec w = load_world_file(test::source_dir() / "worlds/drop.yaml");
  EXPECT_EQ(w.name, "drop");
  EXPECT_EQ(w.seed, 1u);
  EXPECT_DOUBLE_EQ(w.physics.time_step, 0.001);
  EXPECT_EQ(w.physics.substeps, 2);
  ASSERT_EQ(w.objects.size(), 2u);
  EXPECT_EQ(w.objects[1].name, "table");
  EXPECT_EQ(w.objects[1].motion, Motion::kStatic);
  EXPECT_TRUE(w.objects[1].X_WB.translation().isApprox(Vec3(0, 0, 0.5)));
  ASSERT_EQ(w.plugins.size(), 3u);
  EXPECT_EQ(w.plugins[1].type, "ground_truth");
  EXPECT_DOUBLE_EQ(w.plugins[1].rate_hz, 50.0);
  EXPECT_EQ(w.plugins[2].priority, 100);
}

TEST(WorldFile, PoseKeysAndDefaults) {
  const fs::path f = fs::temp_directory_path() / "periskin_pose_test.yaml";
  std::ofstream(f) << "objects:\n  - name: c\n    capsule: {radius: 0.02, length: 0.1}\n"
                      "    position: [1, 2, 3]\n    rpy_deg: [0, 0, 90]\n    mass: 0.5\n";
  const WorldSpec w = load_world_file(f);
  EXPECT_EQ(w.name, "periskin_pose_test");  // default: file stem
  ASSERT_EQ(w.objects.size(), 1u);
  const auto& o = w.objects[0];
  EXPECT_EQ(o.shape.type, ShapeType::kCapsule);
  EXPECT_TRUE(o.X_WB.translation().isApprox(Vec3(1, 2, 3)));
  EXPECT_TRUE((o.X_WB.linear() * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-12));
  fs::remove(f);
}

TEST(WorldFile, MissingFileIsNamed) {
  try {
    load_world_file("does/not/exist.yaml");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "does/not/exist.yaml: no such file");
  }
}

struct Expectation {
  std::string message;
  std::string at;  // "line:col" or empty
};

Expectation read_expectation(const fs::path& f) {
  std::ifstream in(f);
  Expectation e;
  std::string line;
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
    if (line.rfind("# expect: ", 0) == 0) e.message = line.substr(10);
    if (line.rfind("# at: ", 0) == 0) e.at = line.substr(6);
  }
  return e;
}

TEST(WorldFile, EveryMalformedFixtureGivesItsLocatedMessage) {
  const fs::path dir = test::source_dir() / "tests/fixtures/bad_worlds";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 15u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.filename().string());
    const Expectation want = read_expectation(f);
    ASSERT_FALSE(want.message.empty()) << "fixture without '# expect:'";
    std::string got;
    try {
      WorldSpec spec = load_world_file(f);
      runner::Simulation sim(std::move(spec), fs::temp_directory_path() / "periskin_bad_world");
      ADD_FAILURE() << "no error for " << f;
      continue;
    } catch (const core::InputError& e) {
      got = e.what();
    }
    EXPECT_NE(got.find(want.message), std::string::npos) << "message: " << got;
    EXPECT_EQ(got.rfind(f.string(), 0), 0u) << "message does not start with the file: " << got;
    if (!want.at.empty()) {
      EXPECT_NE(got.find(f.string() + ":" + want.at + ": "), std::string::npos)
          << "expected position " << want.at << " in: " << got;
    }
  }
}

}  // namespace
}  // namespace periskin::world
