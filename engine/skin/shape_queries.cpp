#include "engine/skin/shape_queries.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace periskin::skin {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kParallel = 1e-12;

// Clips the interval [t0, t1] of the ray by the slab |o + t d| <= h on one axis.
inline bool clip_slab(double o, double d, double h, double& t0, double& t1) {
  if (std::abs(d) < kParallel) return std::abs(o) <= h;
  const double inv = 1.0 / d;
  double a = (-h - o) * inv;
  double b = (h - o) * inv;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}

// Entry into the interval [t0, t1] of the ray inside a convex solid, limited to [0, t_max].
inline std::optional<double> entry(double t0, double t1, double t_max) {
  if (t1 < 0.0 || t0 > t1) return std::nullopt;
  const double t = std::max(t0, 0.0);
  if (t > t_max) return std::nullopt;
  return t;
}

std::optional<double> sphere_entry(double r, const Vec3& o, const Vec3& d, double t_max) {
  const double b = o.dot(d);
  const double c = o.squaredNorm() - r * r;
  if (c <= 0.0) return 0.0;
  if (b > 0.0) return std::nullopt;  // outside and moving away
  const double disc = b * b - c;
  if (disc < 0.0) return std::nullopt;
  // Stable smaller root of t^2 + 2 b t + c = 0 with b <= 0: t = c / (-b + sqrt(disc)).
  const double t = c / (-b + std::sqrt(disc));
  if (t > t_max) return std::nullopt;
  return t;
}

std::optional<double> box_entry(const Vec3& h, const Vec3& o, const Vec3& d, double t_max) {
  double t0 = -kInf, t1 = kInf;
  for (int i = 0; i < 3; ++i) {
    if (!clip_slab(o[i], d[i], h[i], t0, t1)) return std::nullopt;
  }
  return entry(t0, t1, t_max);
}

std::optional<double> cylinder_entry(double r, double h, const Vec3& o, const Vec3& d, double t_max) {
  double t0 = -kInf, t1 = kInf;
  if (!clip_slab(o.z(), d.z(), h, t0, t1)) return std::nullopt;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  if (a < kParallel) {
    if (c > 0.0) return std::nullopt;
  } else {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double disc = b * b - a * c;
    if (disc < 0.0) return std::nullopt;
    const double s = std::sqrt(disc);
    // Stable roots of a t^2 + 2 b t + c = 0.
    const double q = b >= 0.0 ? -(b + s) : -(b - s);
    double ra = q / a;
    double rb = q != 0.0 ? c / q : ra;
    if (ra > rb) std::swap(ra, rb);
    t0 = std::max(t0, ra);
    t1 = std::min(t1, rb);
  }
  return entry(t0, t1, t_max);
}

std::optional<double> capsule_entry(double r, double h, const Vec3& o, const Vec3& d, double t_max) {
  // The capsule is the union of a finite cylinder and two balls: the first entry of a union
  // is the smallest entry of its parts.
  std::optional<double> best = cylinder_entry(r, h, o, d, t_max);
  for (double z : {-h, h}) {
    const auto t = sphere_entry(r, o - Vec3(0, 0, z), d, t_max);
    if (t && (!best || *t < *best)) best = t;
  }
  return best;
}

}  // namespace

std::optional<double> ray_entry(const world::ShapeSpec& s, const Vec3& o, const Vec3& d, double t_max) {
  switch (s.type) {
    case world::ShapeType::kSphere:
      return sphere_entry(s.radius, o, d, t_max);
    case world::ShapeType::kBox:
      return box_entry(0.5 * s.size, o, d, t_max);
    case world::ShapeType::kCylinder:
      return cylinder_entry(s.radius, 0.5 * s.length, o, d, t_max);
    case world::ShapeType::kCapsule:
      return capsule_entry(s.radius, 0.5 * s.length, o, d, t_max);
  }
  return std::nullopt;
}

Vec3 closest_point(const world::ShapeSpec& s, const Vec3& q) {
  switch (s.type) {
    case world::ShapeType::kSphere: {
      const double n = q.norm();
      return n <= s.radius ? q : Vec3(q * (s.radius / n));
    }
    case world::ShapeType::kBox: {
      const Vec3 h = 0.5 * s.size;
      return q.cwiseMax(-h).cwiseMin(h);
    }
    case world::ShapeType::kCylinder: {
      Vec3 p = q;
      const double rho = std::hypot(q.x(), q.y());
      if (rho > s.radius) {
        p.x() *= s.radius / rho;
        p.y() *= s.radius / rho;
      }
      p.z() = std::clamp(q.z(), -0.5 * s.length, 0.5 * s.length);
      return p;
    }
    case world::ShapeType::kCapsule: {
      const Vec3 c(0, 0, std::clamp(q.z(), -0.5 * s.length, 0.5 * s.length));
      const Vec3 v = q - c;
      const double n = v.norm();
      return n <= s.radius ? q : Vec3(c + v * (s.radius / n));
    }
  }
  return q;
}

double bounding_radius(const world::ShapeSpec& s) {
  switch (s.type) {
    case world::ShapeType::kSphere:
      return s.radius;
    case world::ShapeType::kBox:
      return 0.5 * s.size.norm();
    case world::ShapeType::kCylinder:
      return std::hypot(s.radius, 0.5 * s.length);
    case world::ShapeType::kCapsule:
      return s.radius + 0.5 * s.length;
  }
  return 0.0;
}

bool has_volume(const world::ShapeSpec& s) {
  switch (s.type) {
    case world::ShapeType::kSphere:
      return s.radius > 0.0;
    case world::ShapeType::kBox:
      return (s.size.array() > 0.0).all();
    case world::ShapeType::kCylinder:
      return s.radius > 0.0 && s.length > 0.0;
    case world::ShapeType::kCapsule:
      return s.radius > 0.0;
  }
  return false;
}

}  // namespace periskin::skin
