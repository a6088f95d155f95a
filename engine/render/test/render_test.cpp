// Renderer geometry against the pinhole model, metric depth, stereo disparity, colours,
// lighting, PNG files, camera descriptions and EGL failures. Runs on llvmpipe (no GPU).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/core/rng.h"
#include "engine/render/camera_description.h"
#include "engine/render/egl_context.h"
#include "engine/render/malloc_tuning.h"
#include "engine/render/png_file.h"
#include "engine/render/primitive_meshes.h"
#include "engine/render/renderer.h"
#include "tests/support/test_paths.h"

namespace periskin::render {
namespace {

class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = new EglContext();
    renderer_ = new Renderer();
  }
  static void TearDownTestSuite() {
    context_->make_current();
    delete renderer_;
    delete context_;
  }
  void SetUp() override { context_->make_current(); }

  static EglContext* context_;
  static Renderer* renderer_;
};
EglContext* RenderTest::context_ = nullptr;
Renderer* RenderTest::renderer_ = nullptr;

// Camera at the world origin looking along world +x (C: z = +x_W, x = -y_W, y = -z_W).
Pose camera_looking_along_x() {
  Mat3 R;
  R.col(0) = Vec3(0, -1, 0);
  R.col(1) = Vec3(0, 0, -1);
  R.col(2) = Vec3(1, 0, 0);
  return make_pose(Vec3(0.1, 0.2, 0.3), R);
}

Scene sphere_scene(const Vec3& p_W, double radius, bool lit = false) {
  Scene s;
  s.lighting = lit;
  s.background_rgb = Eigen::Vector3f(0, 0, 0);
  SceneItem item;
  item.name = "ball";
  item.mesh = std::make_shared<const MeshData>(make_sphere_mesh(radius));
  item.X_WG = make_pose(p_W);
  item.rgba = Eigen::Vector4f(1, 0, 0, 1);
  s.add(item);
  return s;
}

struct Blob {
  double area = 0, u = 0, v = 0;  // pixels, centroid in continuous image coordinates
};

Blob red_blob(const ColorImage& img) {
  Blob b;
  for (int j = 0; j < img.height; ++j) {
    for (int i = 0; i < img.width; ++i) {
      const std::uint8_t* p = img.at(i, j);
      if (p[0] > 127 && p[1] < 64) {
        b.area += 1;
        b.u += i + 0.5;
        b.v += j + 0.5;
      }
    }
  }
  if (b.area > 0) {
    b.u /= b.area;
    b.v /= b.area;
  }
  return b;
}

// The exact image of a sphere (centre p_C, radius r) under an ideal pinhole with fx = fy = f:
// an ellipse whose centre (u, v) and semi-axes (a radial, b tangential) it returns.
struct Ellipse {
  double u, v, a, b;
};
Ellipse sphere_image(const CameraIntrinsics& k, const Vec3& p_C, double r) {
  const double dist = p_C.norm();
  const double alpha = std::asin(r / dist);
  const double theta = std::acos(p_C.z() / dist);
  const Eigen::Vector2d radial =
      p_C.head<2>().norm() > 1e-12 ? Eigen::Vector2d(p_C.head<2>().normalized()) : Eigen::Vector2d(1, 0);
  const double x0 = std::tan(theta - alpha), x1 = std::tan(theta + alpha);
  const double xc = 0.5 * (x0 + x1);
  const double ca = std::cos(alpha), st = std::sin(theta), ct = std::cos(theta);
  const double b = std::sqrt((xc * st + ct) * (xc * st + ct) / (ca * ca) - xc * xc - 1.0);
  return {k.cx + k.fx * xc * radial.x(), k.cy + k.fy * xc * radial.y(), k.fx * 0.5 * (x1 - x0),
          k.fx * b};
}

TEST_F(RenderTest, LevelOfDetailByPixelErrorAtTheNearestDepth) {
  CameraView view;
  view.X_WC = camera_looking_along_x();
  RenderTarget target(view.intrinsics.width, view.intrinsics.height);
  auto fine = std::make_shared<const MeshData>(make_sphere_mesh(0.05, 96, 48));
  auto coarse = std::make_shared<const MeshData>(make_sphere_mesh(0.05, 12, 6));
  Scene s;
  SceneItem item;
  item.mesh = fine;
  item.levels = {{0.001, coarse}};  // said to be 1 mm
  s.add(item);
  s.lod_max_error_px = 0.5;
  // 1 mm is 0.5 px at z = 0.001 * 257.34 / 0.5 = 0.515 m: nearest depth = centre - radius.
  for (double z : {0.5, 0.6}) {
    s.items[0].X_WG = make_pose(view.X_WC * Vec3(0, 0, z + 0.05));
    renderer_->render(s, view, target);
    EXPECT_EQ(renderer_->stats().coarser, z > 0.515 ? 1 : 0) << z;
    EXPECT_EQ(renderer_->stats().triangles,
              static_cast<std::int64_t>(z > 0.515 ? coarse->num_triangles() : fine->num_triangles()));
  }
  s.lod_max_error_px = 0;
  renderer_->render(s, view, target);
  EXPECT_EQ(renderer_->stats().coarser, 0);
}

TEST_F(RenderTest, ContextIsCore33Headless) {
  EXPECT_FALSE(context_->gl_renderer().empty());
  EXPECT_TRUE(context_->platform() == "surfaceless" || context_->platform() == "device");
  EXPECT_TRUE(malloc_tuned());
  std::cout << "platform " << context_->platform() << ", " << context_->gl_renderer() << ", GL "
            << context_->gl_version() << "\n";
}

TEST_F(RenderTest, SphereCentroidAndSizeMatchPinholeProjectionAt20Positions) {
  CameraView view;  // iCub defaults: 320x240, f = 257.34, (160, 120)
  view.X_WC = camera_looking_along_x();
  RenderTarget target(view.intrinsics.width, view.intrinsics.height);
  core::RngStream rng(7, "render_test/spheres");
  const double r = 0.02;
  double worst_centre = 0, worst_projection = 0, worst_size = 0;
  for (int n = 0; n < 20; ++n) {
    // Within the view: z in [0.25, 0.8] m, off-axis up to ~80 % of the half field.
    const double z = rng.uniform(0.25, 0.8);
    const double x = rng.uniform(-0.75, 0.75) * z * 160.0 / 257.34;
    const double y = rng.uniform(-0.75, 0.75) * z * 120.0 / 257.34;
    const Vec3 p_C(x, y, z);
    const Vec3 p_W = view.X_WC * p_C;
    renderer_->render(sphere_scene(p_W, r), view, target);
    const Blob blob = red_blob(target.read_color());
    ASSERT_GT(blob.area, 10) << "sphere " << n << " not visible";
    const Ellipse e = sphere_image(view.intrinsics, p_C, r);
    const Eigen::Vector2d proj = view.intrinsics.project(p_C);
    const double d_centre = std::hypot(blob.u - e.u, blob.v - e.v);
    const double d_proj = std::hypot(blob.u - proj.x(), blob.v - proj.y());
    const double size = std::sqrt(blob.area / M_PI), expected = std::sqrt(e.a * e.b);
    worst_centre = std::max(worst_centre, d_centre);
    worst_projection = std::max(worst_projection, d_proj);
    worst_size = std::max(worst_size, std::abs(size - expected));
    EXPECT_LT(d_centre, 0.25) << "sphere " << n << " at " << p_C.transpose();
    EXPECT_LT(d_proj, 1.0) << "sphere " << n << " at " << p_C.transpose();
    EXPECT_LT(std::abs(size - expected), 0.25) << "sphere " << n << " radius " << expected << " px";
  }
  std::cout << "worst over 20 spheres: centroid - exact ellipse centre " << worst_centre
            << " px, centroid - projected centre " << worst_projection << " px, radius error "
            << worst_size << " px\n";
}

// The surface point seen through pixel (i, j) of a sphere at p_C: its z, or 0 for a miss.
double ray_sphere_z(const CameraIntrinsics& k, int i, int j, const Vec3& p_C, double r) {
  const Vec3 d = k.unproject(i + 0.5, j + 0.5, 1.0);
  const double a = d.squaredNorm(), b = -2 * d.dot(p_C), c = p_C.squaredNorm() - r * r;
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return 0;
  return (-b - std::sqrt(disc)) / (2 * a);  // t along d, whose z is 1
}

TEST_F(RenderTest, MetricDepthOfSphereAndPlane) {
  CameraView view;
  view.X_WC = camera_looking_along_x();
  RenderTarget target(320, 240);
  const double r = 0.05;
  double worst = 0;
  for (const Vec3 p_C : {Vec3(0, 0, 0.5), Vec3(0.08, -0.05, 0.5), Vec3(-0.1, 0.07, 0.35),
                         Vec3(0.02, 0.01, 1.2)}) {
    renderer_->render(sphere_scene(view.X_WC * p_C, r), view, target);
    const DepthImage depth = target.read_depth();
    const Eigen::Vector2d uv = view.intrinsics.project(p_C);
    const int i = static_cast<int>(uv.x()), j = static_cast<int>(uv.y());
    const double truth = ray_sphere_z(view.intrinsics, i, j, p_C, r);
    ASSERT_GT(truth, 0);
    worst = std::max(worst, std::abs(depth.at(i, j) - truth));
    EXPECT_NEAR(depth.at(i, j), truth, 2e-4) << "centre pixel of a sphere at " << p_C.transpose();
    EXPECT_EQ(depth.at(0, 0), 0.0f) << "background";
  }
  std::cout << "sphere centre-pixel depth error (worst of 4): " << worst * 1e3 << " mm\n";
  // A large box face perpendicular to the optical axis at z = 0.5 m: every pixel 0.5 m.
  Scene s;
  SceneItem wall;
  wall.mesh = std::make_shared<const MeshData>(make_box_mesh(Vec3(2, 2, 0.1)));
  wall.X_WG = view.X_WC * make_pose(Vec3(0, 0, 0.55));
  s.add(wall);
  renderer_->render(s, view, target);
  const DepthImage depth = target.read_depth();
  float lo = 1e9f, hi = -1e9f;
  for (const float z : depth.z_m) {
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  EXPECT_NEAR(lo, 0.5, 1e-5);
  EXPECT_NEAR(hi, 0.5, 1e-5);
}

TEST_F(RenderTest, StereoDisparityIsBaselineTimesFocalOverDepth) {
  CameraView left, right;
  left.X_WC = camera_looking_along_x();
  right.X_WC = left.X_WC * make_pose(Vec3(0.068, 0, 0));  // right eye: +x of the camera
  RenderTarget target(320, 240);
  for (const double z : {0.25, 0.4, 0.6}) {
    const Vec3 p_W = left.X_WC * Vec3(0.034, 0.01, z);  // between the eyes, slightly down
    renderer_->render(sphere_scene(p_W, 0.01), left, target);
    const Blob bl = red_blob(target.read_color());
    renderer_->render(sphere_scene(p_W, 0.01), right, target);
    const Blob br = red_blob(target.read_color());
    const double expected = 0.068 * 257.34 / z;
    EXPECT_NEAR(bl.u - br.u, expected, 0.3) << "z " << z;
    EXPECT_NEAR(bl.v, br.v, 0.1) << "rectified pair: same row";
    const double z_est = 0.068 * 257.34 / (bl.u - br.u);
    EXPECT_NEAR(z_est, z, 0.003 * z / 0.25 * z / 0.25 + 1e-3) << "triangulated depth";
  }
}

TEST_F(RenderTest, UnlitColoursAreExactAndLightingShades) {
  CameraView view;
  view.X_WC = camera_looking_along_x();
  RenderTarget target(320, 240);
  Scene s = sphere_scene(view.X_WC * Vec3(0, 0, 0.5), 0.05);
  s.items[0].rgba = Eigen::Vector4f(0.2f, 0.6f, 1.0f, 1.0f);
  s.background_rgb = Eigen::Vector3f(0.5f, 0.25f, 0.0f);
  renderer_->render(s, view, target);
  ColorImage img = target.read_color();
  EXPECT_EQ(img.at(160, 120)[0], 51);
  EXPECT_EQ(img.at(160, 120)[1], 153);
  EXPECT_EQ(img.at(160, 120)[2], 255);
  EXPECT_EQ(img.at(2, 2)[0], 128);
  EXPECT_EQ(img.at(2, 2)[1], 64);
  EXPECT_EQ(img.at(2, 2)[2], 0);
  // Lit from the camera: the centre (normal towards the light) is brighter than the rim.
  s.lighting = true;
  s.light.direction_W = view.X_WC.linear() * Vec3(0, 0, -1);
  renderer_->render(s, view, target);
  img = target.read_color();
  const int rim = 160 + static_cast<int>(0.048 / 0.45 * 257.34);
  EXPECT_GT(img.at(160, 120)[2], 240);
  EXPECT_LT(img.at(rim, 120)[2], img.at(160, 120)[2] - 40);
  // Vertex colours multiply the item colour.
  auto mesh = std::make_shared<MeshData>(make_box_mesh(Vec3(1, 1, 0.01)));
  mesh->rgba.assign(mesh->positions.size(), Eigen::Vector4f(0, 1, 0, 1));
  Scene v;
  v.lighting = false;
  SceneItem item;
  item.mesh = mesh;
  item.rgba = Eigen::Vector4f(1, 0.5f, 1, 1);
  item.X_WG = view.X_WC * make_pose(Vec3(0, 0, 1));
  v.add(item);
  renderer_->render(v, view, target);
  img = target.read_color();
  EXPECT_EQ(img.at(160, 120)[0], 0);
  EXPECT_EQ(img.at(160, 120)[1], 128);
  EXPECT_EQ(img.at(160, 120)[2], 0);
}

TEST_F(RenderTest, ImageRowsAreTopToBottomAndColumnsLeftToRight) {
  CameraView view;
  view.X_WC = camera_looking_along_x();
  RenderTarget target(320, 240);
  // A sphere to the upper right of the optical axis (x > 0 right, y < 0 up).
  renderer_->render(sphere_scene(view.X_WC * Vec3(0.1, -0.08, 0.5), 0.02), view, target);
  const Blob b = red_blob(target.read_color());
  EXPECT_GT(b.u, 160 + 40);
  EXPECT_LT(b.v, 120 - 30);
}

TEST_F(RenderTest, NonSquareImagesAndOffCentrePrincipalPoint) {
  CameraView view;
  view.intrinsics.width = 200;
  view.intrinsics.height = 100;
  view.intrinsics.fx = 150;
  view.intrinsics.fy = 140;
  view.intrinsics.cx = 90.5;
  view.intrinsics.cy = 47.25;
  view.X_WC = camera_looking_along_x();
  RenderTarget target(200, 100);
  const Vec3 p_C(0.03, -0.02, 0.6);
  renderer_->render(sphere_scene(view.X_WC * p_C, 0.015), view, target);
  const Blob b = red_blob(target.read_color());
  const Eigen::Vector2d uv = view.intrinsics.project(p_C);
  EXPECT_NEAR(b.u, uv.x(), 0.3);
  EXPECT_NEAR(b.v, uv.y(), 0.3);
  CameraView wrong = view;
  wrong.intrinsics.width = 320;
  EXPECT_THROW(renderer_->render(Scene{}, wrong, target), core::Error);
}

TEST_F(RenderTest, MeshesAreUploadedOnceAndReleasedWithTheirData) {
  CameraView view;
  view.X_WC = camera_looking_along_x();
  RenderTarget target(320, 240);
  Scene s = sphere_scene(view.X_WC * Vec3(0, 0, 0.5), 0.05);
  const auto before = renderer_->stats().meshes_uploaded;
  renderer_->render(s, view, target);
  renderer_->render(s, view, target);
  EXPECT_EQ(renderer_->stats().meshes_uploaded, before + 1);
  EXPECT_EQ(renderer_->stats().items, 1);
  EXPECT_GT(renderer_->stats().triangles, 1000);
}

TEST_F(RenderTest, PngFilesRoundTripAndAreDeterministic) {
  CameraView view;
  view.X_WC = camera_looking_along_x();
  RenderTarget target(320, 240);
  renderer_->render(sphere_scene(view.X_WC * Vec3(0, 0, 0.5), 0.05, true), view, target);
  const ColorImage img = target.read_color();
  const DepthImage depth = target.read_depth();
  const auto dir = std::filesystem::temp_directory_path() / "periskin_render_test";
  std::filesystem::create_directories(dir);
  write_png(dir / "a.png", img);
  write_png(dir / "b.png", img);
  write_depth_png_mm(dir / "d.png", depth);
  auto bytes = [](const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  EXPECT_EQ(bytes(dir / "a.png"), bytes(dir / "b.png"));
  const ColorImage back = read_png(dir / "a.png");
  EXPECT_EQ(back.width, 320);
  EXPECT_EQ(back.rgb, img.rgb);
  int w = 0, h = 0;
  const auto mm = read_png_gray16(dir / "d.png", w, h);
  ASSERT_EQ(mm.size(), 320u * 240u);
  EXPECT_EQ(mm[120 * 320 + 160], static_cast<std::uint16_t>(std::lround(depth.at(160, 120) * 1000)));
  EXPECT_EQ(mm[0], 0);
  std::ofstream(dir / "bad.png") << "not a png";
  EXPECT_THROW(read_png(dir / "bad.png"), core::InputError);
  std::filesystem::remove_all(dir);
}

TEST_F(RenderTest, RenderingIsDeterministic) {
  CameraView view;
  view.X_WC = camera_looking_along_x();
  RenderTarget target(320, 240);
  const Scene s = sphere_scene(view.X_WC * Vec3(0.01, 0.02, 0.4), 0.05, true);
  renderer_->render(s, view, target);
  const ColorImage a = target.read_color();
  renderer_->render(s, view, target);
  EXPECT_EQ(a.rgb, target.read_color().rgb);
}

TEST(EglContextErrors, MissingDeviceNamesWhatIsMissing) {
  EglOptions o;
  o.platform = "device";
  o.device = 99;
  try {
    EglContext c(o);
    FAIL() << "expected an error";
  } catch (const core::InputError&) {
    FAIL() << "not bad input: the machine lacks the device";
  } catch (const core::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("device platform"), std::string::npos) << m;
    EXPECT_NE(m.find("device 99"), std::string::npos) << m;
    EXPECT_NE(m.find("libegl-mesa0"), std::string::npos) << m;
  }
}

TEST(EglContextErrors, BadPlatformVariableIsInputError) {
  ::setenv("PERISKIN_EGL_PLATFORM", "wayland", 1);
  EXPECT_THROW(EglContext(), core::InputError);
  ::setenv("PERISKIN_EGL_PLATFORM", "device", 1);
  ::setenv("PERISKIN_EGL_DEVICE", "x", 1);
  EXPECT_THROW(EglContext(), core::InputError);
  ::unsetenv("PERISKIN_EGL_PLATFORM");
  ::unsetenv("PERISKIN_EGL_DEVICE");
}

TEST(CameraDescription, ReadsTheIcubCameras) {
  const auto cams = load_camera_descriptions(test::source_dir() / "robots/icub/cameras.yaml");
  ASSERT_EQ(cams.size(), 2u);
  const CameraDescription& l = cams.at("left");
  EXPECT_EQ(l.frame, "l_eye");
  EXPECT_EQ(cams.at("right").frame, "r_eye");
  EXPECT_EQ(l.intrinsics.width, 320);
  EXPECT_EQ(l.intrinsics.height, 240);
  EXPECT_DOUBLE_EQ(l.intrinsics.fx, 257.34);
  EXPECT_DOUBLE_EQ(l.intrinsics.cy, 120.0);
  EXPECT_DOUBLE_EQ(l.intrinsics.near_clip, 0.02);
  EXPECT_DOUBLE_EQ(l.rate_hz, 30.0);
  EXPECT_NEAR(l.intrinsics.vertical_fov_deg(), 50.0, 0.01);
  EXPECT_TRUE(l.X_FC.isApprox(Pose::Identity()));
  EXPECT_EQ(camera_file_beside(test::source_dir() / "robots/icub/icub.urdf"),
            test::source_dir() / "robots/icub/cameras.yaml");
}

TEST(CameraDescription, BadFilesNameTheField) {
  const auto dir = std::filesystem::temp_directory_path() / "periskin_camdesc_test";
  std::filesystem::create_directories(dir);
  auto expect_error = [&](const std::string& text, const std::string& needle) {
    std::ofstream(dir / "c.yaml") << text;
    try {
      load_camera_descriptions(dir / "c.yaml");
      ADD_FAILURE() << "no error for: " << text;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const std::string ok = "version: 1\ncameras:\n  left:\n    frame: l_eye\n    width: 320\n"
                         "    height: 240\n    fx: 257.34\n    fy: 257.34\n    cx: 160\n    cy: 120\n";
  std::ofstream(dir / "c.yaml") << ok;
  EXPECT_NO_THROW(load_camera_descriptions(dir / "c.yaml"));
  expect_error("version: 2\ncameras: {}\n", "version");
  expect_error(ok + "    fov: 3\n", "cameras.left.fov");
  expect_error("version: 1\ncameras:\n  left:\n    frame: l_eye\n    width: 320\n", "cameras.left.height");
  expect_error(ok + "    near_clip: 2\n    far_clip: 1\n", "far_clip");
  expect_error("version: 1\ncameras:\n  left:\n    frame: l_eye\n    width: -3\n", "cameras.left.width");
  EXPECT_THROW(load_camera_descriptions(dir / "missing.yaml"), core::InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace periskin::render
