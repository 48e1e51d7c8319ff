// The web walkthrough's geometry codec: meshoptimizer's vertex-cache / vertex-fetch ordering and
// its vertex and index buffer compression, as the glTF extension EXT_meshopt_compression stores
// them (https://github.com/KhronosGroup/glTF/tree/main/extensions/2.0/Vendor/EXT_meshopt_compression;
// three.js decodes it with MeshoptDecoder). The web site is the paper's aim of public access to the
// chapel (Rothwell charnel chapel paper, section 1) made offline; the quantisation of positions
// happens before, in reliquary/website.py (KHR_mesh_quantization).
#pragma once
#include <cstdint>
#include <vector>

#include "reliquary/types.h"

namespace rq {

using RowMatXu8 = Eigen::Matrix<uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct MeshoptOrderResult {
  RowMatX3i faces;     // #F by 3: the triangles reordered for the GPU's vertex cache, indices into the new order
  VecXi vertex_order;  // #U: the input vertex each output vertex is (unused input vertices are left out)
};

// Reorders a triangle mesh for rendering and for compression: triangles for the post-transform
// vertex cache (meshopt_optimizeVertexCache, Forsyth-like), then vertices in first-use order
// (meshopt_optimizeVertexFetchRemap). F #F by 3 indices into vertex_count vertices.
// Throws std::invalid_argument for an empty F, vertex_count < 1 or indices out of range.
MeshoptOrderResult meshopt_order(const Eigen::Ref<const RowMatX3i>& F, int64_t vertex_count,
                                 const ProgressCallback& progress = {});

// One interleaved vertex stream, compressed by meshopt_encodeVertexBuffer (codec version 0, which
// EXT_meshopt_compression's ATTRIBUTES mode reads). rows #V by S bytes: one row per vertex, S a
// multiple of 4 up to 256 (glTF's byteStride). Throws std::invalid_argument otherwise.
std::vector<uint8_t> meshopt_encode_vertices(const Eigen::Ref<const RowMatXu8>& rows,
                                             const ProgressCallback& progress = {});

// Triangles compressed by meshopt_encodeIndexBuffer (EXT_meshopt_compression's TRIANGLES mode;
// decodes to 2- or 4-byte indices; a triangle may come back rotated, same winding). F #F by 3 into
// vertex_count vertices; best after meshopt_order.
// Throws std::invalid_argument for an empty F or indices out of range.
std::vector<uint8_t> meshopt_encode_triangles(const Eigen::Ref<const RowMatX3i>& F, int64_t vertex_count,
                                              const ProgressCallback& progress = {});

}  // namespace rq
