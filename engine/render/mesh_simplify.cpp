#include "engine/render/mesh_simplify.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <queue>
#include <unordered_map>

#include "engine/core/error.h"

namespace periskin::render {
namespace {

// Sum of squared distances to `planes` planes: Q(p) = p^T A p + 2 b.p + c.
struct Quadric {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double c = 0;
  double planes = 0;

  void add_plane(const Eigen::Vector3d& n, double d) {  // unit n, plane n.p + d = 0
    planes += 1;
    A += n * n.transpose();
    b += d * n;
    c += d * d;
  }
  Quadric& operator+=(const Quadric& o) {
    A += o.A;
    b += o.b;
    c += o.c;
    planes += o.planes;
    return *this;
  }
  /// Mean squared distance from p to the planes.
  double mean_squared(const Eigen::Vector3d& p) const {
    return std::max(0.0, p.dot(A * p) + 2 * b.dot(p) + c) / std::max(1.0, planes);
  }
};

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

struct Candidate {
  double cost;
  std::uint32_t from, to;          // collapse `from` into `to`
  std::uint32_t from_stamp, to_stamp;
  bool operator>(const Candidate& o) const {
    if (cost != o.cost) return cost > o.cost;
    if (from != o.from) return from > o.from;
    return to > o.to;
  }
};

class Simplifier {
 public:
  explicit Simplifier(const MeshData& in)
      : in_(in), smooth_(in.normals.size() == in.positions.size()),
        coloured_(in.rgba.size() == in.positions.size()) {
    weld(in);
    build_quadrics();
    for (std::uint32_t t = 0; t < tris_.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = tris_[t][k], b = tris_[t][(k + 1) % 3];
        if (a < b || border_.count(edge_key(a, b))) push(a, b);
      }
    }
  }

  // One snapshot per limit (ascending): collapses continue from one level to the next.
  std::vector<MeshData> run(const std::vector<double>& max_errors_m) {
    std::vector<MeshData> levels;
    for (double e : max_errors_m) {
      const double limit = e * e;
      while (!heap_.empty() && heap_.top().cost <= limit) {
        const Candidate c = heap_.top();
        heap_.pop();
        if (!alive_v_[c.from] || !alive_v_[c.to] || stamp_[c.from] != c.from_stamp ||
            stamp_[c.to] != c.to_stamp) {
          continue;
        }
        collapse(c.from, c.to);
      }
      levels.push_back(output());
    }
    return levels;
  }

 private:
  void weld(const MeshData& in) {
    struct Key {
      std::uint32_t bits[11];
      bool operator==(const Key& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
    };
    struct KeyHash {
      std::size_t operator()(const Key& k) const {
        std::uint64_t h = 1469598103934665603ull;
        for (std::uint32_t v : k.bits) h = (h ^ v) * 1099511628211ull;
        return static_cast<std::size_t>(h);
      }
    };
    std::unordered_map<Key, std::uint32_t, KeyHash> index;
    std::vector<std::uint32_t> welded(in.positions.size());
    for (std::size_t i = 0; i < in.positions.size(); ++i) {
      Key k{};
      std::memcpy(k.bits, in.positions[i].data(), 12);
      if (smooth_) std::memcpy(k.bits + 3, in.normals[i].data(), 12);
      if (coloured_) std::memcpy(k.bits + 6, in.rgba[i].data(), 16);
      auto [it, added] = index.emplace(k, static_cast<std::uint32_t>(p_.size()));
      if (added) {
        p_.push_back(in.positions[i].cast<double>());
        src_.push_back(static_cast<std::uint32_t>(i));
      }
      welded[i] = it->second;
    }
    const std::size_t n = in.positions.size();
    for (std::size_t t = 0; t + 2 < in.indices.size(); t += 3) {
      const std::uint32_t* v = &in.indices[t];
      if (v[0] >= n || v[1] >= n || v[2] >= n) continue;
      const std::array<std::uint32_t, 3> w{welded[v[0]], welded[v[1]], welded[v[2]]};
      if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
      if (!(normal(w).squaredNorm() > 0)) continue;
      tris_.push_back(w);
    }
    alive_v_.assign(p_.size(), true);
    alive_t_.assign(tris_.size(), true);
    stamp_.assign(p_.size(), 0);
    vt_.assign(p_.size(), {});
    for (std::uint32_t t = 0; t < tris_.size(); ++t) {
      for (std::uint32_t v : tris_[t]) vt_[v].push_back(t);
    }
  }

  Eigen::Vector3d normal(const std::array<std::uint32_t, 3>& t) const {
    return (p_[t[1]] - p_[t[0]]).cross(p_[t[2]] - p_[t[0]]);
  }

  void build_quadrics() {
    q_.assign(p_.size(), Quadric{});
    std::unordered_map<std::uint64_t, int> uses;
    for (const auto& t : tris_) {
      for (int k = 0; k < 3; ++k) ++uses[edge_key(t[k], t[(k + 1) % 3])];
    }
    for (const auto& t : tris_) {
      const Eigen::Vector3d n = normal(t).normalized();
      for (std::uint32_t v : t) q_[v].add_plane(n, -n.dot(p_[t[0]]));
      // Border edges: a plane through the edge, perpendicular to the triangle.
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        if (uses[edge_key(a, b)] != 1) continue;
        border_[edge_key(a, b)] = true;
        const Eigen::Vector3d m = (p_[b] - p_[a]).cross(n);
        if (!(m.squaredNorm() > 0)) continue;
        const Eigen::Vector3d mn = m.normalized();
        q_[a].add_plane(mn, -mn.dot(p_[a]));
        q_[b].add_plane(mn, -mn.dot(p_[a]));
      }
    }
  }

  bool same_attributes(std::uint32_t a, std::uint32_t b) const {
    return !coloured_ || in_.rgba[src_[a]] == in_.rgba[src_[b]];
  }

  void push(std::uint32_t a, std::uint32_t b) {
    if (!same_attributes(a, b)) return;
    Quadric q = q_[a];
    q += q_[b];
    const double to_a = q.mean_squared(p_[a]), to_b = q.mean_squared(p_[b]);
    if (to_a <= to_b) {
      heap_.push({to_a, b, a, stamp_[b], stamp_[a]});
    } else {
      heap_.push({to_b, a, b, stamp_[a], stamp_[b]});
    }
  }

  template <class F>
  void for_each_triangle(std::uint32_t v, F f) const {
    for (std::uint32_t t : vt_[v]) {
      if (alive_t_[t]) f(t);
    }
  }

  std::vector<std::uint32_t> neighbours(std::uint32_t v) const {
    std::vector<std::uint32_t> out;
    for_each_triangle(v, [&](std::uint32_t t) {
      for (std::uint32_t w : tris_[t]) {
        if (w != v) out.push_back(w);
      }
    });
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  static bool contains(const std::array<std::uint32_t, 3>& t, std::uint32_t v) {
    return t[0] == v || t[1] == v || t[2] == v;
  }

  // Collapses u into v when that keeps the surface manifold, unflipped and undegenerate.
  void collapse(std::uint32_t u, std::uint32_t v) {
    // Link condition: the common neighbours of u and v are exactly the third corners of the
    // triangles on the edge.
    int shared = 0;
    for_each_triangle(u, [&](std::uint32_t t) { shared += contains(tris_[t], v); });
    if (shared == 0) return;
    const std::vector<std::uint32_t> nu = neighbours(u), nv = neighbours(v);
    std::vector<std::uint32_t> common;
    std::set_intersection(nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
    if (static_cast<int>(common.size()) != shared) return;
    bool ok = true;
    for_each_triangle(u, [&](std::uint32_t t) {
      if (!ok || contains(tris_[t], v)) return;
      std::array<std::uint32_t, 3> moved = tris_[t];
      for (std::uint32_t& w : moved) {
        if (w == u) w = v;
      }
      const Eigen::Vector3d n0 = normal(tris_[t]), n1 = normal(moved);
      const double l0 = n0.norm(), l1 = n1.norm();
      if (!(l1 > 1e-6 * l0) || n0.dot(n1) < 0.2 * l0 * l1) ok = false;
    });
    if (!ok) return;
    for_each_triangle(u, [&](std::uint32_t t) {
      if (contains(tris_[t], v)) {
        alive_t_[t] = false;
        return;
      }
      for (std::uint32_t& w : tris_[t]) {
        if (w == u) w = v;
      }
      vt_[v].push_back(t);
    });
    alive_v_[u] = false;
    vt_[u].clear();
    q_[v] += q_[u];
    ++stamp_[v];
    // Keep v's triangle list short: drop dead entries.
    auto& list = vt_[v];
    list.erase(std::remove_if(list.begin(), list.end(), [&](std::uint32_t t) { return !alive_t_[t]; }),
               list.end());
    // Only v's quadric changed: its edges get new costs (older entries are stale by the
    // stamp); other edges keep theirs, and every collapse re-checks its geometry.
    for (std::uint32_t w : neighbours(v)) push(v, w);
  }

  MeshData output() const {
    std::vector<std::uint32_t> remap(p_.size(), UINT32_MAX);
    for (std::uint32_t t = 0; t < tris_.size(); ++t) {
      if (!alive_t_[t]) continue;
      for (std::uint32_t v : tris_[t]) remap[v] = 0;
    }
    MeshData out;
    std::uint32_t next = 0;
    for (std::uint32_t v = 0; v < p_.size(); ++v) {
      if (remap[v] == UINT32_MAX) continue;
      remap[v] = next++;
      out.positions.push_back(p_[v].cast<float>());
      if (smooth_) out.normals.push_back(in_.normals[src_[v]]);
      if (coloured_) out.rgba.push_back(in_.rgba[src_[v]]);
    }
    for (std::uint32_t t = 0; t < tris_.size(); ++t) {
      if (!alive_t_[t]) continue;
      for (std::uint32_t v : tris_[t]) out.indices.push_back(remap[v]);
    }
    return out;
  }

 private:
  const MeshData& in_;
  bool smooth_, coloured_;
  std::vector<Eigen::Vector3d> p_;            // welded vertices
  std::vector<std::uint32_t> src_;            // an input vertex of each (attributes)
  std::vector<std::array<std::uint32_t, 3>> tris_;
  std::vector<bool> alive_v_, alive_t_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::vector<std::uint32_t>> vt_;  // vertex -> triangles (may hold dead ones)
  std::vector<Quadric> q_;
  std::unordered_map<std::uint64_t, bool> border_;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> heap_;
};

}  // namespace

MeshData simplify_mesh(const MeshData& mesh, double max_error_m) {
  if (!(max_error_m > 0) || mesh.indices.empty()) return mesh;
  return Simplifier(mesh).run({max_error_m}).front();
}

std::vector<MeshData> simplify_mesh_levels(const MeshData& mesh,
                                           const std::vector<double>& max_errors_m) {
  for (std::size_t i = 0; i < max_errors_m.size(); ++i) {
    if (!(max_errors_m[i] > 0) || (i > 0 && !(max_errors_m[i] > max_errors_m[i - 1]))) {
      throw core::Error("simplify_mesh_levels: expected ascending errors > 0");
    }
  }
  if (mesh.indices.empty()) return std::vector<MeshData>(max_errors_m.size(), mesh);
  return Simplifier(mesh).run(max_errors_m);
}

}  // namespace periskin::render
