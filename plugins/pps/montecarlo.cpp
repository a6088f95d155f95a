#include "plugins/pps/montecarlo.h"

#include <cmath>

#include "engine/core/error.h"
#include "engine/core/rng.h"
#include "plugins/pps/json_fields.h"

namespace periskin::pps {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

MonteCarloParams MonteCarloParams::fig2() {
  MonteCarloParams p;
  p.position_noise_sd_m = 0.001;
  return p;
}

MonteCarloParams MonteCarloParams::fig3() {
  MonteCarloParams p = fig2();
  p.speed_min_mps = 0.02;
  p.speed_max_mps = 0.12;
  p.velocity_noise_sd_mps = 0.01;
  p.offset_m = Vec3(0, 0, -0.1);
  return p;
}

MonteCarloParams MonteCarloParams::paper() {
  MonteCarloParams p;
  p.landing = LandingModel::kGaussianPerAxis;
  p.landing_sigma_m = 0.05;
  p.speed_min_mps = 0.05;
  p.speed_max_mps = 0.15;
  return p;
}

void MonteCarloParams::validate(const std::string& where) const {
  auto bad = [&](const std::string& w) { throw core::InputError(where + ": " + w); };
  if (num_objects < 0) bad("num_objects >= 0 expected");
  if (!(start_distance_min_m > 0 && start_distance_min_m <= start_distance_max_m))
    bad("0 < start_distance_min_m <= start_distance_max_m expected");
  if (!(start_polar_max_deg >= 0 && start_polar_max_deg < 90)) bad("start_polar_max_deg in [0, 90) expected");
  if (!(landing_sigma_m >= 0)) bad("landing_sigma_m >= 0 expected");
  if (!(speed_min_mps > 0 && speed_min_mps <= speed_max_mps)) bad("0 < speed_min_mps <= speed_max_mps expected");
  if (!(sample_period_s > 0)) bad("sample_period_s > 0 expected");
  if (max_samples < 0) bad("max_samples >= 0 expected");
  if (!(position_noise_sd_m >= 0 && velocity_noise_sd_mps >= 0)) bad("noise sd >= 0 expected");
  if (!offset_m.allFinite()) bad("offset_m finite expected");
}

nlohmann::json to_json(const MonteCarloParams& p) {
  return {{"num_objects", p.num_objects},
          {"start_distance_min_m", p.start_distance_min_m},
          {"start_distance_max_m", p.start_distance_max_m},
          {"start_polar_max_deg", p.start_polar_max_deg},
          {"landing", p.landing == LandingModel::kHalfNormalRadius ? "half_normal_radius" : "gaussian_per_axis"},
          {"landing_sigma_m", p.landing_sigma_m},
          {"speed_min_mps", p.speed_min_mps},
          {"speed_max_mps", p.speed_max_mps},
          {"sample_period_s", p.sample_period_s},
          {"max_samples", p.max_samples},
          {"taxel_radius_m", p.taxel_radius_m},
          {"positive_radius_m", p.positive_radius_m},
          {"neighbour_distance_m", p.neighbour_distance_m},
          {"neighbour_radius_m", p.neighbour_radius_m},
          {"misses_are_negative", p.misses_are_negative},
          {"position_noise_sd_m", p.position_noise_sd_m},
          {"velocity_noise_sd_mps", p.velocity_noise_sd_mps},
          {"offset_m", {p.offset_m.x(), p.offset_m.y(), p.offset_m.z()}},
          {"offset_mode", p.offset_mode == OffsetMode::kDistance ? "distance" : "position"},
          {"convention", p.convention == DistanceConvention::kEuclidean ? "euclidean" : "along_trajectory"}};
}

MonteCarloParams montecarlo_params_from_json(const nlohmann::json& j, const std::string& where,
                                             const MonteCarloParams& base) {
  detail::JsonFields f(j, where);
  MonteCarloParams p = base;
  std::string s;
  f.get("num_objects", p.num_objects);
  f.get("start_distance_min_m", p.start_distance_min_m);
  f.get("start_distance_max_m", p.start_distance_max_m);
  f.get("start_polar_max_deg", p.start_polar_max_deg);
  if (f.has("landing")) {
    f.get("landing", s);
    if (s == "half_normal_radius") p.landing = LandingModel::kHalfNormalRadius;
    else if (s == "gaussian_per_axis") p.landing = LandingModel::kGaussianPerAxis;
    else f.fail("landing", "\"half_normal_radius\" or \"gaussian_per_axis\"", j.at("landing"));
  }
  f.get("landing_sigma_m", p.landing_sigma_m);
  f.get("speed_min_mps", p.speed_min_mps);
  f.get("speed_max_mps", p.speed_max_mps);
  f.get("sample_period_s", p.sample_period_s);
  f.get("max_samples", p.max_samples);
  f.get("taxel_radius_m", p.taxel_radius_m);
  f.get("positive_radius_m", p.positive_radius_m);
  f.get("neighbour_distance_m", p.neighbour_distance_m);
  f.get("neighbour_radius_m", p.neighbour_radius_m);
  f.get("misses_are_negative", p.misses_are_negative);
  f.get("position_noise_sd_m", p.position_noise_sd_m);
  f.get("velocity_noise_sd_mps", p.velocity_noise_sd_mps);
  if (f.has("offset_m")) {
    const auto& o = f.raw("offset_m");
    if (!o.is_array() || o.size() != 3) f.fail("offset_m", "[x, y, z] in m", o);
    for (int k = 0; k < 3; ++k) {
      if (!o[k].is_number()) f.fail("offset_m", "[x, y, z] numbers", o);
      p.offset_m[k] = o[k].get<double>();
    }
  }
  if (f.has("offset_mode")) {
    f.get("offset_mode", s);
    if (s == "distance") p.offset_mode = OffsetMode::kDistance;
    else if (s == "position") p.offset_mode = OffsetMode::kPosition;
    else f.fail("offset_mode", "\"distance\" or \"position\"", j.at("offset_mode"));
  }
  if (f.has("convention")) {
    f.get("convention", s);
    if (s == "euclidean") p.convention = DistanceConvention::kEuclidean;
    else if (s == "along_trajectory") p.convention = DistanceConvention::kAlongTrajectory;
    else f.fail("convention", "\"euclidean\" or \"along_trajectory\"", j.at("convention"));
  }
  f.finish();
  p.validate(where);
  return p;
}

std::vector<McObject> generate_montecarlo(const MonteCarloParams& p, uint64_t seed) {
  p.validate();
  core::RngStream rng(seed, "pps/montecarlo");
  std::vector<McObject> out;
  out.reserve(p.num_objects);
  for (int k = 0; k < p.num_objects; ++k) {
    McObject o;
    o.index = k;
    // Start: distance uniform, polar angle uniform in [0, max], azimuth uniform.
    const double r0 = rng.uniform(p.start_distance_min_m, p.start_distance_max_m);
    const double th = rng.uniform(0.0, p.start_polar_max_deg * kPi / 180.0);
    const double ph = rng.uniform(0.0, 2 * kPi);
    o.start = Vec3(r0 * std::sin(th) * std::cos(ph), r0 * std::sin(th) * std::sin(ph), r0 * std::cos(th));
    // Landing point on z = 0.
    if (p.landing == LandingModel::kHalfNormalRadius) {
      const double r = std::abs(rng.normal(0.0, p.landing_sigma_m));
      const double a = rng.uniform(0.0, 2 * kPi);
      o.landing = Vec3(r * std::cos(a), r * std::sin(a), 0.0);
    } else {
      const double x = rng.normal(0.0, p.landing_sigma_m);
      const double y = rng.normal(0.0, p.landing_sigma_m);
      o.landing = Vec3(x, y, 0.0);
    }
    o.speed_mps = rng.uniform(p.speed_min_mps, p.speed_max_mps);
    // Outcome: the virtual taxel, one of the three neighbours, or a miss.
    const double rl = o.landing.head<2>().norm();
    if (rl <= p.positive_radius_m) {
      o.outcome = McOutcome::kPositive;
    } else {
      for (int n = 0; n < 3; ++n) {
        const double a = n * 2.0 * kPi / 3.0;
        const Vec3 c(p.neighbour_distance_m * std::cos(a), p.neighbour_distance_m * std::sin(a), 0);
        if ((o.landing - c).head<2>().norm() <= p.neighbour_radius_m) {
          o.outcome = McOutcome::kNeighbour;
          o.neighbour = n;
          break;
        }
      }
    }
    // Straight line at constant speed, sampled until the landing.
    const Vec3 path = o.landing - o.start;
    const Vec3 v = path.normalized() * o.speed_mps;
    o.contact_time_s = path.norm() / o.speed_mps;
    const int n_samples = static_cast<int>(std::floor(o.contact_time_s / p.sample_period_s)) + 1;
    const int first = p.max_samples > 0 ? std::max(0, n_samples - p.max_samples) : 0;
    for (int s = 0; s < n_samples; ++s) {
      const double t = s * p.sample_period_s;
      if (t >= o.contact_time_s && s > 0) break;
      TrajectorySample ts;
      ts.t = t;
      ts.p_TS = o.start + v * t;
      ts.v_TS_T = v;
      // Noise draws for every sample (also dropped ones) keep streams aligned.
      const Vec3 np(rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1));
      const Vec3 nv(rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1));
      ts.p_TS += p.position_noise_sd_m * np;
      ts.v_TS_T += p.velocity_noise_sd_mps * nv;
      if (p.offset_mode == OffsetMode::kPosition) ts.p_TS += p.offset_m;
      if (s >= first) o.samples.push_back(ts);
    }
    out.push_back(std::move(o));
  }
  return out;
}

std::vector<StimulusEvent> montecarlo_events(const std::vector<McObject>& objects,
                                             const MonteCarloParams& p) {
  std::vector<StimulusEvent> ev;
  for (const auto& o : objects) {
    if (o.outcome == McOutcome::kMiss && !p.misses_are_negative) continue;
    StimulusEvent e;
    e.id = o.index;
    e.touched = o.outcome == McOutcome::kPositive;
    e.samples = o.samples;
    ev.push_back(std::move(e));
  }
  return ev;
}

GeometryParams montecarlo_geometry(const MonteCarloParams& p) {
  GeometryParams g;
  g.convention = p.convention;
  g.rf.shape = ReceptiveFieldShape::kNone;
  g.rf.d_min_m = -1e9;
  g.rf.d_max_m = 1e9;
  if (p.offset_mode == OffsetMode::kDistance) g.distance_offset_m = p.offset_m.z();
  return g;
}

}  // namespace periskin::pps
