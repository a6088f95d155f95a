// Tests of load_robot_model on the fixture arm and on bad URDFs.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "engine/robot/robot_model.h"
#include "tests/support/test_paths.h"

namespace periskin::robot {
namespace {

namespace fs = std::filesystem;

fs::path fixture(const std::string& name) {
  return test::source_dir() / "engine/robot/test/fixtures" / name;
}

ModelSearchPath fixture_search() { return {{test::source_dir() / "engine/robot"}}; }

TEST(RobotModel, LoadsArmFixture) {
  const RobotModel m = load_robot_model(fixture("arm.urdf"), fixture_search());
  EXPECT_EQ(m.name, "arm");
  EXPECT_EQ(m.num_urdf_links, 8);
  EXPECT_EQ(m.num_urdf_joints, 7);
  // world, tool_frame and camera_frame are merged frames.
  ASSERT_EQ(m.links.size(), 5u);
  EXPECT_EQ(m.root_link, "base_link");
  EXPECT_EQ(m.links[0].name, "base_link");
  EXPECT_TRUE(m.fixed_to_world);
  EXPECT_NEAR(m.X_WR.translation().z(), 1.0, 1e-12);
  ASSERT_EQ(m.frames.size(), 3u);
  EXPECT_GE(m.find_frame("world"), 0);
  EXPECT_EQ(m.frames[m.find_frame("tool_frame")].body, "link3");
  EXPECT_EQ(m.frames[m.find_frame("camera_frame")].body, "base_link");
  // Joints (bodies only), depth first.
  ASSERT_EQ(m.joints.size(), 4u);
  EXPECT_EQ(m.joints[0].name, "j1");
  EXPECT_EQ(m.joints[3].name, "wrist");
  const Joint& j1 = m.joints[0];
  EXPECT_EQ(j1.type, JointType::kRevolute);
  EXPECT_EQ(j1.parent, "base_link");
  EXPECT_EQ(j1.child, "link1");
  EXPECT_DOUBLE_EQ(j1.limits.lower, -2);
  EXPECT_DOUBLE_EQ(j1.limits.upper, 2);
  EXPECT_DOUBLE_EQ(j1.limits.velocity, 3);
  EXPECT_DOUBLE_EQ(j1.limits.effort, 50);
  EXPECT_DOUBLE_EQ(j1.damping, 0.1);
  EXPECT_DOUBLE_EQ(j1.friction, 0.01);
  EXPECT_EQ(m.joints[2].type, JointType::kPrismatic);
  EXPECT_EQ(m.joints[3].type, JointType::kContinuous);
  EXPECT_FALSE(m.joints[3].limits.has_position_limits);
  // Inertia rotated into the link frame keeps its trace.
  const Link& link2 = m.links[m.find_link("link2")];
  EXPECT_DOUBLE_EQ(link2.inertial.mass, 0.5);
  EXPECT_NEAR(link2.inertial.I_Cm_L.trace(), 0.0042, 1e-12);
  EXPECT_NEAR(link2.inertial.p_LCm.x(), 0.1, 1e-12);
  // Materials.
  const Link& base = m.links[0];
  ASSERT_EQ(base.visuals.size(), 1u);
  ASSERT_TRUE(base.visuals[0].rgba.has_value());
  EXPECT_DOUBLE_EQ((*base.visuals[0].rgba)[0], 1.0);
  EXPECT_EQ(m.links[1].visuals[0].geometry.type, GeometryType::kCylinder);
  EXPECT_DOUBLE_EQ((*m.links[1].visuals[0].rgba)[3], 0.5);
}

TEST(RobotModel, MeshesInMetresInTheLinkFrame) {
  const RobotModel m = load_robot_model(fixture("arm.urdf"), fixture_search());
  // OBJ cube scaled to 0.2 x 0.05 x 0.05 at x = 0.1.
  const auto& cube = *m.links[m.find_link("link2")].visuals[0].mesh;
  EXPECT_EQ(cube.num_triangles(), 12u);
  double xmin = 1e9, xmax = -1e9;
  for (const auto& v : cube.vertices) xmin = std::min(xmin, v.x()), xmax = std::max(xmax, v.x());
  EXPECT_NEAR(xmin, 0.0, 1e-9);
  EXPECT_NEAR(xmax, 0.2, 1e-9);
  // Binary STL in millimetres (model:// through the search path) with scale 0.001.
  const auto& box = m.links[m.find_link("link2")].collisions[0];
  EXPECT_EQ(box.mesh->num_triangles(), 12u);
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (const auto& v : box.mesh->vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  EXPECT_TRUE((hi - lo).isApprox(Vec3(0.02, 0.01, 0.04), 1e-6)) << (hi - lo).transpose();
  EXPECT_TRUE(lo.isApprox(Vec3(0, -0.005, -0.02), 1e-6)) << lo.transpose();
  // ASCII STL tetrahedron, 10 mm.
  const auto& link3 = m.links[m.find_link("link3")];
  ASSERT_EQ(link3.visuals.size(), 2u);
  EXPECT_EQ(link3.visuals[0].mesh->num_triangles(), 4u);
  // COLLADA: <unit meter="0.001"> honoured, Z_UP not rotated, vertex colours kept.
  const auto& dae = *link3.visuals[1].mesh;
  ASSERT_EQ(dae.num_triangles(), 1u);
  hi = Vec3::Constant(-1e9);
  for (const auto& v : dae.vertices) hi = hi.cwiseMax(v);
  EXPECT_TRUE(hi.isApprox(Vec3(0.1, 0.2, 0.03), 1e-6)) << hi.transpose();
  EXPECT_EQ(dae.vertex_rgba.size(), dae.vertices.size());
  EXPECT_GT(m.num_mesh_triangles(), 0u);
}

TEST(RobotModel, SkipsVisualMeshesOnRequest) {
  LoadOptions options;
  options.load_visual_meshes = false;
  const RobotModel m = load_robot_model(fixture("arm.urdf"), fixture_search(), options);
  EXPECT_FALSE(m.links[m.find_link("link2")].visuals[0].mesh);
  EXPECT_TRUE(m.links[m.find_link("link2")].collisions[0].mesh);
}

TEST(ModelSearchPath, ResolvesUris) {
  const fs::path urdf = fixture("arm.urdf");
  const ModelSearchPath search = fixture_search();
  EXPECT_EQ(resolve_model_uri("model://test/fixtures/cube.obj", urdf, search),
            test::source_dir() / "engine/robot/test/fixtures/cube.obj");
  EXPECT_EQ(resolve_model_uri("cube.obj", urdf, search), urdf.parent_path() / "cube.obj");
  EXPECT_EQ(resolve_model_uri("file:///tmp/x.stl", urdf, search), fs::path("/tmp/x.stl"));
  EXPECT_EQ(resolve_model_uri("/abs/x.stl", urdf, search), fs::path("/abs/x.stl"));
  EXPECT_THROW(resolve_model_uri("package://nope/x.stl", urdf, search), core::InputError);
}

TEST(ModelSearchPath, AppendsEnvironment) {
  setenv("PERISKIN_MODEL_PATH", "/a:/b", 1);
  setenv("ROS_PACKAGE_PATH", "/c", 1);
  const ModelSearchPath s = ModelSearchPath{{"/x"}}.with_environment();
  unsetenv("PERISKIN_MODEL_PATH");
  unsetenv("ROS_PACKAGE_PATH");
  ASSERT_EQ(s.dirs.size(), 4u);
  EXPECT_EQ(s.dirs[0], fs::path("/x"));
  EXPECT_EQ(s.dirs[3], fs::path("/c"));
}

// Each bad fixture fails with core::InputError whose message contains every fragment.
struct BadCase {
  const char* file;
  std::vector<std::string> fragments;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

class BadUrdf : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadUrdf, FailsClearly) {
  const BadCase& c = GetParam();
  try {
    load_robot_model(fixture(c.file), fixture_search());
    FAIL() << c.file << " loaded";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(c.file), std::string::npos) << what;
    for (const auto& f : c.fragments) EXPECT_NE(what.find(f), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadUrdf,
    ::testing::Values(
        BadCase{"bad_not_xml.urdf", {"not a URDF", "XML"}},
        BadCase{"bad_unknown_parent.urdf", {"j_a", "no_such_link", "does not exist", ":6:"}},
        BadCase{"bad_loop.urdf", {"kinematic loop", "'a'", "j1", "j3"}},
        BadCase{"bad_cycle.urdf", {"kinematic loop", "cycle"}},
        BadCase{"bad_zero_mass.urdf", {"floppy", "j_floppy", "no mass"}},
        BadCase{"bad_missing_mesh.urdf", {"does_not_exist.stl", "not found", "link 'base'"}},
        BadCase{"bad_package.urdf", {"package://no_such_package", "no_such_package", "link 'base'"}},
        BadCase{"bad_empty_mesh.urdf", {"empty_ascii.stl", "no triangles"}},
        BadCase{"bad_no_faces_mesh.urdf", {"no_faces.obj", "no triangles"}},
        BadCase{"bad_unsupported_mesh.urdf", {"triangle.ply", "unsupported mesh format"}},
        BadCase{"bad_mass_value.urdf", {":5:", "link 'a'", "heavy", "finite number"}},
        BadCase{"bad_inertia.urdf", {":5:", "link 'a'", "positive semi-definite"}},
        BadCase{"bad_box_size.urdf", {":5:", "link 'base'", "box size", "> 0"}}),
    [](const auto& info) {
      std::string n = info.param.file;
      return n.substr(4, n.size() - 9);
    });

TEST(RobotModel, MissingFileIsInputError) {
  EXPECT_THROW(load_robot_model(fixture("no_such.urdf")), core::InputError);
}

}  // namespace
}  // namespace periskin::robot
