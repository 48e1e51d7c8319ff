// Triangulated unit spheres: the icosahedron and its midpoint subdivision. Shared by the chapel's
// crania (chapel_scene.cpp) and the tests' spheres, so there is one subdivision to get right.
#pragma once
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace rq::detail {

// Vec: an Eigen 3-vector type; Tri: any 3-int type built from {a, b, c} and indexed [0..2].
template <class Vec, class Tri>
void icosahedron(std::vector<Vec>& v, std::vector<Tri>& f) {
  using S = typename Vec::Scalar;
  const S t = S((1.0 + std::sqrt(5.0)) / 2.0);
  v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
       {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
       {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
       {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
}

// Splits every triangle of a unit-sphere mesh into four, `levels` times; new vertices are the
// edge midpoints pushed onto the sphere (shared by the edge's two triangles, so it stays closed).
template <class Vec, class Tri>
void subdivide_sphere(std::vector<Vec>& v, std::vector<Tri>& f, int levels) {
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const std::pair<int, int> key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = int(v.size()) - 1;
    };
    std::vector<Tri> g;
    for (const Tri& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      g.push_back({tri[0], a, c});
      g.push_back({tri[1], b, a});
      g.push_back({tri[2], c, b});
      g.push_back({a, b, c});
    }
    f = std::move(g);
  }
}

}  // namespace rq::detail
