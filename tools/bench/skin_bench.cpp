// periskin bench skin: cost of one skin update for a generated whole-arm skin (taxels on
// four link cylinders standing in for the iCub's upper arms and forearms, until robots
// load), with 5 stimulus objects near the arms, against the naive way in the same run:
// one whole-world Bullet rayTest (PhysicsWorld::ray_cast) per taxel ray, in a world holding
// the same stimuli plus the link colliders (4 arm cylinders and a torso box).
//
// Figures (medians over repeats): us per update (all parts: gather stimuli, cull, exact
// rays, stimulus states), the baseline's us per update, their ratio; for 1 ray per taxel
// and for 10-ray cones, at iCub's pitch (6.5 mm, ~5000 taxels) and at a coarser pitch
// (~2000 taxels, about robots/icub's upper-body skin); and the agreement of the two
// methods' distances where the baseline's first hit is a stimulus.
// Also robots/icub's own generated skin (robots/icub/skin/, all 7 parts, 2028 taxels) on the
// robot in the Gazebo home pose in a PhysicsWorld, 5 stimuli 5-12 cm from its arms, against
// the same whole-world rayTest (which then also meets the robot's 26 link colliders).
#ifndef BT_USE_DOUBLE_PRECISION
#define BT_USE_DOUBLE_PRECISION
#endif
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "engine/robot/sim_robot.h"
#include "engine/skin/shape_sdf.h"
#include "engine/skin/proximity_sensor.h"
#include "engine/skin/taxel_frame.h"
#include "engine/world/physics_world.h"
#include "tools/bench/bench_registry.h"

namespace periskin::bench {
namespace {

struct Link {
  std::string name;
  double radius;
  double length;
  Pose X_WL;  // cylinder axis = z of L
};

// Taxels on a cylinder's side at about `pitch`, in 4 x 4 tiles so that consecutive taxels
// are neighbours (as in iCub's triangle modules), normals outward.
skin::SkinLayout cylinder_skin(const Link& l, double pitch) {
  const int nz = std::max(1, static_cast<int>(l.length / pitch));
  const int na = std::max(4, static_cast<int>(2 * M_PI * l.radius / pitch));
  std::vector<skin::Taxel> taxels;
  for (int tz = 0; tz < nz; tz += 4) {
    for (int ta = 0; ta < na; ta += 4) {
      for (int z = tz; z < std::min(nz, tz + 4); ++z) {
        for (int a = ta; a < std::min(na, ta + 4); ++a) {
          const double phi = 2 * M_PI * (a + 0.5 * (z % 2)) / na;
          skin::Taxel t;
          t.id = static_cast<int>(taxels.size());
          t.n_P = Vec3(std::cos(phi), std::sin(phi), 0);
          t.p_PT = l.radius * t.n_P + Vec3(0, 0, -0.5 * l.length + (z + 0.5) * l.length / nz);
          taxels.push_back(t);
        }
      }
    }
  }
  const int n = static_cast<int>(taxels.size());
  return skin::SkinLayout(l.name, l.name, n, std::move(taxels));
}

std::vector<Link> arm_links() {
  const Mat3 forward = rotation_from_rpy(Vec3(0, M_PI / 2, 0));  // axis along +x
  return {{"l_upper_arm", 0.04, 0.25, make_pose(Vec3(0, 0.19, 1.0))},
          {"l_forearm", 0.035, 0.22, make_pose(Vec3(0.13, 0.19, 0.83), forward)},
          {"r_upper_arm", 0.04, 0.25, make_pose(Vec3(0, -0.19, 1.0))},
          {"r_forearm", 0.035, 0.22, make_pose(Vec3(0.13, -0.19, 0.83), forward)}};
}

world::ObjectSpec object(const std::string& name, world::ShapeType type, const Pose& X_WB, bool stimulus) {
  world::ObjectSpec o;
  o.name = name;
  o.shape.type = type;
  o.X_WB = X_WB;
  o.motion = world::Motion::kStatic;
  o.stimulus = stimulus;
  return o;
}

// The world of one benchmark: link colliders are convex hulls (as robot links from meshes
// are: a 64-sided prism (128 vertices) per arm link, a box hull for the torso), registered through the
// engine's extension point like robot links; or primitives (btCylinderShape, btBoxShape).
struct Scene {
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::unique_ptr<world::PhysicsWorld> world;
  std::vector<Link> links;
  std::vector<world::BodyId> link_ids;
  std::vector<skin::SkinLayout> layouts;
  std::vector<Pose> X_WP;                 ///< per part: its frame in W
  std::vector<world::BodyId> part_body;   ///< per part: the body it sits on
  ~Scene() {
    for (auto& o : objects) world->bullet_world().removeCollisionObject(o.get());
    world.reset();
  }
};

void add_hull_link(Scene& s, const std::string& name, const std::vector<Vec3>& points, const Pose& X_WL) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const auto& p : points) hull->addPoint(btVector3(p.x(), p.y(), p.z()), false);
  hull->recalcLocalAabb();
  hull->setMargin(0.0005);
  auto obj = std::make_unique<btCollisionObject>();
  obj->setCollisionShape(hull.get());
  btTransform T;
  T.setOrigin(btVector3(X_WL.translation().x(), X_WL.translation().y(), X_WL.translation().z()));
  const Quat q(X_WL.linear());
  T.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
  obj->setWorldTransform(T);
  obj->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
  s.world->bullet_world().addCollisionObject(obj.get());
  world::BodyInfo info;
  info.name = name;
  info.kind = world::BodyKind::kRobotLink;
  info.motion = world::Motion::kStatic;
  info.robot = "bench";
  info.link = name;
  s.link_ids.push_back(s.world->register_body(obj.get(), info));
  s.shapes.push_back(std::move(hull));
  s.objects.push_back(std::move(obj));
}

std::unique_ptr<Scene> make_scene(double pitch, bool hull_links) {
  auto sp = std::make_unique<Scene>();
  Scene& s = *sp;
  s.world = std::make_unique<world::PhysicsWorld>(world::PhysicsSpec{});
  s.links = arm_links();
  for (const auto& l : s.links) {
    if (hull_links) {
      std::vector<Vec3> pts;
      // 128 vertices: the robot loader's hull cap (SimRobotOptions::max_hull_vertices).
      for (int k = 0; k < 64; ++k) {
        const double a = 2 * M_PI * k / 64;
        for (double z : {-0.5 * l.length, 0.5 * l.length}) pts.emplace_back(l.radius * std::cos(a), l.radius * std::sin(a), z);
      }
      add_hull_link(s, l.name, pts, l.X_WL);
    } else {
      auto o = object(l.name, world::ShapeType::kCylinder, l.X_WL, false);
      o.shape.radius = l.radius;
      o.shape.length = l.length;
      s.link_ids.push_back(s.world->add_object(o));
    }
    s.layouts.push_back(cylinder_skin(l, pitch));
  }
  const Vec3 torso_size(0.12, 0.25, 0.35);
  const Pose X_W_torso = make_pose(Vec3(-0.02, 0, 1.0));
  if (hull_links) {
    std::vector<Vec3> pts;
    for (int k = 0; k < 8; ++k)
      pts.push_back(0.5 * Vec3((k & 1 ? 1 : -1) * torso_size.x(), (k & 2 ? 1 : -1) * torso_size.y(), (k & 4 ? 1 : -1) * torso_size.z()));
    add_hull_link(s, "torso", pts, X_W_torso);
  } else {
    auto torso = object("torso", world::ShapeType::kBox, X_W_torso, false);
    torso.shape.size = torso_size;
    s.link_ids.push_back(s.world->add_object(torso));
  }
  // Five stimuli 5-12 cm from the arms.
  auto a = object("ball", world::ShapeType::kSphere, make_pose(Vec3(0.15, 0.19, 0.83 + 0.035 + 0.08 + 0.03)), true);
  a.shape.radius = 0.03;
  auto b = object("cube", world::ShapeType::kBox, make_pose(Vec3(0, 0.19 + 0.04 + 0.1, 1.0), rotation_from_rpy(Vec3(0.3, 0.2, 0.1))), true);
  b.shape.size = Vec3(0.05, 0.05, 0.05);
  auto c = object("can", world::ShapeType::kCylinder, make_pose(Vec3(0.1, -0.19, 0.83 - 0.035 - 0.06 - 0.05)), true);
  c.shape.radius = 0.02;
  c.shape.length = 0.1;
  auto d = object("finger", world::ShapeType::kCapsule, make_pose(Vec3(0.04 + 0.09, -0.19, 1.05), rotation_from_rpy(Vec3(0.5, 0, 0))), true);
  d.shape.radius = 0.01;
  d.shape.length = 0.05;
  auto e = object("big_ball", world::ShapeType::kSphere, make_pose(Vec3(0.3, 0, 0.9)), true);
  e.shape.radius = 0.05;
  for (const auto& o : {a, b, c, d, e}) s.world->add_object(o);
  for (size_t p = 0; p < s.links.size(); ++p) {
    s.X_WP.push_back(s.links[p].X_WL);
    s.part_body.push_back(s.link_ids[p]);
  }
  return sp;
}

// robots/icub in the Gazebo home pose with its generated skin, and 5 stimuli placed along
// taxel normals 5-12 cm from the forearms, an upper arm and a palm.
std::unique_ptr<Scene> make_icub_scene() {
  const std::filesystem::path src = PERISKIN_SOURCE_DIR;
  auto sp = std::make_unique<Scene>();
  Scene& s = *sp;
  s.world = std::make_unique<world::PhysicsWorld>(world::PhysicsSpec{});
  world::RobotSpec r;
  r.name = "icub";
  r.urdf = src / "robots/icub/icub.urdf";
  r.initial_joints = {{"l_shoulder_pitch", -0.5236}, {"l_shoulder_roll", 0.5236}, {"l_elbow", 0.7854},
                      {"r_shoulder_pitch", -0.5236}, {"r_shoulder_roll", 0.5236}, {"r_elbow", 0.7854}};
  const auto& kin = s.world->add_robot(r).kinematics();
  const auto& model = s.world->robot("icub").model();
  for (const auto& [file, frame] : std::vector<std::pair<std::string, std::string>>{
           {"left_forearm", "l_forearm_dh_frame"}, {"right_forearm", "r_forearm_dh_frame"},
           {"left_hand", "l_hand_dh_frame"},       {"right_hand", "r_hand_dh_frame"},
           {"left_upper_arm", "l_upper_arm"},      {"right_upper_arm", "r_upper_arm"},
           {"torso", "chest"}}) {
    s.layouts.push_back(skin::load_skin_layout(src / "robots/icub/skin" / (file + ".txt")));
    const auto body = *s.world->find("icub/" + model.links[static_cast<size_t>(kin.frame_body(frame))].name);
    s.part_body.push_back(body);
    s.X_WP.push_back(s.world->pose(body) * kin.frame_in_body(frame));
    s.links.push_back({file, 0, 0, s.X_WP.back()});
  }
  s.link_ids = s.part_body;
  // A stimulus centred `gap` beyond taxel `id` of part `p` along its normal.
  auto along = [&](size_t p, int id, double gap) {
    const auto& t = s.layouts[p].taxels()[static_cast<size_t>(s.layouts[p].index_of(id))];
    return make_pose(s.X_WP[p] * t.p_PT + gap * (s.X_WP[p].linear() * t.n_P), rotation_from_rpy(Vec3(0.3, 0.2, 0.1)));
  };
  auto a = object("ball", world::ShapeType::kSphere, along(0, 12 * 10 + 3, 0.03 + 0.08), true);
  a.shape.radius = 0.03;
  auto b = object("cube", world::ShapeType::kBox, along(4, 12 * 20 + 3, 0.025 + 0.1), true);
  b.shape.size = Vec3(0.05, 0.05, 0.05);
  auto c = object("can", world::ShapeType::kCylinder, along(1, 12 * 13 + 3, 0.02 + 0.06), true);
  c.shape.radius = 0.02;
  c.shape.length = 0.1;
  auto d = object("finger", world::ShapeType::kCapsule, along(3, 100, 0.01 + 0.05), true);
  d.shape.radius = 0.01;
  d.shape.length = 0.05;
  auto e = object("big_ball", world::ShapeType::kSphere, along(5, 12 * 22 + 3, 0.05 + 0.12), true);
  e.shape.radius = 0.05;
  for (const auto& o : {a, b, c, d, e}) s.world->add_object(o);
  return sp;
}

// Independent ground truth for disagreements: sphere tracing (engine/skin/shape_sdf.h).
double march(const std::vector<skin::Stimulus>& stimuli, const Vec3& o_W, const Vec3& d_W, double t_max) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& st : stimuli) {
    best = std::min(best, skin::march_ray(st.shape, st.X_WS, o_W, d_W, t_max, 1e-9, 100000));
  }
  return best;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

nlohmann::json run_case(const Scene& s, int rays, bool states, int repeats, int baseline_repeats) {
  skin::ProximityOptions o;
  o.rf.rays = rays;
  o.states = states;
  std::vector<skin::ProximitySensor> sensors;
  int taxels = 0;
  for (const auto& l : s.layouts) {
    sensors.emplace_back(l, o);
    taxels += sensors.back().num_taxels();
  }
  const auto& w = *s.world;
  std::vector<skin::Stimulus> stimuli;
  std::vector<skin::ProximityResult> results(sensors.size());
  // Ours: one skin update = gather stimuli + every part's sensing.
  auto update = [&] {
    skin::collect_stimuli(w, s.link_ids, stimuli);
    for (size_t p = 0; p < sensors.size(); ++p) {
      sensors[p].sense(s.X_WP[p], Vec3::Zero(), Vec3::Zero(), stimuli, results[p]);
    }
  };
  update();  // warm
  // Baseline: a whole-world rayTest per taxel ray, ignoring the taxel's own link.
  const auto dirs_T = o.rf.ray_directions();
  std::vector<std::vector<double>> nearest(s.layouts.size());
  std::vector<std::vector<int>> nearest_body(s.layouts.size());
  auto baseline = [&] {
    for (size_t p = 0; p < s.layouts.size(); ++p) {
      nearest[p].assign(s.layouts[p].taxels().size(), std::numeric_limits<double>::infinity());
      nearest_body[p].assign(s.layouts[p].taxels().size(), -1);
      for (size_t i = 0; i < s.layouts[p].taxels().size(); ++i) {
        const auto& t = s.layouts[p].taxels()[i];
        const Pose X_WT = s.X_WP[p] * skin::taxel_pose(t.p_PT, t.n_P);
        for (const auto& d : dirs_T) {
          const Vec3 from = X_WT.translation();
          const auto h = w.ray_cast(from, from + o.rf.range * (X_WT.linear() * d), s.part_body[p]);
          if (h.hit && h.distance < nearest[p][i]) {
            nearest[p][i] = h.distance;
            nearest_body[p][i] = h.body;
          }
        }
      }
    }
  };
  // Interleaved, so that load from elsewhere on the machine hits both alike.
  std::vector<double> ours, base;
  const int per_round = std::max(1, repeats / baseline_repeats);
  for (int r = 0; r < baseline_repeats; ++r) {
    for (int k = 0; k < per_round; ++k) ours.push_back(time_repeated(1, update).median_s);
    base.push_back(time_repeated(1, baseline).median_s);
  }
  size_t hits = 0, states_n = 0;
  int64_t cone_tests = 0, ray_tests = 0;
  for (const auto& res : results) {
    hits += res.hits.size();
    states_n += res.states.size();
    cone_tests += res.cone_tests;
    ray_tests += res.ray_tests;
  }
  // Agreement where the baseline's first hit is a stimulus.
  double max_diff = 0.0, ours_vs_march = 0.0, bullet_vs_march = 0.0;
  int compared = 0, missing = 0, marched = 0, bullet_false = 0, ours_wrong = 0;
  nlohmann::json per_object = nlohmann::json::object();
  for (size_t p = 0; p < s.layouts.size(); ++p) {
    for (size_t i = 0; i < nearest[p].size(); ++i) {
      const int body = nearest_body[p][i];
      if (body < 0 || !w.info(body).stimulus) continue;
      const int id = s.layouts[p].taxels()[i].id;
      auto it = std::find_if(results[p].hits.begin(), results[p].hits.end(),
                             [&](const skin::TaxelHit& h) { return h.taxel == id; });
      const double diff = it == results[p].hits.end() ? std::numeric_limits<double>::infinity()
                                                      : std::abs(it->distance - nearest[p][i]);
      if (diff > 1e-4) {
        // Disagreement: ray-march the taxel's rays against the stimuli.
        const auto& t = s.layouts[p].taxels()[i];
        const Pose X_WT = s.X_WP[p] * skin::taxel_pose(t.p_PT, t.n_P);
        double truth = std::numeric_limits<double>::infinity();
        for (const auto& d : dirs_T) truth = std::min(truth, march(stimuli, X_WT.translation(), X_WT.linear() * d, o.rf.range));
        const double ours_d = it == results[p].hits.end() ? std::numeric_limits<double>::infinity() : it->distance;
        if (std::isfinite(truth) != std::isfinite(ours_d)) ++ours_wrong;
        else if (std::isfinite(truth)) ours_vs_march = std::max(ours_vs_march, std::abs(ours_d - truth));
        if (!std::isfinite(truth)) ++bullet_false;  // Bullet hit a stimulus no ray reaches
        else bullet_vs_march = std::max(bullet_vs_march, std::abs(nearest[p][i] - truth));
        ++marched;
      }
      if (it == results[p].hits.end()) {
        ++missing;
        continue;
      }
      max_diff = std::max(max_diff, diff);
      const auto& name = w.info(body).name;
      per_object[name] = std::max(per_object.value(name, 0.0), diff);
      ++compared;
    }
  }
  const double us = median(ours) * 1e6;
  const double base_us = median(base) * 1e6;
  return {{"taxels", taxels},
          {"parts", sensors.size()},
          {"stimuli", stimuli.size()},
          {"rays_per_taxel", rays},
          {"stimulus_states", states},
          {"median_us_per_update", us},
          {"min_us_per_update", *std::min_element(ours.begin(), ours.end()) * 1e6},
          {"baseline_bullet_raytest_us_per_update", base_us},
          {"baseline_min_us_per_update", *std::min_element(base.begin(), base.end()) * 1e6},
          {"ratio_baseline_to_ours", base_us / us},
          // Minima are the better estimate on a loaded machine (long baseline runs are
          // preempted far more often than short skin updates).
          {"ratio_of_minima", *std::min_element(base.begin(), base.end()) / *std::min_element(ours.begin(), ours.end())},
          {"taxels_hit", hits},
          {"stimulus_states_found", states_n},
          {"taxel_stimulus_pairs_past_culling", cone_tests},
          {"exact_ray_tests", ray_tests},
          {"baseline_agreement", {{"compared_taxels", compared}, {"missed_by_ours", missing}, {"max_abs_diff_m", max_diff}, {"max_abs_diff_m_by_object", per_object},
                                  {"disagreements_ray_marched", marched},
                                  {"ours_vs_ray_marching_max_abs_diff_m", ours_vs_march},
                                  {"ours_hit_or_miss_wrong", ours_wrong},
                                  {"bullet_vs_ray_marching_max_abs_diff_m", bullet_vs_march},
                                  {"bullet_false_hits", bullet_false}}},
          {"repeats", static_cast<int>(ours.size())},
          {"baseline_repeats", baseline_repeats}};
}

nlohmann::json skin_bench(const BenchOptions& opt) {
  const int repeats = std::max(21, static_cast<int>(301 * opt.scale));
  const int base_repeats = std::max(3, static_cast<int>(7 * opt.scale));
  nlohmann::json j;
  const auto fine = make_scene(0.0065, true);
  j["pitch_6.5mm_1ray"] = run_case(*fine, 1, true, repeats, base_repeats);
  j["pitch_6.5mm_1ray_no_states"] = run_case(*fine, 1, false, repeats, base_repeats);
  j["pitch_6.5mm_10rays"] = run_case(*fine, 10, true, repeats, std::max(1, base_repeats / 2));
  const auto coarse = make_scene(0.0105, true);
  j["pitch_10.5mm_1ray"] = run_case(*coarse, 1, true, repeats, base_repeats);
  // The same with primitive link colliders: Bullet's cheapest case, for reference.
  const auto fine_primitive = make_scene(0.0065, false);
  j["pitch_6.5mm_1ray_primitive_links"] = run_case(*fine_primitive, 1, true, repeats, base_repeats);
  // robots/icub's own default upper-body skin on the robot.
  const auto icub = make_icub_scene();
  j["icub_skin_1ray"] = run_case(*icub, 1, true, repeats, base_repeats);
  j["icub_skin_1ray_no_states"] = run_case(*icub, 1, false, repeats, base_repeats);
  j["icub_skin_10rays"] = run_case(*icub, 10, true, repeats, std::max(1, base_repeats / 2));
  j["link_colliders"] = "convex hulls (64-sided prisms of 128 vertices, box hull) unless *_primitive_links";
  j["goal"] = "under 150 us per update and more than 100x faster than the baseline (1 ray, 4000+ taxels)";
  return j;
}

PERISKIN_BENCH("skin", "skin update (4 arm parts, ~5000 taxels; robots/icub's 2028-taxel skin; 5 stimuli) vs a Bullet rayTest per ray", skin_bench);

}  // namespace
}  // namespace periskin::bench
