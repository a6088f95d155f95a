// An out-of-tree plugin built as a shared library against the build tree's periskin
// package, found on PERISKIN_PLUGIN_PATH and run from a world file; and the ways loading
// and configuring a plugin can go wrong, each a clear error with exit code 2.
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

class OutOfTreePlugin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // CTest runs each case as its own process, possibly in parallel: the plugin is built
    // once under a lock, and rebuilt only when out of date.
    work_ = binary_dir() / "out_of_tree_plugin";
    fs::create_directories(work_);
    const std::string lock = "flock " + quoted(work_ / ".lock") + " ";
    const auto cfg = run_command(
        lock + "cmake -S " + quoted(source_dir() / "tests/fixtures/out_of_tree_plugin") + " -B " +
            quoted(work_ / "build") + " -DCMAKE_BUILD_TYPE=Release -DBUILD_STALE_COPY=ON -Dperiskin_DIR=" +
            quoted(binary_dir()),
        300);
    ASSERT_EQ(cfg.rc, 0) << cfg.output;
    const auto build = run_command(lock + "cmake --build " + quoted(work_ / "build") + " -j2", 300);
    ASSERT_EQ(build.rc, 0) << build.output;
  }

  static CommandResult run_world(const std::string& name, const std::string& plugins_yaml,
                                 const std::string& plugin_path) {
    const fs::path world = work_ / (name + ".yaml");
    std::ofstream(world) << "name: " << name << "\nduration: 2.0\nplugins:\n" << plugins_yaml;
    const std::string env = plugin_path.empty() ? "env -u PERISKIN_PLUGIN_PATH "
                                                : "env PERISKIN_PLUGIN_PATH=" + quoted(plugin_path) + " ";
    return run_command(env + quoted((binary_dir() / "bin/periskin").string()) + " run " +
                           quoted(world) + " --out " + quoted(work_ / ("out_" + name)),
                       60);
  }

  static std::string plugin_dir() { return (work_ / "build").string(); }
  static fs::path work_;
};

fs::path OutOfTreePlugin::work_;

TEST_F(OutOfTreePlugin, IsFoundConfiguredAndRuns) {
  const auto r = run_world("wave", "  - type: wave\n    params: {amplitude: 0.1, frequency_hz: 2}\n",
                           "/nonexistent:" + plugin_dir());
  ASSERT_EQ(r.rc, 0) << r.output;
  const auto summary = nlohmann::json::parse(core::read_file(work_ / "out_wave/summary.json"));
  // 2 Hz for 2 s: the velocity reverses 8 times (cos changes sign twice per period).
  EXPECT_EQ(summary["plugins"]["wave"]["turns"], 8);
  const auto listed = run_command("env PERISKIN_PLUGIN_PATH=" + quoted(plugin_dir()) + " " +
                                  quoted((binary_dir() / "bin/periskin").string()) +
                                  " plugins --load wave --json");
  ASSERT_EQ(listed.rc, 0) << listed.output;
  EXPECT_NE(listed.output.find("libperiskin_wave.so"), std::string::npos);
}

TEST_F(OutOfTreePlugin, MissingPluginIsNamed) {
  const auto r = run_world("missing", "  - type: wave\n    params: {amplitude: 0.1}\n", "");
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("unknown plugin type 'wave'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("PERISKIN_PLUGIN_PATH (unset)"), std::string::npos) << r.output;
}

TEST_F(OutOfTreePlugin, StaleLibraryIsRefused) {
  const auto r = run_world("stale", "  - type: wave_stale\n    params: {amplitude: 0.1}\n", plugin_dir());
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("stale plugin: built for plugin ABI 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rebuild the plugin"), std::string::npos) << r.output;
}

TEST_F(OutOfTreePlugin, MissingRequiredParameter) {
  const auto r = run_world("noamp", "  - type: wave\n", plugin_dir());
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("missing required parameter 'amplitude'"), std::string::npos) << r.output;
}

TEST_F(OutOfTreePlugin, UnknownParameter) {
  const auto r = run_world("unknown", "  - type: wave\n    params: {amplitude: 0.1, amplitdue: 2}\n",
                           plugin_dir());
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("unknown parameter 'amplitdue'"), std::string::npos) << r.output;
}

TEST_F(OutOfTreePlugin, ValueOutOfRange) {
  const auto r = run_world("range", "  - type: wave\n    params: {amplitude: 0.1, frequency_hz: 500}\n",
                           plugin_dir());
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("frequency_hz: expected a number in [1e-06, 100] Hz, got '500'"),
            std::string::npos)
      << r.output;
}

TEST_F(OutOfTreePlugin, NotAPluginLibrary) {
  // Any shared library that is not a periskin plugin.
  fs::copy_file(binary_dir() / "lib/libperiskin.so", work_ / "libperiskin_fake.so",
                fs::copy_options::overwrite_existing);
  const auto r = run_world("fake", "  - type: fake\n", work_.string());
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("not a periskin plugin"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace periskin::test
