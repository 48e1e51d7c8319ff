// Small helpers shared by the native tests (one place, so a fix reaches every test).
#pragma once
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "reliquary/types.h"

namespace rq::test {

// The message of the E that f throws, or "no error": tests compare messages to the letter.
template <class E = std::invalid_argument>
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "no error";
}

// Faces of an n x n cell grid whose (n + 1)^2 vertices are numbered row by row (j * (n + 1) + i),
// two triangles a cell, counter-clockwise seen from +z.
inline RowMatX3i grid_faces(int n) {
  RowMatX3i F(2 * n * n, 3);
  for (int j = 0, t = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      F.row(t++) << a, a + 1, a + n + 2;
      F.row(t++) << a, a + n + 2, a + n + 1;
    }
  return F;
}

// n oriented points spread uniformly by area over a torus (major radius R, minor r; rejection
// sampling, seeded): positions P and outward unit normals N.
struct OrientedPoints {
  RowMatX3f P, N;
};
inline OrientedPoints torus_points(int n, unsigned seed, double R = 1.0, double r = 0.35) {
  const double pi = 3.14159265358979323846;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OrientedPoints c{RowMatX3f(n, 3), RowMatX3f(n, 3)};
  int i = 0;
  while (i < n) {
    const double a = 2 * pi * u(rng), b = 2 * pi * u(rng);
    if (u(rng) > (R + r * std::cos(b)) / (R + r)) continue;  // rejection: the area element
    const Eigen::Vector3d nn(std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b));
    const Eigen::Vector3d p(std::cos(a) * R, std::sin(a) * R, 0.0);
    c.P.row(i) = (p + r * nn).cast<float>().transpose();
    c.N.row(i) = nn.cast<float>().transpose();
    ++i;
  }
  return c;
}

// An N by 3 matrix (RowMatX3f, RowMatX3i) of N Eigen 3-vectors.
template <class M, class Vec>
M stack_rows(const std::vector<Vec>& rows) {
  M m(static_cast<Eigen::Index>(rows.size()), 3);
  for (size_t i = 0; i < rows.size(); ++i) m.row(Eigen::Index(i)) = rows[i].transpose().template cast<typename M::Scalar>();
  return m;
}

}  // namespace rq::test
