// Procedural charnel chapel (see tls_simulator.h): architecture, shelves of crania, bone stacks.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <tuple>

#include "reliquary/tls_simulator.h"

#include "detail/sphere_mesh.h"

namespace rq {

const char* chapel_part_name(int part) {
  static const char* names[kChapelPartCount] = {
      "roof",         "entrance",     "ground",       "wall-shelf-1", "wall-shelf-2",
      "wall-shelf-3", "wall-shelf-4", "wall-shelf-5", "box-1",        "box-2"};
  return part >= 0 && part < kChapelPartCount ? names[part] : "unknown";
}

const char* material_name(int material) {
  static const char* names[kMaterialCount] = {"stone", "plaster", "floor", "wood", "bone", "entrance-stone"};
  return material >= 0 && material < kMaterialCount ? names[material] : "unknown";
}

namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
enum Part { ROOF, ENTRANCE, GROUND, WS1, WS2, WS3, WS4, WS5, BOX1, BOX2 };
enum Material { STONE, PLASTER, FLOOR, WOOD, BONE, ENTRANCE_STONE };

uint64_t splitmix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Smooth value noise in [0, 1] (trilinear over a hashed integer lattice).
double value_noise(const Vec3& p, uint64_t salt) {
  const Eigen::Vector3d f = p.array().floor();
  const Eigen::Vector3d t = p - f;
  const Eigen::Vector3d s = t.array() * t.array() * (3.0 - 2.0 * t.array());
  auto h = [&](int dx, int dy, int dz) {
    const uint64_t k = splitmix(salt ^ splitmix(uint64_t(int64_t(f.x()) + dx) * 73856093ull ^
                                                uint64_t(int64_t(f.y()) + dy) * 19349663ull ^
                                                uint64_t(int64_t(f.z()) + dz) * 83492791ull));
    return double(k >> 11) / double(1ull << 53);
  };
  double c[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) c[i][j][k] = h(i, j, k);
  auto lerp = [](double a, double b, double u) { return a + (b - a) * u; };
  return lerp(lerp(lerp(c[0][0][0], c[1][0][0], s.x()), lerp(c[0][1][0], c[1][1][0], s.x()), s.y()),
              lerp(lerp(c[0][0][1], c[1][0][1], s.x()), lerp(c[0][1][1], c[1][1][1], s.x()), s.y()), s.z());
}

double fbm(const Vec3& p, uint64_t salt) {
  return 0.55 * value_noise(p, salt) + 0.3 * value_noise(2.03 * p, salt + 1) + 0.15 * value_noise(4.1 * p, salt + 2);
}

// Procedural colour per material: texture variation so colour transfer can be checked.
Eigen::Vector3d material_color(int material, const Vec3& p, const Eigen::Vector3d& tint, uint64_t seed) {
  const double n = fbm(p * 3.0, seed + 17 * material);
  Eigen::Vector3d base;
  double shade = 0.8 + 0.4 * n;
  switch (material) {
    case STONE: {
      base = {168, 152, 128};
      // Coursed ashlar: blocks 0.45 x 0.28 m, mortar joints lighter and greyer.
      const double u = p.x() + p.y();  // in-plane coordinate on walls of constant x or y
      const double row = std::floor(p.z() / 0.28);
      const double off = std::fmod(row, 2.0) * 0.225;
      const double fu = std::fmod(u + off + 100.0, 0.45), fv = std::fmod(p.z() + 100.0, 0.28);
      if (fu < 0.03 || fv < 0.03) base = {196, 190, 178};
      shade *= 0.9 + 0.2 * value_noise(Vec3(std::floor((u + off) / 0.45), row, 0.5), seed + 99);
      break;
    }
    case PLASTER: base = {214, 206, 188}; shade = 0.88 + 0.2 * n; break;
    case FLOOR: {
      base = {122, 108, 92};
      const double fx = std::fmod(p.x() + 100.0, 0.6), fy = std::fmod(p.y() + 100.0, 0.6);
      if (fx < 0.025 || fy < 0.025) base = {78, 70, 62};
      shade *= 0.85 + 0.3 * value_noise(Vec3(std::floor(p.x() / 0.6), std::floor(p.y() / 0.6), 0.5), seed + 7);
      break;
    }
    case WOOD: {
      base = {112, 78, 48};
      shade = 0.8 + 0.4 * value_noise(Vec3(p.x() * 1.5, p.y() * 40.0, p.z() * 40.0), seed + 5);
      break;
    }
    case BONE: base = {206, 188, 152}; shade = 0.85 + 0.25 * n; break;
    default: base = {150, 146, 140}; break;
  }
  Eigen::Vector3d c = (base.array() * tint.array() * shade).matrix();
  return c.cwiseMax(0.0).cwiseMin(255.0);
}

struct Builder {
  Builder(const ChapelParameters& p, uint64_t s) : P(p), seed(s) {}
  const ChapelParameters& P;
  uint64_t seed;
  std::vector<Eigen::Vector3f> V;
  std::vector<Eigen::Matrix<uint8_t, 3, 1>> C;
  std::vector<int32_t> vpart;
  std::vector<Eigen::Vector3i> F;
  std::vector<int32_t> fpart, fmat;

  int add_vertex(const Vec3& p, int part, int material, const Eigen::Vector3d& tint) {
    V.push_back(p.cast<float>());
    const Eigen::Vector3d c = material_color(material, p, tint, seed);
    C.push_back(c.array().round().cast<uint8_t>().matrix());
    vpart.push_back(part);
    return int(V.size()) - 1;
  }
  void add_face(int a, int b, int c, int part, int material) {
    F.emplace_back(a, b, c);
    fpart.push_back(part);
    fmat.push_back(material);
  }

  // The mesh built so far as a LabelledMesh.
  LabelledMesh mesh() const {
    LabelledMesh m;
    const Eigen::Index nv = Eigen::Index(V.size()), nf = Eigen::Index(F.size());
    m.vertices.resize(nv, 3);
    m.colors.resize(nv, 3);
    m.vertex_part.resize(nv);
    for (Eigen::Index i = 0; i < nv; ++i) {
      m.vertices.row(i) = V[i].transpose();
      m.colors.row(i) = C[i].transpose();
      m.vertex_part[i] = vpart[i];
    }
    m.faces.resize(nf, 3);
    m.face_part.resize(nf);
    m.face_material.resize(nf);
    for (Eigen::Index i = 0; i < nf; ++i) {
      m.faces.row(i) = F[i].transpose();
      m.face_part[i] = fpart[i];
      m.face_material[i] = fmat[i];
    }
    return m;
  }

  // A parametric patch p(u, v), u, v in [0, 1], nu x nv quads.
  void patch(const std::function<Vec3(double, double)>& p, int nu, int nv, int part, int material,
             bool flip = false, const Eigen::Vector3d& tint = Eigen::Vector3d::Ones()) {
    nu = std::max(1, nu), nv = std::max(1, nv);
    const int base = int(V.size());
    for (int j = 0; j <= nv; ++j)
      for (int i = 0; i <= nu; ++i) add_vertex(p(double(i) / nu, double(j) / nv), part, material, tint);
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const int a = base + j * (nu + 1) + i, b = a + 1, c = a + nu + 1, d = c + 1;
        if (flip) {
          add_face(a, c, b, part, material);
          add_face(b, c, d, part, material);
        } else {
          add_face(a, b, c, part, material);
          add_face(b, d, c, part, material);
        }
      }
  }
  int cells(double length) const { return std::max(1, int(std::ceil(length / P.grid - 1e-9))); }

  // A rectangle: corner o, edges eu, ev (normal eu x ev).
  void rect(const Vec3& o, const Vec3& eu, const Vec3& ev, int part, int material) {
    patch([&](double u, double v) { return Vec3(o + u * eu + v * ev); }, cells(eu.norm()), cells(ev.norm()),
          part, material);
  }
  // Axis-aligned closed box, outward normals.
  void box(const Vec3& lo, const Vec3& hi, int part, int material) {
    const Vec3 d = hi - lo;
    const Vec3 X(d.x(), 0, 0), Y(0, d.y(), 0), Z(0, 0, d.z());
    rect(lo, Y, X, part, material);                       // bottom (-z)
    rect(lo + Z, X, Y, part, material);                   // top (+z)
    rect(lo, X, Z, part, material);                       // -y
    rect(lo + Y, Z, X, part, material);                   // +y
    rect(lo, Z, Y, part, material);                       // -x
    rect(lo + X, Y, Z, part, material);                   // +x
  }

  // Closed surface of revolution about the local z axis: profile (z_i, r_i) from pole to pole.
  void lathe(const std::vector<std::pair<double, double>>& profile, int around, const Eigen::Matrix3d& R,
             const Vec3& t, int part, int material, const Eigen::Vector3d& tint) {
    const int rings = int(profile.size());
    const int south = add_vertex(R * Vec3(0, 0, profile.front().first) + t, part, material, tint);
    const int first = int(V.size());
    for (int k = 1; k < rings - 1; ++k)
      for (int a = 0; a < around; ++a) {
        const double phi = 2 * kPi * a / around;
        const double r = profile[k].second;
        add_vertex(R * Vec3(r * std::cos(phi), r * std::sin(phi), profile[k].first) + t, part, material, tint);
      }
    const int north = add_vertex(R * Vec3(0, 0, profile.back().first) + t, part, material, tint);
    auto at = [&](int ring, int a) { return first + (ring - 1) * around + (a % around); };
    for (int a = 0; a < around; ++a) add_face(south, at(1, a + 1), at(1, a), part, material);
    for (int k = 1; k < rings - 2; ++k)
      for (int a = 0; a < around; ++a) {
        add_face(at(k, a), at(k, a + 1), at(k + 1, a), part, material);
        add_face(at(k, a + 1), at(k + 1, a + 1), at(k + 1, a), part, material);
      }
    for (int a = 0; a < around; ++a) add_face(north, at(rings - 2, a), at(rings - 2, a + 1), part, material);
  }
};

// Unit icosphere (vertices, faces) at a subdivision level.
void icosphere(int level, std::vector<Vec3>& v, std::vector<Eigen::Vector3i>& f) {
  detail::icosahedron(v, f);
  detail::subdivide_sphere(v, f, level);
}

Eigen::Matrix3d rotation(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

// A cranium: an elongated, bumpy closed blob with a flattened base. `size` = length (x).
void add_cranium(Builder& b, std::mt19937_64& rng, const Vec3& centre, double size, const Eigen::Matrix3d& R,
                 int part) {
  static thread_local std::vector<Vec3> sv;
  static thread_local std::vector<Eigen::Vector3i> sf;
  static thread_local int level = -1;
  if (level != b.P.cranium_subdivisions) {
    level = std::clamp(b.P.cranium_subdivisions, 0, 4);
    icosphere(level, sv, sf);
  }
  std::uniform_real_distribution<double> u(-1, 1);
  Vec3 bumps[5];
  double amp[5];
  for (int k = 0; k < 5; ++k) {
    bumps[k] = Vec3(u(rng), u(rng), u(rng)).normalized();
    amp[k] = 0.12 * u(rng);
  }
  const Vec3 scale(0.5 * size, 0.375 * size * (1 + 0.08 * u(rng)), 0.375 * size * (1 + 0.08 * u(rng)));
  const double bright = 0.1 * u(rng), age = 0.06 * u(rng);  // lighter/darker, whiter/yellower
  const Eigen::Vector3d tint(1 + bright, 1 + bright - 0.3 * age, 1 + bright - age);
  const int base = int(b.V.size());
  for (const Vec3& d : sv) {
    double r = 1.0;
    for (int k = 0; k < 5; ++k) r += amp[k] * std::exp(-(d - bumps[k]).squaredNorm() / 0.5);
    Vec3 q = r * d;
    q.z() = std::max(q.z(), -0.7);         // flattened base
    if (q.x() > 0.3) q.z() -= 0.25 * (q.x() - 0.3);  // sloping face
    b.add_vertex(centre + R * q.cwiseProduct(scale), part, BONE, tint);
  }
  for (auto& t : sf) b.add_face(base + t[0], base + t[1], base + t[2], part, BONE);
}

// A long bone: a shaft with bulging ends (surface of revolution), axis along local z.
void add_long_bone(Builder& b, std::mt19937_64& rng, const Vec3& centre, const Vec3& axis, double length,
                   double radius, int part) {
  std::uniform_real_distribution<double> u(-1, 1);
  const double h = 0.5 * length, e = 1.6 * radius;
  std::vector<std::pair<double, double>> prof;
  prof.push_back({-h, 0});
  prof.push_back({-h + 0.35 * e, 0.75 * e});
  prof.push_back({-h + e, e});
  prof.push_back({-h + 2.2 * e, radius});
  prof.push_back({h - 2.2 * e, radius});
  prof.push_back({h - e, e});
  prof.push_back({h - 0.35 * e, 0.75 * e});
  prof.push_back({h, 0});
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis).toRotationMatrix();
  const double bright = 0.1 * u(rng), age = 0.06 * u(rng);
  const Eigen::Vector3d tint(1 + bright, 1 + bright - 0.3 * age, 1 + bright - age);
  b.lathe(prof, 8, R, centre, part, BONE, tint);
}

// A run of shelves with crania along a long wall at y (the room on the side of W / 2), x in [x0, x1]:
// uprights, boards at P.shelf_levels, crania in up to three rows on each board (and the floor).
void add_shelf_run(Builder& b, std::mt19937_64& rng, double x0, double x1, double wall_y, int part) {
  const ChapelParameters& P = b.P;
  std::uniform_real_distribution<double> u01(0, 1), u(-1, 1);
  if (x1 - x0 < 0.3) return;
  std::vector<double> levels = P.shelf_levels;
  std::sort(levels.begin(), levels.end());
  const double in = wall_y > 0 ? -1.0 : 1.0;  // into the room
  const double y0 = wall_y, y1 = wall_y + in * P.shelf_depth;
  const double ylo = std::min(y0, y1), yhi = std::max(y0, y1);
  const double top = levels.empty() ? 0.0 : levels.back() + 0.25;
  if (!levels.empty()) {  // uprights: at both ends and every shelf_bay or less
    const int bays = std::max(1, int(std::ceil((x1 - x0) / std::max(0.2, P.shelf_bay) - 1e-9)));
    for (int k = 0; k <= bays; ++k) {
      const double xc = std::clamp(x0 + (x1 - x0) * k / bays, x0 + 0.02, x1 - 0.02);
      b.box(Vec3(xc - 0.015, ylo, 0), Vec3(xc + 0.015, yhi, top), part, WOOD);
    }
  }
  std::vector<double> surfaces;
  if (P.crania_on_floor) surfaces.push_back(0.0);
  for (double z : levels) {
    b.box(Vec3(x0 + 0.035, ylo, z - P.shelf_thickness), Vec3(x1 - 0.035, yhi, z), part, WOOD);
    surfaces.push_back(z);
  }
  for (double z : surfaces) {
    for (double x = x0 + 0.05 + 0.5 * P.cranium_spacing; x < x1 - 0.05 - 0.4 * P.cranium_spacing;
         x += P.cranium_spacing * (0.9 + 0.2 * u01(rng))) {
      for (int row = 0; row < 3; ++row) {  // front, back, and stacked on the front one
        if (row == 1 && u01(rng) >= P.back_row_probability) continue;
        if (row == 2 && u01(rng) >= P.second_tier_probability) continue;
        const double size = P.cranium_length * (1 + P.cranium_jitter * u(rng));
        const double depth = row == 1 ? 0.27 : 0.62;
        const double lift = row == 2 ? 0.3 * P.cranium_length * 1.0 + 0.33 * size : 0.33 * size;
        const Vec3 c(x + 0.02 * u(rng), wall_y + in * P.shelf_depth * (depth + 0.05 * u(rng)),
                     z + lift + (row == 2 ? 0.33 * size : 0));
        // Faces look into the room, give or take.
        const double facing = (in > 0 ? kPi / 2 : -kPi / 2) + 0.6 * u(rng);
        add_cranium(b, rng, c, size, rotation(facing, 0.2 * u(rng), 0.15 * u(rng)), part);
      }
    }
  }
}

// A stack of bones filling the box [lo, hi]: long bones lying roughly level around a solid core
// (P.box_core_inset), crania among them (P.bones_per_box, P.crania_per_box).
void add_bone_stack(Builder& b, std::mt19937_64& rng, const Vec3& lo, const Vec3& hi, int part) {
  const ChapelParameters& P = b.P;
  std::uniform_real_distribution<double> u01(0, 1), u(-1, 1);
  const Vec3 size = hi - lo;
  if (P.box_core_inset > 0 && 2 * P.box_core_inset < std::min(size.x(), size.y()) && P.box_core_inset < size.z())
    b.box(lo + Vec3(P.box_core_inset, P.box_core_inset, 0), hi - Vec3::Constant(P.box_core_inset), part, BONE);
  for (int i = 0; i < P.bones_per_box; ++i) {
    const double len = P.bone_length_min + (P.bone_length_max - P.bone_length_min) * u01(rng);
    const double rad = P.bone_radius_min + (P.bone_radius_max - P.bone_radius_min) * u01(rng);
    const double az = 2 * kPi * u01(rng), el = 0.45 * u(rng);
    const Vec3 axis(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const Vec3 half = (0.5 * len * axis.cwiseAbs()).array() + 1.6 * rad;
    // Centres in the shell around the core (bones deep inside would never be seen).
    const Vec3 core_lo = lo + Vec3(P.box_core_inset, P.box_core_inset, 0), core_hi = hi - Vec3::Constant(P.box_core_inset);
    Vec3 c;
    for (int attempt = 0; attempt < 30; ++attempt) {
      for (int a = 0; a < 3; ++a) {
        const double l = lo[a] + half[a], h = hi[a] - half[a];
        c[a] = l < h ? l + (h - l) * u01(rng) : 0.5 * (lo[a] + hi[a]);
      }
      double depth = 1e9;  // how far inside the core
      for (int a = 0; a < 3; ++a) depth = std::min({depth, c[a] - core_lo[a] + (a == 2 ? 1e9 : 0.0), core_hi[a] - c[a]});
      if (P.box_core_inset <= 0 || depth < 0.02) break;
    }
    add_long_bone(b, rng, c, axis, len, rad, part);
  }
  for (int i = 0; i < P.crania_per_box; ++i) {
    const double s = P.cranium_length * (1 + P.cranium_jitter * u(rng));
    Vec3 c;
    for (int a = 0; a < 3; ++a) c[a] = lo[a] + 0.6 * s + (size[a] - 1.2 * s) * u01(rng);
    if (i % 3 == 0) c.z() = hi.z() - 0.3 * s;  // some on top of the heap
    add_cranium(b, rng, c, s, rotation(2 * kPi * u01(rng), u(rng), u(rng)), part);
  }
}

void validate(const ChapelParameters& P) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("chapel: ") + name + " must be a positive number, got " + std::to_string(v));
  };
  const std::pair<double, const char*> sizes[] = {
      {P.length, "length"}, {P.width, "width"}, {P.wall_height, "wall_height"}, {P.vault_rise, "vault_rise"},
      {P.grid, "grid"}, {P.shelf_depth, "shelf_depth"}, {P.shelf_thickness, "shelf_thickness"},
      {P.cranium_length, "cranium_length"}, {P.cranium_spacing, "cranium_spacing"}, {P.door_width, "door_width"},
      {P.door_height, "door_height"}, {P.wall_thickness, "wall_thickness"}};
  for (const auto& [v, name] : sizes) positive(v, name);
  for (double s : P.box_size) positive(s, "box_size");
  if (P.grid > 1.0 || P.length / P.grid > 5000 || P.width / P.grid > 5000)
    throw std::invalid_argument("chapel: grid must be in (0, 1] m and give at most 5000 cells per wall");
  if (P.vault_rise > P.width / 2)
    throw std::invalid_argument("chapel: vault_rise must be at most width / 2 (a semicircular vault)");
  if (P.door_x < 0 || P.door_x + P.door_width > P.length)
    throw std::invalid_argument("chapel: the doorway [door_x, door_x + door_width] must lie in [0, length]");
  if (P.door_height >= P.wall_height) throw std::invalid_argument("chapel: door_height must be below wall_height");
  if (P.bones_per_box < 0 || P.crania_per_box < 0 || P.steps < 0 || P.bones_per_box > 100000 || P.crania_per_box > 10000)
    throw std::invalid_argument("chapel: bones_per_box, crania_per_box and steps must be non-negative (and modest)");
  if (!(P.bone_length_min > 0 && P.bone_length_max >= P.bone_length_min && P.bone_radius_min > 0 &&
        P.bone_radius_max >= P.bone_radius_min))
    throw std::invalid_argument("chapel: bone length and radius ranges must be positive and ordered");
  for (double z : P.shelf_levels)
    if (!(z > P.shelf_thickness && z < P.wall_height))
      throw std::invalid_argument("chapel: shelf_levels must lie between shelf_thickness and wall_height");
  if (2 * P.shelf_depth >= P.width) throw std::invalid_argument("chapel: shelves deeper than half the room");
}

}  // namespace

ChapelScene generate_chapel(const ChapelParameters& P, uint64_t seed) {
  validate(P);
  Builder b(P, seed);
  std::mt19937_64 rng(splitmix(seed));
  const double L = P.length, W = P.width, H = P.wall_height;

  // Ground.
  b.rect(Vec3(0, 0, 0), Vec3(L, 0, 0), Vec3(0, W, 0), GROUND, FLOOR);

  // Segmental barrel vault over y in [0, W], and the end walls under it (both "roof").
  const double R = (W * W / 4 + P.vault_rise * P.vault_rise) / (2 * P.vault_rise);
  const double zc = H + P.vault_rise - R;
  const double phi0 = std::asin(std::min(1.0, (W / 2) / R));
  const int n_arc = b.cells(2 * phi0 * R);
  auto arc = [&](double v) {  // v in [0, 1] from y = 0 to y = W
    const double phi = -phi0 + 2 * phi0 * v;
    return Vec3(0, W / 2 + R * std::sin(phi), zc + R * std::cos(phi));
  };
  b.patch([&](double uu, double v) { Vec3 p = arc(v); p.x() = uu * L; return p; }, b.cells(L), n_arc, ROOF,
          PLASTER, true);
  for (int end = 0; end < 2; ++end) {
    const double x = end == 0 ? 0.0 : L;
    const int nz = b.cells(H + P.vault_rise);
    b.patch([&](double v, double w) { Vec3 p = arc(v); return Vec3(x, p.y(), w * p.z()); }, n_arc, nz, ROOF, STONE,
            end == 1);
  }

  // Long walls: north (y = W) in thirds, south (y = 0) either side of the door.
  const double dx0 = P.door_x, dx1 = P.door_x + P.door_width;
  struct Segment { double x0, x1, y; int part; };
  const std::vector<Segment> segments = {{0, L / 3, W, WS1}, {L / 3, 2 * L / 3, W, WS2}, {2 * L / 3, L, W, WS3},
                                         {dx1, L, 0, WS4},   {0, dx0, 0, WS5}};
  for (const Segment& s : segments) {
    if (s.x1 - s.x0 <= 1e-9) continue;
    if (s.y > 0)
      b.rect(Vec3(s.x1, s.y, 0), Vec3(s.x0 - s.x1, 0, 0), Vec3(0, 0, H), s.part, STONE);
    else
      b.rect(Vec3(s.x0, s.y, 0), Vec3(s.x1 - s.x0, 0, 0), Vec3(0, 0, H), s.part, STONE);
  }
  // Entrance: wall above the door, reveals, passage with steps up to a closed door.
  const double T = P.wall_thickness, rise = P.step_rise, tread = P.step_tread;
  b.rect(Vec3(dx0, 0, P.door_height), Vec3(P.door_width, 0, 0), Vec3(0, 0, H - P.door_height), ENTRANCE, STONE);
  const double y_end = -T - P.steps * tread - 0.4;
  const double ceiling = P.door_height + P.steps * rise;
  b.rect(Vec3(dx0, 0, 0), Vec3(0, y_end, 0), Vec3(0, 0, ceiling), ENTRANCE, ENTRANCE_STONE);            // west side
  b.rect(Vec3(dx1, 0, 0), Vec3(0, 0, ceiling), Vec3(0, y_end, 0), ENTRANCE, ENTRANCE_STONE);            // east side
  b.rect(Vec3(dx0, 0, P.door_height), Vec3(0, -T, 0), Vec3(P.door_width, 0, 0), ENTRANCE, ENTRANCE_STONE);  // soffit
  b.rect(Vec3(dx0, -T, P.door_height), Vec3(P.door_width, 0, 0), Vec3(0, 0, ceiling - P.door_height), ENTRANCE,
         ENTRANCE_STONE);
  b.rect(Vec3(dx0, -T, ceiling), Vec3(0, y_end + T, 0), Vec3(P.door_width, 0, 0), ENTRANCE, ENTRANCE_STONE);
  b.rect(Vec3(dx0, 0, 0), Vec3(P.door_width, 0, 0), Vec3(0, -T, 0), ENTRANCE, ENTRANCE_STONE);  // threshold
  double y = -T;
  for (int k = 1; k <= P.steps; ++k) {
    b.rect(Vec3(dx0, y, (k - 1) * rise), Vec3(P.door_width, 0, 0), Vec3(0, 0, rise), ENTRANCE, ENTRANCE_STONE);
    const double y_next = k == P.steps ? y_end : y - tread;
    b.rect(Vec3(dx0, y, k * rise), Vec3(P.door_width, 0, 0), Vec3(0, y_next - y, 0), ENTRANCE, ENTRANCE_STONE);
    y = y_next;
  }
  b.rect(Vec3(dx0, y_end, P.steps * rise), Vec3(P.door_width, 0, 0), Vec3(0, 0, ceiling - P.steps * rise), ENTRANCE,
         WOOD);  // the closed outer door

  // Shelves with crania on each wall segment.
  for (const Segment& s : segments) add_shelf_run(b, rng, s.x0, s.x1, s.y, s.part);

  // Two boxes of stacked bones: long bones lying roughly level, crania among them.
  for (int k = 0; k < 2; ++k) {
    const Vec3 size(P.box_size[0], P.box_size[1], P.box_size[2]);
    const Vec3 lo(P.box_centre_x[k] - size.x() / 2, W / 2 - size.y() / 2, 0);
    add_bone_stack(b, rng, lo, lo + size, k == 0 ? BOX1 : BOX2);
  }

  ChapelScene scene;
  scene.mesh = b.mesh();
  scene.default_stations = chapel_stations(P, 17, seed);
  return scene;
}

std::vector<Eigen::Vector3d> chapel_stations(const ChapelParameters& P, int count, uint64_t seed) {
  if (count < 1 || count > 10000)
    throw std::invalid_argument("chapel_stations: expected 1 to 10000 stations, got " + std::to_string(count));
  const double L = P.length, W = P.width, z = 1.5;
  // Aisles between the shelves and the stacks (the paper's Figure 3b), scaled to the room.
  const double box_lo_y = W / 2 - P.box_size[1] / 2, box_hi_y = W / 2 + P.box_size[1] / 2;
  const double ys = 0.5 * (P.shelf_depth + box_lo_y), yn = 0.5 * (W - P.shelf_depth + box_hi_y);
  const double east_gap = 0.5 * (P.box_centre_x[1] + P.box_size[0] / 2 + L);
  const double between = 0.5 * (P.box_centre_x[0] + P.box_size[0] / 2 + P.box_centre_x[1] - P.box_size[0] / 2);
  const double west = 0.5 * (P.box_centre_x[0] - P.box_size[0] / 2);
  std::vector<Eigen::Vector3d> all = {
      {0.1 * L, ys, z}, {0.1 * L, yn, z}, {0.28 * L, ys, z}, {0.28 * L, yn, z}, {0.44 * L, ys, z},
      {0.44 * L, yn, z}, {between, W / 2, z}, {0.61 * L, ys, z}, {0.61 * L, yn, z}, {0.78 * L, ys, z},
      {0.78 * L, yn, z}, {0.92 * L, ys, z}, {0.92 * L, yn, z}, {east_gap, W / 2, z}, {0.6 * west, W / 2, z},
      {1.4 * west, W / 2, z}, {P.door_x + P.door_width / 2, -0.5 * P.wall_thickness, z}};
  if (count <= int(all.size())) {
    std::vector<Eigen::Vector3d> pick;
    for (int i = 0; i < count; ++i) pick.push_back(all[size_t(i) * all.size() / size_t(count)]);
    return pick;
  }
  std::mt19937_64 rng(splitmix(seed ^ 0x5747A7105ull));
  std::uniform_real_distribution<double> ux(0.3, L - 0.3), uy(P.shelf_depth + 0.2, W - P.shelf_depth - 0.2);
  while (int(all.size()) < count) {
    const Eigen::Vector3d p(ux(rng), uy(rng), z);
    bool free = true;
    for (int k = 0; k < 2; ++k)
      if (std::abs(p.x() - P.box_centre_x[k]) < P.box_size[0] / 2 + 0.2 && std::abs(p.y() - W / 2) < P.box_size[1] / 2 + 0.2)
        free = false;
    if (free) all.push_back(p);
  }
  return all;
}

// --- the crypt ----------------------------------------------------------------------------------

int crypt_part_count(const CryptParameters& P) { return 3 + 3 * std::max(0, P.bays); }

std::string crypt_part_name(int part, const CryptParameters& P) {
  if (part == 0) return "vault";
  if (part == 1) return "ground";
  if (part == 2) return "piers";
  if (part < 0 || part >= crypt_part_count(P)) return "unknown";
  static const char* kinds[3] = {"north", "south", "stack"};
  return "bay-" + std::to_string((part - 3) / 3 + 1) + "-" + kinds[(part - 3) % 3];
}

namespace {

void validate_crypt(const CryptParameters& P) {
  if (P.bays < 1 || P.bays > 200) throw std::invalid_argument("crypt: bays must be in [1, 200], got " + std::to_string(P.bays));
  const std::pair<double, const char*> sizes[] = {
      {P.bay_length, "bay_length"}, {P.width, "width"}, {P.wall_height, "wall_height"}, {P.vault_rise, "vault_rise"},
      {P.pier_width, "pier_width"}, {P.pier_depth, "pier_depth"}, {P.arch_depth, "arch_depth"}, {P.grid, "grid"},
      {P.stack_size[0], "stack_size"}, {P.stack_size[1], "stack_size"}, {P.stack_size[2], "stack_size"}};
  for (const auto& [v, name] : sizes)
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("crypt: ") + name + " must be a positive number, got " + std::to_string(v));
  if (P.grid > 1.0 || P.bay_length * P.bays / P.grid > 20000 || P.width / P.grid > 5000)
    throw std::invalid_argument("crypt: grid must be in (0, 1] m and give at most 20000 cells along the crypt");
  if (P.vault_rise > P.width / 2) throw std::invalid_argument("crypt: vault_rise must be at most width / 2");
  if (P.pier_width >= 0.5 * P.bay_length) throw std::invalid_argument("crypt: pier_width must be below bay_length / 2");
  if (P.pier_depth <= 0.4 || 2 * P.pier_depth >= P.width - P.stack_size[1])
    throw std::invalid_argument("crypt: pier_depth must exceed the shelves (0.4 m) and leave aisles beside the stacks");
  if (P.arch_depth >= P.vault_rise) throw std::invalid_argument("crypt: arch_depth must be below vault_rise");
  if (P.stack_size[0] >= P.bay_length - P.pier_width || P.stack_size[2] >= P.wall_height)
    throw std::invalid_argument("crypt: a stack must fit between the piers and under the springing");
  if (P.bones_per_stack < 0 || P.crania_per_stack < 0 || P.bones_per_stack > 100000 || P.crania_per_stack > 10000)
    throw std::invalid_argument("crypt: bones_per_stack and crania_per_stack must be non-negative (and modest)");
}

// A crypt bay's stations: 8 in the aisles either side of the stack, 1.5 m high.
std::vector<Eigen::Vector3d> crypt_stations(const CryptParameters& P) {
  const double W = P.width, ys = 0.5 * (P.pier_depth + 0.5 * (W - P.stack_size[1])), yn = W - ys;
  std::vector<Eigen::Vector3d> out;
  for (int b = 0; b < P.bays; ++b)
    for (double f : {0.2, 0.4, 0.6, 0.8}) {
      out.emplace_back((b + f) * P.bay_length, ys, 1.5);
      out.emplace_back((b + f) * P.bay_length, yn, 1.5);
    }
  return out;
}

}  // namespace

ChapelScene generate_crypt(const CryptParameters& P, uint64_t seed) {
  validate_crypt(P);
  ChapelParameters cp;  // shelves, crania and bones as in the chapel
  cp.grid = P.grid;
  cp.wall_height = P.wall_height;
  cp.bones_per_box = P.bones_per_stack;
  cp.crania_per_box = P.crania_per_stack;
  Builder b(cp, seed);
  std::mt19937_64 rng(splitmix(seed ^ 0xC4197ull));
  const double L = P.bays * P.bay_length, W = P.width, H = P.wall_height, B = P.bay_length;
  const double pw = P.pier_width, pd = P.pier_depth;
  enum { VAULT = 0, FLOORS = 1, PIERS = 2 };

  b.rect(Vec3(0, 0, 0), Vec3(L, 0, 0), Vec3(0, W, 0), FLOORS, FLOOR);
  // Segmental arcs across the crypt: the vaults' (y 0..W) and the arches' soffits (y pd..W-pd).
  auto segmental = [](double y0, double y1, double z0, double rise) {
    const double half = 0.5 * (y1 - y0);
    const double R = (half * half + rise * rise) / (2 * rise), zc = z0 + rise - R;
    const double phi0 = std::asin(std::min(1.0, half / R));
    return std::make_tuple(R, zc, phi0, 0.5 * (y0 + y1));
  };
  const auto [R, zc, phi0, ym] = segmental(0, W, H, P.vault_rise);
  const auto [Ra, zca, phia, yma] = segmental(pd, W - pd, H, P.vault_rise - P.arch_depth);
  auto vault_arc = [&](double v) {
    const double phi = -phi0 + 2 * phi0 * v;
    return Vec3(0, ym + R * std::sin(phi), zc + R * std::cos(phi));
  };
  auto arch_arc = [&](double v) {
    const double phi = -phia + 2 * phia * v;
    return Vec3(0, yma + Ra * std::sin(phi), zca + Ra * std::cos(phi));
  };
  const int n_arc = b.cells(2 * phi0 * R);
  for (int k = 0; k < P.bays; ++k) {  // each bay's vault between its arches
    const double xa = k == 0 ? 0.0 : k * B + pw / 2, xb = k == P.bays - 1 ? L : (k + 1) * B - pw / 2;
    b.patch([&](double uu, double v) { Vec3 p = vault_arc(v); p.x() = xa + uu * (xb - xa); return p; },
            b.cells(xb - xa), n_arc, VAULT, PLASTER, true);
  }
  for (int end = 0; end < 2; ++end) {  // the end walls under the first and last vault
    const double x = end == 0 ? 0.0 : L;
    b.patch([&](double v, double w) { Vec3 p = vault_arc(v); return Vec3(x, p.y(), w * p.z()); }, n_arc,
            b.cells(H + P.vault_rise), VAULT, STONE, end == 1);
  }
  for (int k = 1; k < P.bays; ++k) {  // piers and the transverse arch on them
    const double x0 = k * B - pw / 2, x1 = k * B + pw / 2;
    b.box(Vec3(x0, 0, 0), Vec3(x1, pd, H), PIERS, STONE);
    b.box(Vec3(x0, W - pd, 0), Vec3(x1, W, H), PIERS, STONE);
    b.patch([&](double uu, double v) { Vec3 p = arch_arc(v); p.x() = x0 + uu * pw; return p; }, b.cells(pw), n_arc,
            VAULT, STONE, true);
    for (int side = 0; side < 2; ++side) {  // the arch's faces: from the vault down to the soffit
      const double x = side == 0 ? x0 : x1;
      b.patch([&](double v, double w) {
        Vec3 p = vault_arc(v) + w * (arch_arc(v) - vault_arc(v));
        p.x() = x;
        return p;
      }, n_arc, 3, VAULT, STONE, side == 1);
    }
  }
  for (int k = 0; k < P.bays; ++k) {  // each bay: its two walls with shelves of crania, maybe a stack
    const double xa = k == 0 ? 0.0 : k * B + pw / 2, xb = k == P.bays - 1 ? L : (k + 1) * B - pw / 2;
    const int north = 3 + 3 * k, south = 4 + 3 * k, stack = 5 + 3 * k;
    b.rect(Vec3(xb, W, 0), Vec3(xa - xb, 0, 0), Vec3(0, 0, H), north, STONE);
    b.rect(Vec3(xa, 0, 0), Vec3(xb - xa, 0, 0), Vec3(0, 0, H), south, STONE);
    add_shelf_run(b, rng, xa, xb, W, north);
    add_shelf_run(b, rng, xa, xb, 0.0, south);
    if (k % 2 == 1) {
      const Vec3 size(P.stack_size[0], P.stack_size[1], P.stack_size[2]);
      const Vec3 lo((k + 0.5) * B - size.x() / 2, W / 2 - size.y() / 2, 0);
      add_bone_stack(b, rng, lo, lo + size, stack);
    }
  }
  ChapelScene scene;
  scene.mesh = b.mesh();
  scene.default_stations = crypt_stations(P);
  return scene;
}

PointCloud mesh_to_cloud(const LabelledMesh& m) {
  PointCloud c;
  c.positions = m.vertices;
  c.colors = m.colors;
  c.faces = m.faces;
  c.labels["part"] = m.vertex_part;
  VecXi material = VecXi::Zero(m.vertices.rows());
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) material[m.faces(f, k)] = m.face_material[f];
  c.labels["material"] = material;
  return c;
}

}  // namespace rq
