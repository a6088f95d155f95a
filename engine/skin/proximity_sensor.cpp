#include "engine/skin/proximity_sensor.h"

#include <algorithm>
#include <cmath>

#include "engine/skin/pps_quantities.h"
#include "engine/skin/shape_queries.h"
#include "engine/skin/taxel_frame.h"

namespace periskin::skin {
namespace {

// Does the ball (centre at v from the apex, radius R) meet the cone (apex 0, unit axis a,
// half-angle with cos c, sin s <= pi/2... or wider)? Ignores the cone's length (the caller
// checks it). accept when angle(v, a) <= half + asin(R / |v|), without trigonometry.
inline bool ball_meets_cone(const Vec3& v, double dist, double R, const Vec3& a, double c, double s) {
  if (dist <= R) return true;
  const double sin_b = R / dist;
  const double cos_b = std::sqrt(1.0 - sin_b * sin_b);
  if (s * cos_b + c * sin_b < 0.0) return true;  // half + b > pi: everything
  return v.dot(a) >= dist * (c * cos_b - s * sin_b);
}

// The same for a cone of half-angle <= 90 deg, without square roots or divisions: the ball
// misses the (convex) cone when it lies beyond the supporting plane through the apex on its
// side, i.e. when rho cos(half) - a sin(half) > R (a = v.axis, rho = |v - a axis|), or
// entirely behind the apex plane (a < -R). Conservative near the apex.
inline bool ball_meets_narrow_cone(const Vec3& v, double dist2, double R, const Vec3& axis, double c, double s) {
  const double a = v.dot(axis);
  const double rhs = R + a * s;
  if (a < -R || rhs < 0.0) return false;
  return (dist2 - a * a) * c * c <= rhs * rhs;
}

}  // namespace

ProximitySensor::ProximitySensor(const SkinLayout& layout, ProximityOptions options)
    : options_(std::move(options)) {
  const auto dirs_T = options_.rf.ray_directions();
  rays_ = static_cast<int>(dirs_T.size());
  cos_half_ = std::cos(options_.rf.half_angle);
  sin_half_ = std::sin(options_.rf.half_angle);
  double ray_angle = 0.0;
  for (const auto& d : dirs_T) ray_angle = std::max(ray_angle, std::acos(std::clamp(d.z(), -1.0, 1.0)));
  cos_rays_ = std::cos(ray_angle);
  sin_rays_ = std::sin(ray_angle);
  const double field_angle = options_.states ? options_.rf.half_angle : ray_angle;
  for (const auto& t : layout.taxels()) {
    if (t.thermal) continue;
    ids_.push_back(t.id);
    p_P_.push_back(t.p_PT);
    n_P_.push_back(t.n_P);
    const Pose X_PT = taxel_pose(t.p_PT, t.n_P);
    R_PT_.push_back(X_PT.linear());
    for (const auto& d : dirs_T) dirs_P_.push_back(X_PT.linear() * d);
  }
  // Clusters of consecutive taxels (layout files keep a module's taxels together).
  const int n = num_taxels();
  const int size = std::max(1, options_.cluster_size);
  for (int b = 0; b < n; b += size) {
    Cluster c;
    c.begin = b;
    c.end = std::min(n, b + size);
    for (int i = c.begin; i < c.end; ++i) c.c += p_P_[static_cast<size_t>(i)];
    c.c /= (c.end - c.begin);
    for (int i = c.begin; i < c.end; ++i) c.r = std::max(c.r, (p_P_[static_cast<size_t>(i)] - c.c).norm());
    Vec3 mean = Vec3::Zero();
    for (int i = c.begin; i < c.end; ++i) mean += n_P_[static_cast<size_t>(i)];
    double open = M_PI;  // normals spread over more than a hemisphere: no cone cull
    if (mean.norm() > 1e-6) {
      c.axis = mean.normalized();
      double spread = 0.0;
      for (int i = c.begin; i < c.end; ++i)
        spread = std::max(spread, std::acos(std::clamp(c.axis.dot(n_P_[static_cast<size_t>(i)]), -1.0, 1.0)));
      open = std::min(M_PI, field_angle + spread);
    }
    c.cos_open = std::cos(open);
    c.sin_open = std::sin(open);
    clusters_.push_back(c);
  }
  if (n > 0) {
    for (const auto& p : p_P_) center_P_ += p;
    center_P_ /= n;
    for (const auto& p : p_P_) radius_ = std::max(radius_, (p - center_P_).norm());
  }
}

void ProximitySensor::sense(const Pose& X_WP, const Vec3& v_WP, const Vec3& w_WP,
                            const std::vector<Stimulus>& stimuli, ProximityResult& out) const {
  out.clear();
  const double range = options_.rf.range;
  const Pose X_PW = X_WP.inverse();
  const Mat3 R_PW = X_PW.linear();
  // The part's own twist expressed in P (the taxels' velocities follow from it).
  const Vec3 v_P_P = options_.relative_velocity ? Vec3(R_PW * v_WP) : Vec3::Zero();
  const Vec3 w_P_P = options_.relative_velocity ? Vec3(R_PW * w_WP) : Vec3::Zero();
  const bool part_moves = !v_P_P.isZero(0.0) || !w_P_P.isZero(0.0);

  // Stimuli in P, culled by the part's bounding sphere.
  local_.clear();
  for (size_t k = 0; k < stimuli.size(); ++k) {
    const Stimulus& s = stimuli[k];
    Local l;
    l.index = static_cast<int>(k);
    l.s = &s;
    const Pose X_PS = X_PW * s.X_WS;
    l.c_P = X_PS.translation();
    l.R_SP = X_PS.linear().transpose();
    l.v_S_P = R_PW * s.v_WS;
    l.w_S_P = R_PW * s.w_WS;
    l.reach = range + s.bounding_radius;
    if ((l.c_P - center_P_).norm() <= radius_ + l.reach) local_.push_back(l);
  }
  if (local_.empty()) return;

  for (const Cluster& cl : clusters_) {
    near_.clear();
    for (const Local& l : local_) {
      // Any field of the cluster lies in the cone (apex c, axis, open) dilated by r.
      const Vec3 v = l.c_P - cl.c;
      const double dist2 = v.squaredNorm();
      const double reach = cl.r + l.reach;
      if (dist2 > reach * reach) continue;
      const double R = l.s->bounding_radius + cl.r;
      const bool meets = cl.cos_open >= 0.0 ? ball_meets_narrow_cone(v, dist2, R, cl.axis, cl.cos_open, cl.sin_open)
                                            : ball_meets_cone(v, std::sqrt(dist2), R, cl.axis, cl.cos_open, cl.sin_open);
      if (!meets) continue;
      near_.push_back(&l);
    }
    if (near_.empty()) continue;
    for (int i = cl.begin; i < cl.end; ++i) {
      const size_t ui = static_cast<size_t>(i);
      const Vec3& p = p_P_[ui];
      const Vec3& n = n_P_[ui];
      double best = std::numeric_limits<double>::infinity();
      int best_k = -1;
      for (const Local* l : near_) {
        // Cone of the field against the stimulus bounding sphere (no trigonometry):
        // accept when angle(v, n) <= half_angle + asin(R / |v|).
        const Vec3 v = l->c_P - p;
        const double dist2 = v.squaredNorm();
        if (dist2 > l->reach * l->reach) continue;
        const double R = l->s->bounding_radius;
        const bool in_rays = ball_meets_narrow_cone(v, dist2, R, n, cos_rays_, sin_rays_);
        if (!in_rays && (!options_.states || !ball_meets_narrow_cone(v, dist2, R, n, cos_half_, sin_half_))) continue;
        ++out.cone_tests;
        const Vec3 o_P = p - l->c_P;  // the taxel seen from the stimulus origin, in P
        double t_min = std::numeric_limits<double>::infinity();
        if (in_rays) {
          // Exact rays in the stimulus frame.
          const Vec3 o_S = l->R_SP * o_P;
          const double c = o_P.squaredNorm() - R * R;
          for (int r = 0; r < rays_; ++r) {
            const Vec3& d_P = dirs_P_[ui * static_cast<size_t>(rays_) + static_cast<size_t>(r)];
            // The ray against the bounding sphere first (outside it and missing it: no hit).
            const double b = o_P.dot(d_P);
            if (c > 0.0 && (b > 0.0 || b * b < c)) continue;
            const Vec3 d_S = l->R_SP * d_P;
            ++out.ray_tests;
            if (const auto t = ray_entry(l->s->shape, o_S, d_S, range)) t_min = std::min(t_min, *t);
          }
        }
        if (t_min < best) {
          best = t_min;
          best_k = l->index;
        }
        if (!options_.states) continue;
        // The stimulus point d refers to, in P.
        Vec3 q_P = l->c_P;
        if (options_.point == StimulusPoint::kNearest) {
          q_P = l->c_P + l->R_SP.transpose() * closest_point(l->s->shape, l->R_SP * o_P);
        }
        const Vec3 d_P = q_P - p;
        if (!std::isfinite(t_min)) {
          // Inside the cone: z > 0, |d| <= range, angle(d, n) <= half_angle (< 90 deg).
          const double z = d_P.dot(n);
          const double d2 = d_P.squaredNorm();
          if (!(z > 0.0 && d2 <= range * range && (cos_half_ <= 0.0 || z * z >= d2 * cos_half_ * cos_half_))) continue;
        }
        const Mat3& R_PT = R_PT_[ui];
        TaxelStimulusState st;
        st.taxel = ids_[ui];
        st.stimulus = l->index;
        st.p_TS = R_PT.transpose() * d_P;
        // Velocities (in W, expressed in P): of the stimulus point, minus the taxel's (rigid with P).
        Vec3 v_P = l->v_S_P;
        if (options_.point == StimulusPoint::kNearest) v_P += l->w_S_P.cross(q_P - l->c_P);
        if (part_moves) v_P -= v_P_P + w_P_P.cross(p);
        st.v_TS_T = R_PT.transpose() * v_P;
        st.D = pps_distance(st.p_TS);
        st.TTC = time_to_contact(st.p_TS, st.v_TS_T);
        st.ray_distance = t_min;
        out.states.push_back(st);
      }
      if (best_k >= 0) out.hits.push_back({ids_[ui], best_k, best});
    }
  }
}

}  // namespace periskin::skin
