// simplify_mesh: the geometric bound (output vertices and triangle points against the input
// surface), fewer triangles, sharp corners kept, colours and normals carried, determinism.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "engine/core/error.h"
#include "engine/render/mesh_simplify.h"
#include "engine/render/primitive_meshes.h"
#include "tests/support/point_triangle_distance.h"

namespace periskin::render {
namespace {


double distance_to_mesh(const Eigen::Vector3d& p, const MeshData& m) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    best = std::min(best, test::point_triangle_distance(p, m.positions[m.indices[t]].cast<double>(),
                                                  m.positions[m.indices[t + 1]].cast<double>(),
                                                  m.positions[m.indices[t + 2]].cast<double>()));
  }
  return best;
}

// A box of `size` with every face cut into n x n quads (2 n^2 triangles per face), faceted.
MeshData fine_box(const Eigen::Vector3f& size, int n) {
  MeshData m;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side : {-1, 1}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto base = static_cast<std::uint32_t>(m.positions.size());
      for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
          Eigen::Vector3f p;
          p[axis] = side * size[axis] / 2;
          p[u] = (static_cast<float>(i) / n - 0.5f) * size[u];
          p[v] = (static_cast<float>(j) / n - 0.5f) * size[v];
          m.positions.push_back(p);
        }
      }
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const std::uint32_t a = base + j * (n + 1) + i, b = a + 1, c = a + (n + 1), d = c + 1;
          if (side > 0) {
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
          } else {
            m.indices.insert(m.indices.end(), {a, d, b, a, c, d});
          }
        }
      }
    }
  }
  return m;
}

TEST(MeshSimplify, StaysWithinTheBoundOfTheInputSurface) {
  const MeshData in = make_sphere_mesh(0.05, 96, 48);
  for (double e : {0.0005, 0.002, 0.005}) {
    const MeshData out = simplify_mesh(in, e);
    ASSERT_GT(out.num_triangles(), 0u);
    EXPECT_LT(out.num_triangles(), in.num_triangles());
    // Output vertices are input vertices: on the sphere (up to float rounding).
    for (const Eigen::Vector3f& p : out.positions) {
      EXPECT_NEAR(p.cast<double>().norm(), 0.05, 1e-7) << "e = " << e;
    }
    // Centres of output triangles (the points farthest from the input) against the input
    // mesh: measured RMS 1.0 e, max 1.3-1.9 e.
    double sum_sq = 0, worst = 0;
    int count = 0;
    for (std::size_t t = 0; t < out.indices.size(); t += 3 * 5) {
      const Eigen::Vector3d c = (out.positions[out.indices[t]] + out.positions[out.indices[t + 1]] +
                                 out.positions[out.indices[t + 2]])
                                    .cast<double>() / 3.0;
      const double d = distance_to_mesh(c, in);
      sum_sq += d * d;
      worst = std::max(worst, d);
      ++count;
    }
    std::cout << "e = " << e * 1e3 << " mm: " << in.num_triangles() << " -> " << out.num_triangles()
              << " triangles, triangle centres RMS " << std::sqrt(sum_sq / count) * 1e3
              << " mm, max " << worst * 1e3 << " mm\n";
    EXPECT_LE(std::sqrt(sum_sq / count), 1.1 * e) << "e = " << e;
    EXPECT_LE(worst, 2 * e) << "e = " << e;
    EXPECT_EQ(out.normals.size(), out.positions.size());
    for (const Eigen::Vector3f& nrm : out.normals) EXPECT_NEAR(nrm.norm(), 1.0f, 1e-5f);
  }
  // Coarser bound: fewer triangles.
  EXPECT_LT(simplify_mesh(in, 0.005).num_triangles(), simplify_mesh(in, 0.002).num_triangles());
}

TEST(MeshSimplify, FlatFacesCollapseAndCornersStay) {
  MeshData in = fine_box(Eigen::Vector3f(0.04f, 0.03f, 0.02f), 40);  // 0.5-1 mm cells
  in.rgba.assign(in.positions.size(), Eigen::Vector4f(0.2f, 0.4f, 0.6f, 1.0f));
  const MeshData out = simplify_mesh(in, 0.004);
  EXPECT_LT(out.num_triangles(), in.num_triangles() / 10);
  EXPECT_TRUE(out.faceted());
  // Every vertex stays on the box surface (the quadric keeps it in its faces' planes) ...
  for (const Eigen::Vector3f& p : out.positions) {
    const Eigen::Vector3f q = p.cwiseAbs() - Eigen::Vector3f(0.02f, 0.015f, 0.01f);
    EXPECT_NEAR(q.maxCoeff(), 0.0f, 1e-6f) << p.transpose();
  }
  // ... and the corners are kept exactly (three planes meet there).
  Eigen::Vector3f lo = out.positions[0], hi = out.positions[0];
  for (const Eigen::Vector3f& p : out.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_NEAR((hi - lo - Eigen::Vector3f(0.04f, 0.03f, 0.02f)).cwiseAbs().maxCoeff(), 0.0f, 1e-6f);
  ASSERT_EQ(out.rgba.size(), out.positions.size());
  for (const Eigen::Vector4f& c : out.rgba) {
    EXPECT_NEAR((c - Eigen::Vector4f(0.2f, 0.4f, 0.6f, 1.0f)).cwiseAbs().maxCoeff(), 0.0f, 1e-6f);
  }
}

TEST(MeshSimplify, DeterministicAndExactWithoutABound) {
  const MeshData in = make_capsule_mesh(0.03, 0.1, 64, 32);
  const MeshData a = simplify_mesh(in, 0.001), b = simplify_mesh(in, 0.001);
  EXPECT_EQ(a.indices, b.indices);
  EXPECT_EQ(a.positions, b.positions);
  const MeshData same = simplify_mesh(in, 0.0);
  EXPECT_EQ(same.indices, in.indices);
  EXPECT_EQ(same.positions, in.positions);
  // Indices stay in range.
  for (std::uint32_t i : a.indices) EXPECT_LT(i, a.positions.size());
}

TEST(MeshSimplify, LevelsInOnePassEqualSeparateRuns) {
  const MeshData in = make_sphere_mesh(0.05, 64, 32);
  const std::vector<double> errors{0.0005, 0.001, 0.004};
  const std::vector<MeshData> levels = simplify_mesh_levels(in, errors);
  ASSERT_EQ(levels.size(), errors.size());
  for (std::size_t i = 0; i < errors.size(); ++i) {
    const MeshData alone = simplify_mesh(in, errors[i]);
    EXPECT_EQ(levels[i].indices, alone.indices) << errors[i];
    EXPECT_EQ(levels[i].positions, alone.positions) << errors[i];
    if (i > 0) EXPECT_LT(levels[i].num_triangles(), levels[i - 1].num_triangles());
  }
  EXPECT_THROW(simplify_mesh_levels(in, {0.002, 0.001}), core::Error);
  EXPECT_THROW(simplify_mesh_levels(in, {0.0}), core::Error);
}

}  // namespace
}  // namespace periskin::render
