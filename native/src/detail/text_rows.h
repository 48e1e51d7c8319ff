// Parallel parser for text files of numeric rows (.pts, .ptx, .xyz, ascii .ply vertices).
//
// The byte range is cut into chunks at line ends; batches of chunks are parsed in parallel, each
// into its own staging rows while counting its lines, then copied into place (the file is read
// once). Lines of plain decimals take a SWAR fast path (parse_plain_decimal);
// anything else is parsed with fast_float.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "reliquary/point_cloud.h"

namespace rq::detail {

// Where each column of a row goes. -1: not present.
struct ColumnMap {
  int columns = 3;  // numbers expected per data row
  int x = 0, y = 1, z = 2;
  int intensity = -1;
  int red = -1, green = -1, blue = -1;
  int nx = -1, ny = -1, nz = -1;
  std::vector<std::pair<std::string, int>> labels;  // integer columns kept as labels
};

struct TextRowsOptions {
  ColumnMap map;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // subtracted (after the transform)
  bool transform_points = false;                      // apply `transform` (ptx scanner -> world)
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
  bool skip_zero_points = false;     // ptx: "0 0 0" means no return
  bool allow_count_lines = false;    // pts: a line with one integer starts a scan
  bool colors_unit_range = false;    // colours given as 0..1 floats (ascii ply float colours)
  long long first_line = 1;          // line number of the range's first line, for messages
  // Memory-mapped files only (the file's descriptor): parsed pages are handed back to the kernel
  // (madvise DONTNEED), so the mapping never holds more than a batch of pages.
  int mapped_fd = -1;
  std::string name;                  // file name, for messages
  ProgressCallback progress;
  float progress_from = 0.f, progress_to = 1.f;
};

// A count line seen in a .pts file.
struct CountLine {
  long long line = 0;         // line number
  long long declared = 0;     // the count it gives
  long long rows_before = 0;  // data rows (kept or dropped) before it in the range
  long long kept_before = 0;  // kept points before it in the range
};

struct TextRowsResult {
  long long rows = 0;  // data rows seen (kept + dropped + no-return)
  size_t dropped_nonfinite = 0;
  size_t no_return = 0;
  long long kept = 0;   // points appended to the cloud
  std::vector<CountLine> count_lines;
};

// Parses [begin, end) and appends the kept points to `out` (whose existing attributes must be
// consistent with `options.map`). Throws std::invalid_argument "name: line L: problem".
TextRowsResult parse_text_rows(const char* begin, const char* end, const TextRowsOptions& options,
                               PointCloud& out);

// Splits a line into tokens at spaces, tabs, commas and semicolons.
void split_tokens(const char* begin, const char* end, std::vector<std::pair<const char*, const char*>>& tokens);

// Parses a whole token as a double; false when it is not a number.
bool parse_double(const char* begin, const char* end, double& value);

// The fast path for plain decimals, [-+]?d*(.d*)? with at most 8 digits before and after the point
// (at least one digit), ending at a separator or '\n'. On success sets `value` to exactly what
// fast_float returns (correctly rounded), advances `p` past the number and returns true; otherwise
// returns false and leaves `p`. Reads up to 20 bytes from `p`: the caller guarantees they exist.
bool parse_plain_decimal(const char*& p, double& value);

// Any number fast_float reads (a leading '+' allowed), ending at a separator, '\n' or `end`.
// Returns its end, or nullptr when [p, end) does not start with such a number.
const char* parse_number(const char* p, const char* end, double& value);

// Up to `count` data rows of [begin, end) with exactly map.columns numbers, spread evenly over the
// range (64 windows), as world points: `transform` applied when given, "0 0 0" rows skipped when
// skip_zero_points. Lines of any other shape are passed over (the full parse reports them). The
// samples choose_offset (detail/global_offset.h) decides from.
std::vector<Eigen::Vector3d> sample_rows(const char* begin, const char* end, const ColumnMap& map,
                                         const Eigen::Matrix4d* transform = nullptr,
                                         bool skip_zero_points = false, int count = 1024);

// [begin, end) for a message: at most `limit` bytes, anything but printable ASCII as \xNN (no NUL
// cuts the message short, no invalid UTF-8 reaches Python).
std::string printable(const char* begin, const char* end, size_t limit = 40);

// Pointer past the end of the `count`-th line starting at `begin` (or `end` if fewer).
const char* skip_lines(const char* begin, const char* end, long long count, long long* counted);

}  // namespace rq::detail
