// A terrestrial laser scanner (TLS) simulator over a procedural charnel chapel, with ground truth.
//
// The scene follows the Rothwell charnel chapel of the paper (sections 1 and 3.1, Figures 1, 3
// and 12): a barrel-vaulted room about 9 m x 4.5 m, shelves of crania along the long walls, two
// boxes of stacked bones in the centre, narrow aisles, an entrance with steps. The scanner is a
// Leica ScanStation P20 lookalike: 360 x 270 degree spherical scans from stations in the aisles,
// range noise, minimum and maximum range, intensity from incidence angle and albedo, RGB from the
// scene colour. Every triangle carries a part id (table below) and every point the part it hit,
// so reconstruction quality becomes a number (see evaluate.h).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "reliquary/point_cloud.h"
#include "reliquary/types.h"

namespace rq {

// Part ids of the chapel (the paper's segmentation, section 3.2). Fixed: files and tests rely on them.
//   0 roof          barrel vault and the two plain end walls (west, east)
//   1 entrance      doorway reveals, wall above the door, passage, steps
//   2 ground        floor of the chapel
//   3 wall-shelf-1  north wall x in [0, L/3) with its shelves and crania
//   4 wall-shelf-2  north wall x in [L/3, 2L/3)
//   5 wall-shelf-3  north wall x in [2L/3, L]
//   6 wall-shelf-4  south wall east of the door
//   7 wall-shelf-5  south wall west of the door
//   8 box-1         western stack of bones
//   9 box-2         eastern stack of bones
constexpr int kChapelPartCount = 10;
const char* chapel_part_name(int part);  // "roof", ..., "box-2"; "unknown" outside [0, 10)

// Materials (for colour and intensity; also written to truth.ply as label "material").
//   0 stone wall, 1 plaster, 2 floor, 3 wood, 4 bone, 5 entrance stone
constexpr int kMaterialCount = 6;
const char* material_name(int material);

// Geometry of the chapel, metres. x runs west to east, y south to north, z up, floor at z = 0.
struct ChapelParameters {
  double length = 9.0;            // x extent of the room
  double width = 4.5;             // y extent
  double wall_height = 3.0;       // springing of the vault
  double vault_rise = 1.5;        // segmental barrel vault: apex at wall_height + vault_rise
  double grid = 0.1;              // edge length of the architecture's triangles (colour detail)
  double shelf_depth = 0.4;
  double shelf_thickness = 0.04;
  double shelf_bay = 1.0;         // uprights at most this far apart along a shelf
  std::vector<double> shelf_levels = {0.75, 1.4, 2.05};  // top surfaces of the boards
  bool crania_on_floor = true;    // a row of crania on the floor under the lowest board
  double cranium_length = 0.19;   // mean; width and height are 0.75 of it
  double cranium_jitter = 0.12;   // relative size variation
  double cranium_spacing = 0.17;  // along a shelf
  double back_row_probability = 0.6;   // chance of a second cranium behind each one
  double second_tier_probability = 0.6;  // chance of a cranium stacked on a front-row one
  int cranium_subdivisions = 2;   // icosphere level (2: 320 triangles per cranium)
  std::array<double, 3> box_size = {2.0, 1.2, 1.2};  // x, y, z of each stack
  std::array<double, 2> box_centre_x = {3.4, 7.5};   // the eastern stack ends 0.5 m from the east wall
  int bones_per_box = 500;        // long bones (capsules with bulging ends)
  int crania_per_box = 30;
  double box_core_inset = 0.12;   // a solid core this far inside each stack (the hidden bones); 0: none
  double bone_length_min = 0.25, bone_length_max = 0.46;
  double bone_radius_min = 0.013, bone_radius_max = 0.024;
  double door_x = 5.0;            // west edge of the doorway in the south wall
  double door_width = 1.0;
  double door_height = 2.0;
  double wall_thickness = 0.5;    // depth of the door reveals
  int steps = 5;
  double step_rise = 0.18;
  double step_tread = 0.3;
};

// A triangle mesh with per-face part and material ids and per-vertex colours.
//   vertices #V by 3, faces #F by 3, colors #V by 3 (sRGB), vertex_part #V, face_part #F,
//   face_material #F. Parts never share vertices, so vertex_part is consistent with face_part.
struct LabelledMesh {
  RowMatX3f vertices;
  RowMatX3i faces;
  RowMatX3u8 colors;
  VecXi vertex_part;
  VecXi face_part;
  VecXi face_material;
};

struct ChapelScene {
  LabelledMesh mesh;
  std::vector<Eigen::Vector3d> default_stations;  // 17 positions in the aisles, 1.5 m high
};

// Builds the chapel. Deterministic for (parameters, seed). Throws std::invalid_argument for
// parameters that do not make a room (non-positive sizes, door outside the wall, ...).
ChapelScene generate_chapel(const ChapelParameters& parameters, uint64_t seed);

// A crypt: `bays` barrel-vaulted bays in a row along x, transverse arches on piers between them,
// shelves of crania in the niches between the piers along both long walls, a stack of bones in
// every other bay (the second, fourth, ...). Metres; x along the crypt from its west end wall
// (x = 0) to its east end wall (x = bays * bay_length), y across it (0 south wall, width north
// wall), z up, floor at z = 0. The shelves and crania follow ChapelParameters' defaults.
// Part ids (crypt_part_name): 0 vault (vaults, arches, end walls), 1 ground, 2 piers, then per bay
// b (0-based) 3 + 3b bay-(b+1)-north (wall, shelves, crania), 4 + 3b bay-(b+1)-south,
// 5 + 3b bay-(b+1)-stack (empty in bays without a stack).
struct CryptParameters {
  int bays = 8;                // vaulted bays in a row (1 to 200)
  double bay_length = 4.5;     // pier centre to pier centre, m
  double width = 5.0;          // between the long walls, m
  double wall_height = 2.8;    // springing of the vaults, m (the shelves reach 2.3 m)
  double vault_rise = 1.4;     // segmental barrel vault of each bay: apex at wall_height + vault_rise, m
  double pier_width = 0.6;     // along x, m
  double pier_depth = 0.45;    // into the crypt from each long wall, m (deeper than the shelves)
  double arch_depth = 0.3;     // the transverse arches hang this far below the vaults, m
  double grid = 0.1;           // edge length of the architecture's triangles, m
  std::array<double, 3> stack_size = {1.8, 1.1, 1.0};  // x, y, z of each stack of bones, m
  int bones_per_stack = 300;
  int crania_per_stack = 20;
};
int crypt_part_count(const CryptParameters& parameters);      // 3 + 3 * bays
std::string crypt_part_name(int part, const CryptParameters& parameters);  // "vault", ..., "unknown"

// Builds the crypt. Deterministic for (parameters, seed). Stations (default_stations): 8 per bay
// in the aisles either side of the stacks, 1.5 m high. Throws std::invalid_argument for
// parameters that do not make a crypt.
ChapelScene generate_crypt(const CryptParameters& parameters, uint64_t seed);

// `count` station positions: the first of the 17 defaults when count <= 17, else the 17 plus
// seeded random positions on free floor. Height 1.5 m.
std::vector<Eigen::Vector3d> chapel_stations(const ChapelParameters& parameters, int count,
                                             uint64_t seed);

struct ScannerOptions {
  int64_t total_points = 1000000;  // wanted returns over all stations (sets the angular step)
  double angular_step_deg = 0.0;   // > 0 overrides total_points
  double elevation_min_deg = -45;  // 270 degree vertical field: nothing in the 45 degree cone below
  double elevation_max_deg = 90;
  double min_range = 0.4;          // m; nearer surfaces return nothing (P20: 0.4 m)
  double max_range = 120.0;        // m
  double range_noise = 0.002;      // m, standard deviation at zero range
  double range_noise_per_m = 0.0004;  // m of standard deviation added per metre of range
  uint64_t seed = 1;               // noise and station headings; results do not depend on threads
};

// One scanner set-up: pose (scanner frame -> world: rotation by `yaw` about z, then translation
// to `position`) and its grid: `columns` azimuth steps by `rows` elevation steps.
struct ScanStation {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;  // radians
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  int columns = 0, rows = 0;
  int64_t points = 0;  // returns
};

// The simulated scan.
//   cloud    world positions, colors, intensity (Leica units, -2048..2047), station, stations,
//            labels["part"]; points grouped by station, each station in grid order
//   cell     #P grid cell of each point in its station's grid: column * rows + row
struct TlsScan {
  PointCloud cloud;
  VecXi cell;
  std::vector<ScanStation> stations;
  double angular_step_deg = 0.0;
};

// Scans `mesh` from `stations` (world positions). Ray casting with Embree, TBB over scan
// columns; each column draws its noise from its own seeded stream, so the result is identical
// for any thread count. Progress between stations' column batches; Cancelled on false.
TlsScan simulate_tls_scan(const LabelledMesh& mesh, const std::vector<Eigen::Vector3d>& stations,
                          const ScannerOptions& options, const ProgressCallback& progress = {});

// The same scan, station by station: each station's points (exactly those simulate_tls_scan gives
// it: same angular step, headings and noise) are handed to sink(station index, TlsScan of that one
// station, its cloud's station ids 0) and not kept, so a scan bigger than memory can stream to
// disk. Returns the angular step used (degrees).
double simulate_tls_scan_stream(const LabelledMesh& mesh, const std::vector<Eigen::Vector3d>& stations,
                                const ScannerOptions& options, const std::function<void(int, TlsScan&&)>& sink,
                                const ProgressCallback& progress = {});

// Writes the points of `station` as a Leica .ptx block: the full grid (columns x rows, "0 0 0"
// for cells without a return), scanner position and axes, pose; points in the scanner frame.
// `decimals` of a metre for coordinates.
void write_station_ptx(const std::string& path, const TlsScan& scan, int station, int decimals = 4);

// Writes Leica .pts with one count line per station ("x y z intensity r g b" in world
// coordinates), the stations in order. `station` < 0 writes all, else only that one.
void write_scan_pts(const std::string& path, const TlsScan& scan, int station = -1, int decimals = 4,
                    const ProgressCallback& progress = {});

// The mesh as a PointCloud for write_ply: vertices, faces, colours, labels "part" and
// "material" (per vertex; parts and materials never share vertices).
PointCloud mesh_to_cloud(const LabelledMesh& mesh);

// What simulate_chapel_to_directory writes (see the CLI `python3 -m reliquary simulate`).
struct SimulationOutputs {
  bool scan_ply = true;       // OUT/scan.ply: binary, station and part per point, station comments
  bool scan_pts = true;       // OUT/scan.pts: all stations, one count line each, world coordinates
  bool truth_ply = true;      // OUT/truth.ply: the ground-truth mesh, per-vertex part and material
  bool station_files = true;  // OUT/stations/station_NN.ptx (scanner frame + pose) and .pts (world)
  int decimals = 4;           // of a metre in the text formats
};

struct SimulationSummary {
  std::vector<ScanStation> stations;
  double angular_step_deg = 0;
  int64_t points = 0;
  std::array<int64_t, kChapelPartCount> points_per_part{};
  std::array<int64_t, kChapelPartCount> triangles_per_part{};
  std::array<double, kChapelPartCount> area_per_part{};  // m^2 of the true surface
  int64_t vertices = 0, triangles = 0;
  double generate_seconds = 0, scan_seconds = 0, write_seconds = 0;
};

// Generates the chapel, scans it from `stations` (empty: chapel_stations(parameters, 17, seed))
// and writes the files under out_dir (created if missing). Progress: 0.9 for the scan, the rest
// for writing.
SimulationSummary simulate_chapel_to_directory(const std::string& out_dir, const ChapelParameters& parameters,
                                               uint64_t seed, std::vector<Eigen::Vector3d> stations,
                                               const ScannerOptions& scanner,
                                               const SimulationOutputs& outputs = {},
                                               const ProgressCallback& progress = {});

struct CryptSimulationSummary {
  std::vector<ScanStation> stations;
  double angular_step_deg = 0;
  int64_t points = 0;
  std::vector<int64_t> points_per_part, triangles_per_part;  // by crypt part id
  std::vector<double> area_per_part;                          // m^2 of the true surface
  int64_t vertices = 0, triangles = 0;
  double generate_seconds = 0, scan_seconds = 0, write_seconds = 0;  // scan_seconds includes the writes
};

// Generates the crypt, scans it from `stations` (empty: its default_stations) one station at a
// time and streams the points to OUT/scan.ply (binary, the chapel's scan.ply layout: station and
// part per point, station comments; written as a temporary file renamed when complete), so the
// scan is never whole in memory (peak about one station's grid). Also writes OUT/truth.ply.
CryptSimulationSummary simulate_crypt_to_directory(const std::string& out_dir, const CryptParameters& parameters,
                                                   uint64_t seed, std::vector<Eigen::Vector3d> stations,
                                                   const ScannerOptions& scanner,
                                                   const ProgressCallback& progress = {});

}  // namespace rq
