// Skin position files: the official iCub files load with the right counts; malformed files
// give located messages.
#include "engine/skin/skin_layout.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "tests/support/test_paths.h"

namespace periskin::skin {
namespace {

std::filesystem::path positions() { return test::shared_dir() / "reference/icub-skin/positions"; }

std::string error_of(const std::string& text, const LayoutOptions& o = {}) {
  try {
    parse_skin_layout(text, "bad.txt", o);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kGood =
    "name test_part\n"
    "frameName slab\n"
    "spatial_sampling taxel\n"
    "taxel2Repr ( 1 1 -1 -2 )\n"
    "[calibration]\n"
    "0 0 0 0 0 1\n"
    "0.01 0 0 0 0 1\n"
    "0 0 0 0 0 0\n"
    "0.02 0 0 0 0 1\n";

TEST(skin_layout, ParsesHeaderTaxelsAndRepresentatives) {
  const auto l = parse_skin_layout(kGood, "good.txt");
  EXPECT_EQ(l.name(), "test_part");
  EXPECT_EQ(l.frame_name(), "slab");
  EXPECT_EQ(l.channels(), 4);
  ASSERT_EQ(l.taxels().size(), 3u);  // the origin taxel 0 is real: its normal is non-zero
  EXPECT_EQ(l.index_of(2), -1);
  EXPECT_EQ(l.taxels()[2].id, 3);
  EXPECT_TRUE(l.taxels()[2].thermal);
  EXPECT_EQ(l.num_sensing(), 2);
  ASSERT_EQ(l.representatives().count(1), 1u);
  EXPECT_EQ(l.representatives().at(1), (std::vector<int>{0, 1}));
}

TEST(skin_layout, OfficialFilesLoadWithTheirCounts) {
  PERISKIN_REQUIRE_SHARED();
  struct Case {
    const char* file;
    const char* name;
    int channels, real, sensing, reps;
    bool normalize, triangles;
  };
  // real = non-zero lines; sensing = real minus thermal pads (taxel2Repr -2 or module
  // offsets 6/10 or the palm's 107/119/131/139); reps = representatives of real taxels.
  const Case cases[] = {
      {"left_forearm_V2.txt", "l_forearm", 384, 240, 240, 24, false, true},
      {"right_forearm_V2.txt", "r_forearm", 384, 240, 240, 24, false, true},
      {"left_hand_V2_1.txt", "l_hand", 192, 48, 44, 5, false, false},
      {"right_hand_V2_1.txt", "r_hand", 192, 48, 44, 5, false, false},
      {"torso.txt", "chest", 768, 528, 440, 44, false, true},
      {"left_arm_mesh.txt", "l_upper_arm", 768, 435, 361, 39, true, true},
      {"right_arm_mesh.txt", "r_upper_arm", 768, 435, 361, 38, true, true},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    LayoutOptions o;
    if (c.triangles) o.thermal_module_offsets = {6, 10};  // Triangle_10pad modules
    else o.thermal_ids = {107, 119, 131, 139};            // the palm's thermal pads
    o.normalize_normals = c.normalize;
    const auto l = load_skin_layout(positions() / c.file, o);
    EXPECT_EQ(l.name(), c.name);
    EXPECT_EQ(l.channels(), c.channels);
    EXPECT_EQ(static_cast<int>(l.taxels().size()), c.real);
    EXPECT_EQ(l.num_sensing(), c.sensing);
    EXPECT_EQ(static_cast<int>(l.representatives().size()), c.reps);
    for (const auto& t : l.taxels()) EXPECT_NEAR(t.n_P.norm(), 1.0, 1e-12);
  }
}

TEST(skin_layout, ForearmRepresentativeIsTheCentreTaxel) {
  PERISKIN_REQUIRE_SHARED();
  const auto l = load_skin_layout(positions() / "left_forearm_V2.txt");
  for (const auto& [rep, members] : l.representatives()) {
    EXPECT_EQ(rep % 12, 3);
    EXPECT_EQ(members.size(), 10u);
    for (int id : members) EXPECT_EQ(id / 12, rep / 12);
  }
}

TEST(skin_layout, V1MeshNormalsNeedNormalizing) {
  PERISKIN_REQUIRE_SHARED();
  EXPECT_THROW(load_skin_layout(positions() / "left_arm_mesh.txt"), core::InputError);
  LayoutOptions o;
  o.normalize_normals = true;
  EXPECT_GT(load_skin_layout(positions() / "left_arm_mesh.txt", o).normals_rescaled(), 0);
}

TEST(skin_layout, BadFilesGiveLocatedMessages) {
  const std::string head = "name p\n[calibration]\n";
  // wrong column count
  EXPECT_EQ(error_of(head + "0 0 0 0 0 1\n0 0 0 0 1\n"),
            "bad.txt:4: skin layout: expected 6 numbers 'x y z nx ny nz' for taxel 1, got 5 fields '0 0 0 0 1'");
  // non-unit normal
  EXPECT_NE(error_of(head + "0.1 0 0 0 0 0.5\n").find("bad.txt:3: skin layout: expected a unit normal"),
            std::string::npos);
  // zero normal on a real taxel
  EXPECT_EQ(error_of(head + "0.1 0 0 0 0 0\n"),
            "bad.txt:3: skin layout: expected a non-zero normal for taxel 0, got (0, 0, 0)");
  // NaN and garbage
  EXPECT_EQ(error_of(head + "nan 0 0 0 0 1\n"),
            "bad.txt:3: skin layout: expected finite numbers for taxel 0, got 'nan'");
  EXPECT_EQ(error_of(head + "0 0 0x 0 0 1\n"),
            "bad.txt:3: skin layout: expected finite numbers for taxel 0, got '0x'");
  // representative id out of range
  EXPECT_EQ(error_of("name p\ntaxel2Repr (0 7)\n[calibration]\n0 0 0 0 0 1\n0 0 0 0 0 1\n"),
            "bad.txt:2: skin layout: expected representative ids in [0, 2), got 7 for taxel 1");
  EXPECT_EQ(error_of("name p\ntaxel2Repr (0 -3)\n[calibration]\n0 0 0 0 0 1\n"),
            "bad.txt:2: skin layout: expected integer ids >= -2 in taxel2Repr, got '-3'");
  // unknown frame
  LayoutOptions o;
  o.frame_exists = [](const std::string& f) { return f == "l_forearm_dh_frame"; };
  EXPECT_EQ(error_of("name p\nframeName l_forarm\n[calibration]\n0 0 0 0 0 1\n", o),
            "bad.txt:2: skin layout: expected a known frame in frameName, got 'l_forarm'");
  // structure
  EXPECT_EQ(error_of("[calibration]\n0 0 0 0 0 1\n"),
            "bad.txt:1: skin layout: expected a 'name <skin part>' line, got none");
  EXPECT_EQ(error_of("name p\n0 0 0 0 0 1\n"),
            "bad.txt:2: skin layout: expected a header key (name, frameName, spatial_sampling, taxel2Repr) or "
            "[calibration], got '0 0 0 0 0 1'");
  EXPECT_EQ(error_of("name p\n"), "bad.txt:1: skin layout: expected a [calibration] group, got none");
  EXPECT_EQ(error_of("name p\ntaxel2Repr (1 2\n"),
            "bad.txt:2: skin layout: expected ')' closing taxel2Repr, got end of file");
}

TEST(skin_layout, MissingFileIsInputError) {
  EXPECT_THROW(load_skin_layout("/nonexistent/skin.txt"), core::InputError);
}

}  // namespace
}  // namespace periskin::skin
