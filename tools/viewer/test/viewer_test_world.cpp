// Test worlds of the viewer tests: see viewer_test_world.h.
#include "tools/viewer/test/viewer_test_world.h"

#include <fstream>
#include <sstream>

#include "engine/runner/simulation.h"
#include "engine/skin/skin_layout.h"
#include "engine/world/world_file.h"
#include "plugins/pps/events_csv.h"
#include "plugins/pps/model_file.h"
#include "plugins/pps/montecarlo.h"
#include "tests/support/test_paths.h"
#include "tools/viewer/skin_overlay.h"

namespace periskin::viewer::test {

pps::PpsModel make_forearm_model(const std::filesystem::path& layout_file, const std::string& part,
                                 uint64_t seed) {
  const pps::MonteCarloParams mc = pps::MonteCarloParams::fig2();
  pps::PpsModel single = pps::make_single_taxel_model();
  pps::learn_events(single, pps::montecarlo_events(pps::generate_montecarlo(mc, seed), mc), {},
                    pps::montecarlo_geometry(mc));
  const skin::SkinLayout layout = skin::load_skin_layout(layout_file);
  std::vector<int> reprs;
  for (const auto& [rid, members] : layout.representatives())
    if (rid >= 0 && layout.index_of(rid) >= 0) reprs.push_back(rid);
  std::vector<int> to_repr(static_cast<size_t>(layout.channels()), -1);
  for (const auto& t : layout.taxels()) to_repr[static_cast<size_t>(t.id)] = t.representative;
  pps::PpsModel model(single.params());
  pps::PartModel& pm = model.add_part(part, reprs, to_repr);
  for (auto& t : pm.taxels) t.histogram = single.parts()[0].taxels[0].histogram;
  return model;
}

namespace {

std::string vec(const Vec3& v) {
  std::ostringstream s;
  s.precision(9);
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

std::string world_text(const std::filesystem::path& model, const Vec3& ball, const std::string& controller) {
  const auto src = periskin::test::source_dir();
  const std::string layout = (src / "robots/icub/skin/left_forearm.txt").string();
  std::string t =
      "name: viewer_test\nseed: 1\nduration: 1000\nphysics: {time_step: 0.001, substeps: 2}\n"
      "robots:\n  - name: icub\n    urdf: " + (src / "robots/icub/icub.urdf").string() +
      "\n    control: motor\n    initial_joints: {l_shoulder_pitch: -0.5236, l_shoulder_roll: 0.5236, "
      "l_elbow: 0.7854, r_shoulder_pitch: -0.5236, r_shoulder_roll: 0.5236, r_elbow: 0.7854}\n"
      "objects:\n  - name: ball\n    sphere: {radius: 0.02}\n    motion: kinematic\n    position: " +
      vec(ball) + "\n    color: [0.9, 0.9, 0.9, 1]\n    stimulus: true\n"
      "plugins:\n"
      "  - type: skin\n    rate_hz: 50\n    params:\n      parts:\n        l_forearm: {layout: " + layout +
      ", frame: icub/l_forearm_dh_frame}\n"
      "  - type: pps\n    rate_hz: 50\n    priority: 1\n    params:\n      model: " + model.string() +
      "\n      learning: false\n      model_out: none\n      parts:\n        l_forearm: {layout: " + layout +
      ", frame: icub/l_forearm_dh_frame}\n";
  if (!controller.empty())
    t += "  - type: controller\n    name: ctl\n    rate_hz: 100\n    priority: 2\n    params: {parts: [l_forearm], behaviour: " +
         controller + "}\n";
  return t;
}

}  // namespace

TestWorld write_test_world(const std::filesystem::path& dir, double ball_distance, int taxel_id,
                           const std::string& controller) {
  std::filesystem::create_directories(dir);
  TestWorld w;
  w.taxel_id = taxel_id;
  w.model = dir / "forearm_model.json";
  w.file = dir / "viewer_test.yaml";
  const auto layout = periskin::test::source_dir() / "robots/icub/skin/left_forearm.txt";
  pps::save_model(make_forearm_model(layout, "l_forearm"), w.model,
                  {{"generated_by", "tools/viewer/test/viewer_test_world.cpp"}});
  // Where the taxel is: a first world with the ball far away.
  std::ofstream(w.file) << world_text(w.model, Vec3(2, 2, 2), controller);
  {
    runner::Simulation sim(world::load_world_file(w.file), dir / "probe_out");
    SkinOverlay overlay(sim.spec(), sim.world());
    const auto t = overlay.find("l_forearm", taxel_id);
    if (!t) throw std::runtime_error("no taxel " + std::to_string(taxel_id) + " on l_forearm");
    overlay.taxel_W(sim.world(), *t, w.p_W, w.n_W);
  }
  w.ball_W = w.p_W + ball_distance * w.n_W;
  std::ofstream(w.file) << world_text(w.model, w.ball_W, controller);
  return w;
}

}  // namespace periskin::viewer::test
