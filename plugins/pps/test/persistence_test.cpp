// Model file (JSON) round trip and strict loading; original .ini import/export.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/core/rng.h"
#include "plugins/pps/model_file.h"
#include "plugins/pps/original_ini.h"
#include "plugins/pps/parzen_field.h"
#include "tests/support/test_paths.h"

namespace periskin::pps {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("periskin_pps_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

PpsModel sample_model() {
  RepresentationParams p = RepresentationParams::original_2014();
  p.min_count = 3;
  PpsModel m(p);
  m.add_part("l_forearm", {3, 15, 27}, std::vector<int>{3, 3, 3, -1, 15, 15, 27});
  m.add_part("r_hand", {101});
  core::RngStream rng(5, "test/model");
  for (auto& part : m.parts())
    for (auto& t : part.taxels)
      for (int b = 0; b < t.histogram.size(); ++b) t.histogram.add_counts(b, rng.below(1000), rng.below(1000));
  return m;
}

void expect_same_counts(const PpsModel& a, const PpsModel& b) {
  ASSERT_EQ(a.parts().size(), b.parts().size());
  for (size_t i = 0; i < a.parts().size(); ++i) {
    const auto& pa = a.parts()[i];
    const auto& pb = b.parts()[i];
    EXPECT_EQ(pa.name, pb.name);
    EXPECT_EQ(pa.taxel_to_repr, pb.taxel_to_repr);
    ASSERT_EQ(pa.taxels.size(), pb.taxels.size());
    for (size_t k = 0; k < pa.taxels.size(); ++k) {
      EXPECT_EQ(pa.taxels[k].id, pb.taxels[k].id);
      EXPECT_EQ(pa.taxels[k].histogram.positives(), pb.taxels[k].histogram.positives());
      EXPECT_EQ(pa.taxels[k].histogram.negatives(), pb.taxels[k].histogram.negatives());
    }
  }
}

TEST(ModelFile, SaveLoadRoundTrip) {
  const fs::path dir = temp_dir("roundtrip");
  const PpsModel m = sample_model();
  save_model(m, dir / "model.json", {{"source", "test"}});
  const PpsModel back = load_model(dir / "model.json");
  EXPECT_TRUE(back.params() == m.params());
  expect_same_counts(m, back);
  EXPECT_DOUBLE_EQ(back.activation(0, 1, 0.02, 0.4), m.activation(0, 1, 0.02, 0.4));
  fs::remove_all(dir);
}

std::string expect_load_error(const std::string& text) {
  const fs::path dir = temp_dir("bad");
  const fs::path f = dir / "bad.json";
  { std::ofstream(f) << text; }
  try {
    load_model(f);
  } catch (const core::InputError& e) {
    fs::remove_all(dir);
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    return e.what();
  }
  fs::remove_all(dir);
  ADD_FAILURE() << "no error for: " << text.substr(0, 200);
  return "";
}

TEST(ModelFile, StrictLoadErrors) {
  const std::string good = model_to_json(sample_model()).dump(1);
  // Truncated: cut in the middle; the message gives line and column.
  const std::string truncated = expect_load_error(good.substr(0, good.size() / 2));
  EXPECT_NE(truncated.find("malformed or truncated"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("bad.json:"), std::string::npos);
  expect_load_error("");
  expect_load_error("{\"format\": \"periskin-pps-model\", \"version\": 1, \"params\": {\"d_min_m\": NaN}}");

  auto j = model_to_json(sample_model());
  auto with = [&](auto edit) {
    auto k = j;
    edit(k);
    return expect_load_error(k.dump());
  };
  EXPECT_NE(with([](auto& k) { k["version"] = 2; }).find("unsupported model version 2"), std::string::npos);
  EXPECT_NE(with([](auto& k) { k["format"] = "other"; }).find("format"), std::string::npos);
  EXPECT_NE(with([](auto& k) { k.erase("parts"); }).find("missing field 'parts'"), std::string::npos);
  EXPECT_NE(with([](auto& k) { k["params"]["d_bins"] = "eight"; }).find("d_bins"), std::string::npos);
  EXPECT_NE(with([](auto& k) { k["params"]["d_max_m"] = -1.0; }).find("d_min_m < d_max_m"), std::string::npos);
  EXPECT_NE(with([](auto& k) { k["params"]["colour"] = 1; }).find("unknown field 'colour'"), std::string::npos);
  EXPECT_NE(with([](auto& k) { k["parts"][0]["taxels"][1]["positive"].erase(0); }).find("expected 32 counts, found 31"),
            std::string::npos);
  EXPECT_NE(with([](auto& k) { k["parts"][0]["taxels"][0]["negative"][4] = -3; }).find("negative[4]"),
            std::string::npos);
  EXPECT_NE(with([](auto& k) { k["parts"][0]["taxels"][0]["negative"][4] = 1.5; }).find("non-negative integer"),
            std::string::npos);
  EXPECT_NE(with([](auto& k) { k["parts"][1]["name"] = "l_forearm"; }).find("duplicate skin part"), std::string::npos);
}

TEST(ModelFile, FailedSaveLeavesPreviousFileIntact) {
  const fs::path dir = temp_dir("failsave");
  const fs::path f = dir / "model.json";
  save_model(sample_model(), f);
  const std::string before = core::read_file(f);
  // Saving into a folder that does not exist fails; so does replacing a path that is a
  // non-empty directory. Neither touches the existing file.
  EXPECT_THROW(save_model(PpsModel(), dir / "missing" / "model.json"), core::Error);
  fs::create_directories(dir / "busy" / "x");
  EXPECT_THROW(save_model(PpsModel(), dir / "busy"), core::Error);
  EXPECT_EQ(core::read_file(f), before);
  EXPECT_NO_THROW(load_model(f));
  fs::remove_all(dir);
}

// --- the original software's .ini files ---------------------------------------------------

fs::path original_2d() {
  return test::shared_dir() / "reference/pps-original/taxels2D_learned_rightHandLeftForearm.ini";
}

TEST(OriginalIni, ImportsThePaperEra2DFileExactly) {
  PERISKIN_REQUIRE_SHARED();
  const PpsModel m = import_original_ini(original_2d());
  EXPECT_EQ(m.params().modality, Modality::kDistanceTtc);
  EXPECT_EQ(m.params().d_bins, 8);
  EXPECT_EQ(m.params().ttc_bins, 4);
  EXPECT_DOUBLE_EQ(m.params().ttc_max_s, 1.2);
  ASSERT_EQ(m.parts().size(), 2u);
  const auto& hand = m.part("r_hand");
  ASSERT_EQ(hand.taxels.size(), 4u);
  EXPECT_EQ(hand.taxel_to_repr.size(), 192u);
  EXPECT_EQ(hand.taxels[0].id, 101);
  const std::vector<uint64_t> pos101 = {1,  0, 0,  2,  2,  4,  5, 3,  25, 5,  2,  0,  49, 28, 4,  1,
                                        4,  38, 26, 9, 0, 19, 12, 22, 0, 4, 16, 23, 0, 1, 4, 17};
  EXPECT_EQ(hand.taxels[0].histogram.positives(), pos101);
  EXPECT_EQ(hand.taxels[0].histogram.negative(0), 2u);
  EXPECT_EQ(hand.taxels[0].histogram.negative(3), 11u);
  EXPECT_EQ(hand.taxels[0].histogram.negative(31), 21u);
  // D-major layout: bin (D 2, TTC 0) is the 9th number.
  EXPECT_EQ(hand.taxels[0].histogram.positive(2, 0), 25u);
  const auto& forearm = m.part("l_forearm");
  ASSERT_EQ(forearm.taxels.size(), 9u);
  EXPECT_EQ(forearm.taxels.back().id, 183);
  EXPECT_EQ(forearm.taxels.back().histogram.positive(2, 0), 740u);
  EXPECT_EQ(forearm.representative_of(14), 15);
  EXPECT_EQ(forearm.taxel_to_repr.size(), 384u);

  // Export and re-import: the same counts.
  const PpsModel again = model_from_original_ini(model_to_original_ini(m), "exported.ini");
  expect_same_counts(m, again);
}

TEST(OriginalIni, ActivationsMatchTheDocumentedFormulaAt12Points) {
  PERISKIN_REQUIRE_SHARED();
  const PpsModel m = import_original_ini(original_2d());
  const auto& p = m.params();  // original C++ (2016+): sigma = bw, bin starts, / grid max
  const auto& h = m.part("l_forearm").taxels[0].histogram;  // taxel 3
  // The formula written out here, independently of parzen_field.cpp.
  auto r = [&](int i, int j) {
    const double n = double(h.positive(i, j) + h.negative(i, j));
    return n > 0 ? h.positive(i, j) / n : 0.0;
  };
  auto S = [&](double d, double t) {
    double s = 0;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 4; ++j) {
        const double cd = -0.1 + i * 0.0375, ct = 0.0 + j * 0.3;
        s += r(i, j) * std::exp(-(d - cd) * (d - cd) / (2 * 0.0375 * 0.0375) -
                                (t - ct) * (t - ct) / (2 * 0.3 * 0.3));
      }
    return s;
  };
  double M = 0;
  for (int k = 0; k <= 16; ++k)
    for (int l = 0; l <= 8; ++l) M = std::max(M, S(-0.1 + k * 0.0375 / 2, l * 0.3 / 2));
  const double pts[12][2] = {{-0.09, 0.05}, {-0.05, 0.6}, {-0.02, 0.1}, {0.0, 0.0},   {0.01, 0.3},  {0.03, 0.2},
                             {0.05, 0.9},   {0.08, 0.5}, {0.11, 1.1},  {0.15, 0.75}, {0.19, 1.19}, {0.2, 1.2}};
  for (const auto& q : pts) {
    const double expected = std::min(1.0, S(q[0], q[1]) / M);
    EXPECT_NEAR(m.activation(1, 0, q[0], q[1]), expected, 2e-5) << q[0] << ", " << q[1];
    EXPECT_NEAR(activation_direct(h, p, q[0], q[1]), expected, 1e-12);
  }
  EXPECT_EQ(m.activation(1, 0, 0.05, 1.3), 0.0);  // beyond the file's TTC range
}

TEST(OriginalIni, ImportsThe1DFiles) {
  PERISKIN_REQUIRE_SHARED();
  const PpsModel m = import_original_ini(test::shared_dir() / "reference/pps-original/taxels1D_learnedAll.ini");
  EXPECT_EQ(m.params().modality, Modality::kDistanceOnly);
  EXPECT_EQ(m.params().d_bins, 20);
  EXPECT_EQ(m.part("l_hand").taxels.size(), 5u);
  EXPECT_EQ(m.part("l_hand").taxels[0].histogram.positive(13), 59u);
  const PpsModel v2 =
      import_original_ini(test::shared_dir() / "reference/pps-original/taxels1D_45cmRF_skinV2_perfect_all.ini");
  EXPECT_DOUBLE_EQ(v2.params().d_max_m, 0.45);
  EXPECT_EQ(v2.part("l_forearm").taxels.size(), 24u);
  // 1D export and re-import, and the JSON round trip of a 1D model.
  expect_same_counts(m, model_from_original_ini(model_to_original_ini(m), "exported1d.ini"));
  expect_same_counts(v2, model_from_json(model_to_json(v2), "v2.json"));
}

std::string ini_error(const std::string& text) {
  try {
    model_from_original_ini(text, "x.ini");
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(OriginalIni, BadFilesGiveLocatedErrors) {
  const std::string head = "[r_hand]\nmodality 2D\nsize 3\nnTaxels 1\next (-0.1 0.2 0.0 1.2)\nbinsNum (2 2)\n";
  EXPECT_NE(ini_error(head + "Mapping (0 0 -1)\n0 (1 2 3 4) (1 2 3 x)\n").find("x.ini:8:"), std::string::npos);
  EXPECT_NE(ini_error(head + "Mapping (0 0 -1)\n0 (1 2 3 4) (1 2 3\n").find("unterminated"), std::string::npos);
  EXPECT_NE(ini_error(head + "Mapping (0 0 -1)\n").find("truncated"), std::string::npos);
  EXPECT_NE(ini_error(head + "Mapping (0 0)\n0 (1 2 3 4) (1 2 3 4)\n").find("Mapping: expected 3"), std::string::npos);
  EXPECT_NE(ini_error(head + "Mapping (0 0 -1)\n0 (1 2 3) (1 2 3 4)\n").find("expected 4 positive"), std::string::npos);
  EXPECT_NE(ini_error("[a]\nmodality 3D\n").find("1D or 2D"), std::string::npos);
  EXPECT_NE(ini_error("").find("no [part] group"), std::string::npos);
  EXPECT_NE(ini_error("modality 2D\n").find("x.ini:1:"), std::string::npos);
}

}  // namespace
}  // namespace periskin::pps
