#include "engine/render/primitive_meshes.h"

#include <algorithm>
#include <cmath>

namespace periskin::render {
namespace {

using V3 = Eigen::Vector3f;

// A surface of revolution about z: rings of (rho, z, n_rho, n_z) from bottom to top, each
// with `slices` + 1 vertices (the seam repeated).
struct Ring {
  double rho, z, n_rho, n_z;
};

void add_revolution(MeshData& m, const std::vector<Ring>& rings, int slices) {
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (const Ring& r : rings) {
    for (int s = 0; s <= slices; ++s) {
      const double phi = 2.0 * M_PI * (s % slices) / slices;
      const double c = std::cos(phi), sn = std::sin(phi);
      m.positions.emplace_back(static_cast<float>(r.rho * c), static_cast<float>(r.rho * sn),
                               static_cast<float>(r.z));
      m.normals.push_back(V3(static_cast<float>(r.n_rho * c), static_cast<float>(r.n_rho * sn),
                             static_cast<float>(r.n_z))
                              .normalized());
    }
  }
  const auto row = static_cast<std::uint32_t>(slices + 1);
  for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
    for (int s = 0; s < slices; ++s) {
      const std::uint32_t a = base + static_cast<std::uint32_t>(i) * row + s;
      const std::uint32_t b = a + 1, c = a + row, d = a + row + 1;
      // Skip the degenerate half of quads at a pole (rho = 0 on one ring).
      if (rings[i].rho > 0) m.indices.insert(m.indices.end(), {a, b, d});
      if (rings[i + 1].rho > 0) m.indices.insert(m.indices.end(), {a, d, c});
    }
  }
}

void add_disc(MeshData& m, double radius, double z, bool up, int slices) {
  const auto centre = static_cast<std::uint32_t>(m.positions.size());
  const V3 n(0, 0, up ? 1.0f : -1.0f);
  m.positions.emplace_back(0.0f, 0.0f, static_cast<float>(z));
  m.normals.push_back(n);
  for (int s = 0; s < slices; ++s) {
    const double phi = 2.0 * M_PI * s / slices;
    m.positions.emplace_back(static_cast<float>(radius * std::cos(phi)),
                             static_cast<float>(radius * std::sin(phi)), static_cast<float>(z));
    m.normals.push_back(n);
  }
  for (int s = 0; s < slices; ++s) {
    const std::uint32_t a = centre + 1 + s;
    const std::uint32_t b = centre + 1 + (s + 1) % slices;
    if (up) {
      m.indices.insert(m.indices.end(), {centre, a, b});
    } else {
      m.indices.insert(m.indices.end(), {centre, b, a});
    }
  }
}

}  // namespace

MeshData make_sphere_mesh(double radius, int slices, int stacks) {
  slices = std::max(slices, 3);
  stacks = std::max(stacks, 2);
  std::vector<Ring> rings;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = M_PI * (1.0 - static_cast<double>(i) / stacks);  // from -z to +z
    const double nr = std::sin(theta), nz = std::cos(theta);
    rings.push_back({i == 0 || i == stacks ? 0.0 : radius * nr, radius * nz, nr, nz});
  }
  MeshData m;
  add_revolution(m, rings, slices);
  return m;
}

MeshData make_box_mesh(const Eigen::Vector3d& size) {
  MeshData m;
  const V3 h = (0.5 * size).cast<float>();
  for (int axis = 0; axis < 3; ++axis) {
    for (const float sign : {-1.0f, 1.0f}) {
      V3 n = V3::Zero();
      n[axis] = sign;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto base = static_cast<std::uint32_t>(m.positions.size());
      const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        V3 p;
        p[axis] = sign * h[axis];
        p[u] = c[0] * h[u];
        p[v] = c[1] * h[v];
        m.positions.push_back(p);
        m.normals.push_back(n);
      }
      // (u, v, n) is right-handed, so corners in (u, v) order are CCW seen from +n.
      if (sign > 0) {
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      } else {
        m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
      }
    }
  }
  return m;
}

MeshData make_cylinder_mesh(double radius, double length, int slices) {
  slices = std::max(slices, 3);
  MeshData m;
  add_revolution(m, {{radius, -0.5 * length, 1, 0}, {radius, 0.5 * length, 1, 0}}, slices);
  add_disc(m, radius, -0.5 * length, false, slices);
  add_disc(m, radius, 0.5 * length, true, slices);
  return m;
}

MeshData make_capsule_mesh(double radius, double length, int slices, int stacks) {
  slices = std::max(slices, 3);
  stacks = std::max(stacks, 2);
  const int half = std::max(1, stacks / 2);
  std::vector<Ring> rings;
  for (int i = 0; i <= half; ++i) {  // bottom cap, from the pole up to the equator
    const double theta = M_PI * (1.0 - 0.5 * i / half);
    const double nr = std::sin(theta), nz = std::cos(theta);
    rings.push_back({i == 0 ? 0.0 : radius * nr, -0.5 * length + radius * nz, nr, nz});
  }
  for (int i = 0; i <= half; ++i) {  // top cap, from the equator to the pole
    const double theta = 0.5 * M_PI * (1.0 - static_cast<double>(i) / half);
    const double nr = std::sin(theta), nz = std::cos(theta);
    rings.push_back({i == half ? 0.0 : radius * nr, 0.5 * length + radius * nz, nr, nz});
  }
  MeshData m;
  add_revolution(m, rings, slices);
  return m;
}

}  // namespace periskin::render
