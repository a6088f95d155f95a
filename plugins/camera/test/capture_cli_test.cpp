// `periskin capture` end to end (files, JSON content, determinism) and the messages of the
// CLI when EGL cannot give a context (forced with glvnd's vendor list and periskin's own
// PERISKIN_EGL_* variables).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/render/camera_intrinsics.h"
#include "engine/render/png_file.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace periskin::test {
namespace {

namespace fs = std::filesystem;

std::string periskin() { return quoted((binary_dir() / "bin/periskin").string()); }
std::string world(const std::string& name) { return quoted((source_dir() / "worlds" / name).string()); }

std::string bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(bytes(p)); }

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  return d;
}

TEST(CaptureCommand, WritesImagesIntrinsicsExtrinsicsAndGroundTruth) {
  const fs::path out = fresh_dir("periskin_capture_a");
  const auto r = run_command(periskin() + " capture " + world("icub_cameras.yaml") +
                             " --frames 3 --out " + quoted(out.string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("captured 3 frames of 2 cameras"), std::string::npos) << r.output;
  for (const char* f : {"capture.json", "frame_000000.json", "frame_000002.json",
                        "frame_000000_left.png", "frame_000000_right.png",
                        "frame_000000_left_depth.png", "frame_000002_right_depth.png"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  EXPECT_FALSE(fs::exists(out / "frame_000003.json"));
  const nlohmann::json index = read_json(out / "capture.json");
  EXPECT_EQ(index["frames"].size(), 3u);
  EXPECT_EQ(index["seed"], 1);
  EXPECT_DOUBLE_EQ(index["cameras"]["left"]["intrinsics"]["fx"].get<double>(), 257.34);

  const nlohmann::json f0 = read_json(out / "frame_000000.json");
  const nlohmann::json f1 = read_json(out / "frame_000001.json");
  EXPECT_EQ(f0["step"], 0);
  EXPECT_NEAR(f1["t"].get<double>() - f0["t"].get<double>(), 1.0 / 30, 1.5e-3);  // 30 Hz
  const auto& left = f0["cameras"]["left"];
  EXPECT_EQ(left["image"], "frame_000000_left.png");
  EXPECT_EQ(left["frame"], "l_eye");
  EXPECT_EQ(left["intrinsics"]["K"][0][2].get<double>(), 160.0);
  EXPECT_EQ(left["intrinsics"]["width"], 320);
  // Ground truth: every object and robot link; the red ball projects onto red pixels.
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  bool found = false;
  size_t links = 0;
  for (const auto& b : f0["bodies"]) {
    if (b["kind"] == "robot_link") ++links;
    if (b["name"] == "red_ball") {
      found = true;
      p_W = Eigen::Vector3d(b["p_WB"][0], b["p_WB"][1], b["p_WB"][2]);
    }
  }
  ASSERT_TRUE(found);
  EXPECT_GT(links, 20u);
  EXPECT_TRUE(f0["robots"]["icub"]["joints"].contains("neck_pitch"));
  Eigen::Matrix4d X_WC;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) X_WC(i, j) = left["X_WC"]["matrix"][i][j];
  }
  const Eigen::Vector3d p_C = (X_WC.inverse() * p_W.homogeneous()).head<3>();
  ASSERT_GT(p_C.z(), 0);
  render::CameraIntrinsics k;
  const Eigen::Vector2d uv = k.project(p_C);
  const render::ColorImage img = render::read_png(out / "frame_000000_left.png");
  ASSERT_EQ(img.width, 320);
  ASSERT_GE(uv.x(), 0);
  ASSERT_LT(uv.x(), 320);
  ASSERT_GE(uv.y(), 0);
  ASSERT_LT(uv.y(), 240);
  const std::uint8_t* px = img.at(static_cast<int>(uv.x()), static_cast<int>(uv.y()));
  EXPECT_GT(px[0], 2 * px[1]) << "red ball pixel";
  EXPECT_GT(px[0], 2 * px[2]) << "red ball pixel";
  int w = 0, h = 0;
  const auto mm = render::read_png_gray16(out / "frame_000000_left_depth.png", w, h);
  const double z_mm = mm[static_cast<size_t>(uv.y()) * 320 + static_cast<size_t>(uv.x())];
  EXPECT_NEAR(z_mm, (p_C.z() - 0.025) * 1000.0, 5.0) << "depth of the ball's front, mm";

  // Deterministic: the same bytes in every file.
  const fs::path again = fresh_dir("periskin_capture_b");
  const auto r2 = run_command(periskin() + " capture " + world("icub_cameras.yaml") +
                              " --frames 3 --out " + quoted(again.string()));
  ASSERT_EQ(r2.rc, 0) << r2.output;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().filename() == "capture.json") continue;  // names its output folder? no: world path only
    EXPECT_EQ(bytes(e.path()), bytes(again / e.path().filename())) << e.path().filename();
  }
  EXPECT_EQ(bytes(out / "capture.json"), bytes(again / "capture.json"));
  fs::remove_all(out);
  fs::remove_all(again);
}

TEST(CaptureCommand, OneCameraEverySecondsAndBadInput) {
  const fs::path out = fresh_dir("periskin_capture_c");
  const auto r = run_command(periskin() + " capture " + world("icub_cameras.yaml") +
                             " --camera right --every 0.25 --frames 2 --no-depth --out " +
                             quoted(out.string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "frame_000001_right.png"));
  EXPECT_FALSE(fs::exists(out / "frame_000000_left.png"));
  EXPECT_FALSE(fs::exists(out / "frame_000000_right_depth.png"));
  const nlohmann::json f0 = read_json(out / "frame_000000.json");
  const nlohmann::json f1 = read_json(out / "frame_000001.json");
  EXPECT_NEAR(f1["t"].get<double>() - f0["t"].get<double>(), 0.25, 1e-9);
  fs::remove_all(out);
  // A world without a robot, a bad camera name: bad input (exit 2).
  const auto nr = run_command(periskin() + " capture " + world("drop.yaml") + " --out " +
                              quoted(out.string()));
  EXPECT_EQ(nr.rc, 2) << nr.output;
  EXPECT_NE(nr.output.find("needs a robot"), std::string::npos) << nr.output;
  const auto bad = run_command(periskin() + " capture " + world("icub_cameras.yaml") +
                               " --camera middle --out " + quoted(out.string()));
  EXPECT_EQ(bad.rc, 2) << bad.output;
  fs::remove_all(out);
}

TEST(CaptureCommand, NoEglGivesOneClearMessage) {
  const fs::path out = fresh_dir("periskin_capture_d");
  // glvnd finds no EGL vendor: neither platform exists.
  const auto r = run_command("env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/none.json " + periskin() +
                             " capture " + world("icub_cameras.yaml") + " --out " +
                             quoted(out.string()));
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("no headless OpenGL 3.3 context from EGL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("surfaceless platform"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("device platform"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("libegl-mesa0"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  // The device platform only, with a device that does not exist; through `periskin run`
  // the message is located at the camera block of the world file.
  const auto d = run_command("env PERISKIN_EGL_PLATFORM=device PERISKIN_EGL_DEVICE=99 " + periskin() +
                             " run " + world("icub_cameras.yaml") + " --no-progress --out " +
                             quoted(out.string()));
  EXPECT_EQ(d.rc, 1) << d.output;
  EXPECT_NE(d.output.find("device 99"), std::string::npos) << d.output;
  EXPECT_NE(d.output.find("icub_cameras.yaml:"), std::string::npos) << d.output;
  EXPECT_EQ(d.output.find("surfaceless platform"), std::string::npos) << d.output;
  fs::remove_all(out);
}

}  // namespace
}  // namespace periskin::test
