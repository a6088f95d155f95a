#include "engine/skin/touch_sensor.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace periskin::skin {

TouchSensor::TouchSensor(const SkinLayout& layout, TouchOptions options)
    : options_(std::move(options)), channels_(layout.channels()) {
  for (const auto& t : layout.taxels()) {
    if (t.thermal) continue;
    ids_.push_back(t.id);
    p_P_.push_back(t.p_PT);
    n_P_.push_back(t.n_P);
    dead_.push_back(std::find(options_.dead.begin(), options_.dead.end(), t.id) != options_.dead.end());
  }
}

void TouchSensor::sense(const Pose& X_WP, const std::vector<TouchPoint>& points, core::RngStream* rng,
                        TouchResult& out) const {
  out.pressure.assign(static_cast<size_t>(channels_), 0.0);
  out.events.clear();
  const size_t n = ids_.size();
  std::vector<double> value(n, 0.0);
  const Pose X_PW = X_WP.inverse();
  std::vector<Vec3> points_P;
  points_P.reserve(points.size());
  for (const auto& c : points) points_P.push_back(X_PW * c.p_W);
  const double rho = options_.contact_radius;

  // Pressure: linear fall-off of each contact's force around it.
  if (!points.empty()) {
    for (size_t i = 0; i < n; ++i) {
      double sum = 0.0;
      for (size_t c = 0; c < points.size(); ++c) {
        const double d = (p_P_[i] - points_P[c]).norm();
        if (d < rho) sum += points[c].force * (1.0 - d / rho);
      }
      value[i] = options_.gain * sum;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    double v = value[i];
    if (options_.noise_sd > 0.0 && rng) v += rng->normal(0.0, options_.noise_sd);
    v = dead_[i] ? 0.0 : std::clamp(std::round(v), 0.0, 255.0);
    value[i] = v;
    out.pressure[static_cast<size_t>(ids_[i])] = v;
  }

  // Contact events: connected groups of active taxels (union-find over close pairs).
  std::vector<size_t> active;
  for (size_t i = 0; i < n; ++i) {
    if (value[i] > options_.threshold) active.push_back(i);
  }
  if (active.empty()) return;
  std::vector<size_t> parent(active.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  const double nd2 = options_.neighbor_distance * options_.neighbor_distance;
  for (size_t a = 0; a < active.size(); ++a) {
    for (size_t b = a + 1; b < active.size(); ++b) {
      if ((p_P_[active[a]] - p_P_[active[b]]).squaredNorm() <= nd2) parent[root(a)] = root(b);
    }
  }
  std::vector<int> group_of(active.size());
  std::vector<size_t> roots;
  for (size_t a = 0; a < active.size(); ++a) {
    const size_t r = root(a);
    auto it = std::find(roots.begin(), roots.end(), r);
    group_of[a] = static_cast<int>(it - roots.begin());
    if (it == roots.end()) roots.push_back(r);
  }
  out.events.resize(roots.size());
  std::vector<double> weight(roots.size(), 0.0);
  for (size_t a = 0; a < active.size(); ++a) {
    ContactEvent& e = out.events[static_cast<size_t>(group_of[a])];
    const size_t i = active[a];
    e.taxels.push_back(ids_[i]);
    e.cop_P += value[i] * p_P_[i];
    e.geo_center_P += p_P_[i];
    e.normal_P = (e.taxels.size() == 1 ? Vec3::Zero() : e.normal_P) + value[i] * n_P_[i];
    e.pressure += value[i];
    weight[static_cast<size_t>(group_of[a])] += value[i];
  }
  for (size_t g = 0; g < roots.size(); ++g) {
    ContactEvent& e = out.events[g];
    const double k = static_cast<double>(e.taxels.size());
    e.cop_P /= weight[g];
    e.geo_center_P /= k;
    e.normal_P.normalize();
    e.pressure /= k;
    e.cop_W = X_WP * e.cop_P;
    e.geo_center_W = X_WP * e.geo_center_P;
    e.normal_W = X_WP.linear() * e.normal_P;
  }
  // Forces and touching bodies: each contact point goes to the group of its nearest active taxel.
  for (size_t c = 0; c < points.size(); ++c) {
    double best = rho * rho;
    int g = -1;
    for (size_t a = 0; a < active.size(); ++a) {
      const double d2 = (p_P_[active[a]] - points_P[c]).squaredNorm();
      if (d2 < best) {
        best = d2;
        g = group_of[a];
      }
    }
    if (g < 0) continue;
    ContactEvent& e = out.events[static_cast<size_t>(g)];
    e.force += points[c].force;
    if (std::find(e.other_bodies.begin(), e.other_bodies.end(), points[c].other_body) == e.other_bodies.end())
      e.other_bodies.push_back(points[c].other_body);
  }
  for (auto& e : out.events) std::sort(e.other_bodies.begin(), e.other_bodies.end());
  // Stable order: by smallest taxel id (taxels are already ascending within a group).
  std::sort(out.events.begin(), out.events.end(),
            [](const ContactEvent& a, const ContactEvent& b) { return a.taxels.front() < b.taxels.front(); });
}

}  // namespace periskin::skin
