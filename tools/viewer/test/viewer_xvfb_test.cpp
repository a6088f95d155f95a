// The viewer end to end under Xvfb (label integration): `periskin view` on the iCub forearm
// test world (viewer_test_world.h) with an input script — screenshots checked against the
// scene projected here (robot and taxel markers where they must be, taxel colours that change
// from silent to the activation colour map when the scripted drag brings the ball to the
// arm), the ball moved by the drag and the activations rising (from the viewer's --log), a
// drag and close through xdotool on the real window, and the clean ends: scripted close,
// no display, an unreachable display, a bad world file.
// Each test starts its own Xvfb (-displayfd picks a free display) and skips with a message
// when Xvfb (Debian package xvfb) or xdotool is missing. Screenshots are kept in
// build/test-artifacts/viewer/.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "engine/render/png_file.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"
#include "tools/viewer/orbit_camera.h"
#include "tools/viewer/skin_overlay.h"
#include "tools/viewer/test/viewer_test_world.h"

namespace periskin::viewer {
namespace {

using periskin::test::quoted;
using periskin::test::run_command;
using periskin::test::source_dir;

const std::filesystem::path kArtifacts = PERISKIN_ARTIFACTS_DIR;
const std::string kCli = PERISKIN_CLI_PATH;

std::string which(const std::string& program) {
  const auto r = run_command("sh -c 'command -v " + program + "'", 10);
  if (r.rc != 0) return "";
  std::string p = r.output;
  while (!p.empty() && (p.back() == '\n' || p.back() == '\r')) p.pop_back();
  return p;
}

/// An Xvfb server of this test process, on a free display.
class Xvfb {
 public:
  explicit Xvfb(const std::string& binary) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(fds[0]);
      const int null = ::open("/dev/null", O_WRONLY);  // Xvfb's notes on displays in use
      if (null >= 0) {
        ::dup2(null, 1);
        ::dup2(null, 2);
      }
      const std::string fd = std::to_string(fds[1]);
      ::execl(binary.c_str(), binary.c_str(), "-displayfd", fd.c_str(), "-screen", "0", "1024x768x24",
              "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[1]);
    std::string text;
    pollfd p{fds[0], POLLIN, 0};
    const auto t0 = std::chrono::steady_clock::now();
    while (text.find('\n') == std::string::npos &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30)) {
      if (::poll(&p, 1, 500) > 0) {
        char buf[64];
        const ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n <= 0) break;
        text.append(buf, static_cast<size_t>(n));
      }
    }
    ::close(fds[0]);
    if (!text.empty() && text.find('\n') != std::string::npos) display_ = ":" + text.substr(0, text.find('\n'));
  }
  ~Xvfb() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

std::vector<nlohmann::json> read_log(const std::filesystem::path& file) {
  std::vector<nlohmann::json> v;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) v.push_back(nlohmann::json::parse(line));
  return v;
}

Vec3 vec3(const nlohmann::json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }

Eigen::Vector3d pixel(const render::ColorImage& img, const Eigen::Vector2d& uv) {
  const int i = static_cast<int>(std::floor(uv.x())), j = static_cast<int>(std::floor(uv.y()));
  const std::uint8_t* p = img.at(i, j);
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

/// Distance (0..255 units) from a pixel to the activation colour map, and the activation.
double distance_to_colour_map(const Eigen::Vector3d& c, double* a_out) {
  double best = 1e9;
  for (int k = 1; k <= 2000; ++k) {
    const double a = k / 2000.0;
    const double d = (activation_colour(a).cast<double>() * 255.0 - c).norm();
    if (d < best) {
      best = d;
      if (a_out) *a_out = a;
    }
  }
  return best;
}

class ViewerXvfb : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string xvfb = which("Xvfb");
    if (xvfb.empty()) GTEST_SKIP() << "Xvfb not found: install the Debian package xvfb to run the viewer tests";
    server_ = std::make_unique<Xvfb>(xvfb);
    if (server_->display().empty()) GTEST_SKIP() << "Xvfb did not start (no display number on -displayfd)";
    std::filesystem::create_directories(kArtifacts);
  }
  std::string env() const { return "env DISPLAY=" + server_->display() + " "; }
  std::unique_ptr<Xvfb> server_;
};

/// A camera looking across the taxel normal at the ball's path (the drag plane then
/// contains the normal), the eye in front of the robot (-x).
OrbitCamera across(const test::TestWorld& w, double distance) {
  OrbitCamera c;
  c.target_W = w.p_W + 0.1 * w.n_W;
  c.distance = distance;
  c.pitch = 20.0 * M_PI / 180.0;
  const Vec3& n = w.n_W;
  const double A = n.x() * std::cos(c.pitch), B = n.y() * std::cos(c.pitch), C = -n.z() * std::sin(c.pitch);
  const double R = std::hypot(A, B), phi = std::atan2(B, A), dphi = std::acos(std::clamp(C / R, -1.0, 1.0));
  double best = 1e9;
  for (double yaw : {phi + dphi, phi - dphi}) {
    OrbitCamera t = c;
    t.yaw = yaw;
    if (t.eye_W().x() < best) {
      best = t.eye_W().x();
      c.yaw = yaw;
    }
  }
  return c;
}

std::string camera_flags(const OrbitCamera& c) {
  std::ostringstream s;
  s.precision(10);
  s << " --camera-target " << c.target_W.x() << " " << c.target_W.y() << " " << c.target_W.z()
    << " --camera-distance " << c.distance << " --camera-yaw " << c.yaw * 180.0 / M_PI
    << " --camera-pitch " << c.pitch * 180.0 / M_PI;
  return s.str();
}

/// A test's folder (emptied), its world, the camera and the drag's pixels: from the ball to
/// `goal_m` off the taxel along its normal.
struct DragSetup {
  std::filesystem::path dir;
  test::TestWorld w;
  OrbitCamera cam;
  Eigen::Vector2d ball_px, goal_px;
};

DragSetup drag_setup(const std::string& name, int W, int H, double goal_m) {
  DragSetup d;
  d.dir = kArtifacts / name;
  std::filesystem::remove_all(d.dir);
  d.w = test::write_test_world(d.dir / "world");
  d.cam = across(d.w, 0.55);
  d.ball_px = d.cam.project(W, H, d.w.ball_W);
  d.goal_px = d.cam.project(W, H, d.w.p_W + goal_m * d.w.n_W);
  return d;
}

TEST_F(ViewerXvfb, ScriptedDragMovesTheBallToTheArmAndTheTaxelsLightUp) {
  const int W = 800, H = 600;
  const DragSetup d = drag_setup("scripted", W, H, 0.03);
  const auto& [dir, w, cam, ball_px, goal_px] = d;
  ASSERT_GT((goal_px - ball_px).norm(), 100.0);  // the drag crosses the picture
  std::ostringstream script;
  script << "0.2 screenshot " << (dir / "before.png").string() << "\n";
  script << "0.3 mouse_down " << ball_px.x() << " " << ball_px.y() << "\n";
  for (int k = 1; k <= 20; ++k) {
    const Eigen::Vector2d uv = ball_px + (goal_px - ball_px) * (k / 20.0);
    script << 0.3 + 0.05 * k << " mouse_move " << uv.x() << " " << uv.y() << "\n";
  }
  script << "1.3 screenshot " << (dir / "after.png").string() << "\n"
         << "1.4 mouse_up\n1.4 select l_forearm/" << w.taxel_id << "\n1.4 key c\n1.4 key h\n"
         << "1.45 screenshot " << (dir / "panels.png").string() << "\n1.5 close\n";
  std::ofstream(dir / "script.txt") << script.str();

  const auto r = run_command(env() + kCli + " view " + quoted(w.file.string()) + " --size " + std::to_string(W) + "x" +
                                 std::to_string(H) + " --speed 0 --no-panels --script " +
                                 quoted((dir / "script.txt").string()) + " --log " + quoted((dir / "log.jsonl").string()) +
                                 " --out " + quoted((dir / "out").string()) + camera_flags(cam),
                             240);
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("periskin: view: window closed"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("GLFW"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "out/summary.json"));

  // The log: the ball followed the drag towards the taxel and the activations rose.
  const auto log = read_log(dir / "log.jsonl");
  ASSERT_GT(log.size(), 5u);
  EXPECT_LT((vec3(log.front()["objects"]["ball"]) - w.ball_W).norm(), 1e-6);
  double before_max = 0, during_max = 0, final_distance = 1e9;
  bool dragged = false;
  for (const auto& f : log) {
    const double t = f["t"].get<double>();
    const double a = f["max_activation"]["l_forearm"].get<double>();
    if (t < 0.3) before_max = std::max(before_max, a);
    if (t > 0.4 && t < 1.45) during_max = std::max(during_max, a);
    if (!f["drag"].is_null()) dragged = dragged || f["drag"] == "ball";
    if (t <= 1.4) final_distance = (vec3(f["objects"]["ball"]) - w.p_W).norm();
  }
  EXPECT_TRUE(dragged);
  EXPECT_EQ(before_max, 0.0);
  EXPECT_GT(during_max, 0.3);
  EXPECT_LT(final_distance, 0.08) << "the ball started 0.2 m from the taxel";

  // The screenshots against the projected scene.
  const render::ColorImage before = render::read_png(dir / "before.png");
  const render::ColorImage after = render::read_png(dir / "after.png");
  ASSERT_EQ(before.width, W);
  ASSERT_EQ(before.height, H);
  ASSERT_TRUE(std::filesystem::exists(dir / "panels.png"));
  runner::Simulation sim(world::load_world_file(w.file), dir / "probe_out");
  for (int k = 0; k < 200; ++k) sim.step();  // the first screenshot's time (the arm holds its pose)
  const auto& world = sim.world();
  // Robot present: the robot's link origins in the picture are not background.
  const Eigen::Vector3d background(0.62 * 255, 0.66 * 255, 0.70 * 255);
  int links = 0, on_robot = 0;
  for (const auto id : world.body_ids()) {
    if (world.info(id).kind != world::BodyKind::kRobotLink) continue;
    double z = 0;
    const Eigen::Vector2d uv = cam.project(W, H, world.pose(id).translation(), &z);
    if (z <= 0 || uv.x() < 2 || uv.y() < 2 || uv.x() > W - 3 || uv.y() > H - 3) continue;
    ++links;
    on_robot += (pixel(before, uv) - background).norm() > 6.0;
  }
  EXPECT_GE(links, 5);
  EXPECT_GE(on_robot, links * 8 / 10) << on_robot << " of " << links;
  EXPECT_LT((pixel(before, {1.5, 1.5}) - background).norm(), 3.0);  // a corner is background
  // Taxel markers: visible ones (silent colour before) turn to the colour map after.
  SkinOverlay overlay(sim.spec(), world);
  const Eigen::Vector3d silent = kSilentColour.cast<double>() * 255.0;
  int visible = 0, lit = 0;
  double max_a = 0;
  bool taxel_lit = false, taxel_visible = false;
  const auto& taxels = overlay.parts()[0].layout.taxels();
  for (size_t i = 0; i < taxels.size(); ++i) {
    Vec3 p, n;
    overlay.taxel_W(world, {0, static_cast<int>(i)}, p, n);
    double z = 0;
    const Eigen::Vector2d uv = cam.project(W, H, p + SkinOverlay::kMarkerLift * n, &z);
    if (z <= 0 || uv.x() < 1 || uv.y() < 1 || uv.x() > W - 2 || uv.y() > H - 2) continue;
    if ((pixel(before, uv) - silent).norm() > 3.0) continue;  // hidden or off its marker
    ++visible;
    const Eigen::Vector3d c = pixel(after, uv);
    double a = 0;
    if ((c - silent).norm() > 20.0 && distance_to_colour_map(c, &a) < 4.0) {
      ++lit;
      max_a = std::max(max_a, a);
      if (taxels[i].id == w.taxel_id) taxel_lit = true;
    }
    if (taxels[i].id == w.taxel_id) taxel_visible = true;
  }
  EXPECT_GE(visible, 20);
  EXPECT_GE(lit, 3) << "of " << visible << " visible taxels";
  EXPECT_GT(max_a, 0.3);
  EXPECT_LE(max_a, during_max + 0.01);
  if (taxel_visible) EXPECT_TRUE(taxel_lit) << "taxel " << w.taxel_id;
  std::printf("viewer: %d of %d visible taxels lit (max a %.2f from pixels, %.2f logged); %s\n", lit, visible,
              max_a, during_max, r.output.substr(r.output.rfind("window closed")).c_str());
}

TEST_F(ViewerXvfb, XdotoolDragsTheBallInTheRealWindowAndKeyQCloses) {
  const std::string xdotool = which("xdotool");
  if (xdotool.empty()) GTEST_SKIP() << "xdotool not found: install the Debian package xdotool";
  const DragSetup d = drag_setup("xdotool", 640, 480, 0.05);
  const auto& [dir, w, cam, ball_px, goal_px] = d;
  const auto log_file = dir / "log.jsonl";
  // The viewer in the background; xdotool moves the real pointer (XTEST) over its window,
  // which sits at the screen's top-left corner (no window manager under Xvfb).
  const std::string viewer = env() + "timeout 90 " + kCli + " view " + quoted(w.file.string()) + " --size 640x480 --no-panels --log " +
                             quoted(log_file.string()) + " --out " + quoted((dir / "out").string()) + camera_flags(cam) +
                             " > " + quoted((dir / "viewer.txt").string()) + " 2>&1; echo $? > " +
                             quoted((dir / "rc.txt").string());
  std::thread bg([&] { std::system(viewer.c_str()); });
  auto frames = [&] { return read_log(log_file).size(); };
  for (int i = 0; i < 600 && frames() < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_GE(frames(), 3u) << "the viewer did not start";
  auto xdo = [&](const std::string& args) {
    const auto r = run_command(env() + xdotool + " " + args, 20);
    EXPECT_EQ(r.rc, 0) << args << ": " << r.output;
  };
  auto at = [](const Eigen::Vector2d& p) {
    return std::to_string(static_cast<int>(std::lround(p.x()))) + " " + std::to_string(static_cast<int>(std::lround(p.y())));
  };
  xdo("search --sync --name 'periskin view' windowmove %@ 0 0");
  xdo("mousemove " + at(ball_px));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  xdo("mousedown 1");
  for (int k = 1; k <= 10; ++k) {
    xdo("mousemove " + at(ball_px + (goal_px - ball_px) * (k / 10.0)));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // the ball catches up
  xdo("mouseup 1");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  xdo("key q");
  bg.join();
  std::ifstream rc_in(dir / "rc.txt");
  int rc = -1;
  rc_in >> rc;
  std::ifstream out_in(dir / "viewer.txt");
  const std::string out((std::istreambuf_iterator<char>(out_in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("periskin: view: window closed"), std::string::npos) << out;
  const auto log = read_log(log_file);
  ASSERT_FALSE(log.empty());
  const double start = (vec3(log.front()["objects"]["ball"]) - w.p_W).norm();
  const double end = (vec3(log.back()["objects"]["ball"]) - w.p_W).norm();
  EXPECT_NEAR(start, 0.2, 1e-6);
  EXPECT_LT(end, 0.12) << "xdotool's drag should have brought the ball about 15 cm closer";
}

TEST_F(ViewerXvfb, ScreenshotAfterSecondsSavesOnePictureThenClosesAndKeysSteerTheWorld) {
  const auto dir = kArtifacts / "screenshot_after";
  std::filesystem::remove_all(dir);
  const auto shot = dir / "view.png";
  // Keys on the way: o (every controller off, over the bus) and l (learning on).
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "keys.txt") << "0.02 key o\n0.04 key l\n";
  const auto r = run_command(env() + kCli + " view " + quoted((source_dir() / "worlds/viewer_demo.yaml").string()) +
                                 " --size 480x320 --speed 0 --script " + quoted((dir / "keys.txt").string()) +
                                 " --screenshot " + quoted(shot.string()) +
                                 " --after 0.1 --log " + quoted((dir / "log.jsonl").string()) + " --out " +
                                 quoted((dir / "out").string()),
                             120);
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("screenshot " + shot.string() + " (t = 0.100 s)"), std::string::npos) << r.output;
  const render::ColorImage img = render::read_png(shot);
  EXPECT_EQ(img.width, 480);
  EXPECT_EQ(img.height, 320);
  const auto log = read_log(dir / "log.jsonl");
  ASSERT_FALSE(log.empty());
  EXPECT_NEAR(log.back()["t"].get<double>(), 0.1, 1e-9);  // closed right after the capture
  EXPECT_EQ(log.front()["controllers"]["ctl"]["behaviour"], "avoid");
  EXPECT_EQ(log.front()["learning"]["pps"], false);
  // The controller's own state messages report the behaviour it was switched to.
  EXPECT_EQ(log.back()["controllers"]["ctl"]["behaviour"], "off");
  EXPECT_EQ(log.back()["learning"]["pps"], true);
}

TEST(Viewer, AnUnreachableDisplayAndNoDisplayEndWithOneClearMessage) {
  const auto dir = kArtifacts / "no_display";
  const test::TestWorld w = test::write_test_world(dir / "world");
  const auto none = run_command("env -u DISPLAY -u WAYLAND_DISPLAY " + kCli + " view " + quoted(w.file.string()), 60);
  EXPECT_EQ(none.rc, 1) << none.output;
  EXPECT_NE(none.output.find("periskin: error: view: no display: DISPLAY is not set"), std::string::npos) << none.output;
  EXPECT_EQ(std::count(none.output.begin(), none.output.end(), '\n'), 1) << none.output;
  const auto bad = run_command("env DISPLAY=:987 " + kCli + " view " + quoted(w.file.string()), 60);
  EXPECT_EQ(bad.rc, 1) << bad.output;
  EXPECT_NE(bad.output.find("periskin: error: view: cannot open the display ':987'"), std::string::npos) << bad.output;
  EXPECT_EQ(std::count(bad.output.begin(), bad.output.end(), '\n'), 1) << bad.output;
}

TEST(Viewer, ABadWorldFileGivesTheLoadersLocatedErrorAndExit2) {
  const auto file = source_dir() / "tests/fixtures/bad_worlds/04_negative_time_step.yaml";
  const auto r = run_command(kCli + " view " + quoted(file.string()), 60);
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("periskin: error: " + file.string() + ":"), std::string::npos) << r.output;
  const auto good = source_dir() / "worlds/viewer_demo.yaml";
  const auto s = run_command(kCli + " view " + quoted(good.string()) + " --script /nonexistent.txt", 60);
  EXPECT_EQ(s.rc, 2) << s.output;
  EXPECT_NE(s.output.find("/nonexistent.txt: expected a readable input script"), std::string::npos) << s.output;
}

}  // namespace
}  // namespace periskin::viewer
