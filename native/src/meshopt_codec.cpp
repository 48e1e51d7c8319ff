#include "reliquary/meshopt_codec.h"

#include <stdexcept>
#include <string>

#include <meshoptimizer.h>

namespace rq {

namespace {

std::vector<unsigned int> checked_indices(const Eigen::Ref<const RowMatX3i>& F, int64_t vertex_count,
                                          const std::string& name) {
  if (F.rows() == 0) throw std::invalid_argument(name + "expected at least one triangle, got 0");
  if (vertex_count < 1)
    throw std::invalid_argument(name + "expected vertex_count >= 1, got " + std::to_string(vertex_count));
  if (F.minCoeff() < 0 || F.maxCoeff() >= vertex_count)
    throw std::invalid_argument(name + "triangle indices must be in 0.." + std::to_string(vertex_count - 1) +
                                ", got " + std::to_string(F.minCoeff()) + ".." + std::to_string(F.maxCoeff()));
  std::vector<unsigned int> idx(static_cast<size_t>(F.size()));
  for (Eigen::Index i = 0; i < F.rows(); ++i)
    for (int j = 0; j < 3; ++j) idx[3 * i + j] = static_cast<unsigned int>(F(i, j));
  return idx;
}

}  // namespace

MeshoptOrderResult meshopt_order(const Eigen::Ref<const RowMatX3i>& F, int64_t vertex_count,
                                 const ProgressCallback& progress) {
  std::vector<unsigned int> idx = checked_indices(F, vertex_count, "meshopt_order: ");
  report_progress(progress, 0.0f);
  const size_t n = static_cast<size_t>(vertex_count);
  std::vector<unsigned int> cached(idx.size());
  meshopt_optimizeVertexCache(cached.data(), idx.data(), idx.size(), n);
  report_progress(progress, 0.6f);
  std::vector<unsigned int> remap(n);  // old -> new, ~0u for unused vertices
  const size_t used = meshopt_optimizeVertexFetchRemap(remap.data(), cached.data(), cached.size(), n);
  MeshoptOrderResult r;
  r.vertex_order.resize(static_cast<Eigen::Index>(used));
  for (size_t v = 0; v < n; ++v)
    if (remap[v] != ~0u) r.vertex_order[remap[v]] = static_cast<int32_t>(v);
  r.faces.resize(F.rows(), 3);
  for (size_t i = 0; i < cached.size(); ++i) r.faces.data()[i] = static_cast<int32_t>(remap[cached[i]]);
  report_progress(progress, 1.0f);
  return r;
}

std::vector<uint8_t> meshopt_encode_vertices(const Eigen::Ref<const RowMatXu8>& rows, const ProgressCallback& progress) {
  const size_t stride = static_cast<size_t>(rows.cols());
  if (stride == 0 || stride % 4 != 0 || stride > 256)
    throw std::invalid_argument("meshopt_encode_vertices: expected rows of 4..256 bytes, a multiple of 4, got " +
                                std::to_string(stride));
  report_progress(progress, 0.0f);
  const RowMatXu8 packed = rows;  // contiguous whatever the input's stride
  const size_t count = static_cast<size_t>(packed.rows());
  std::vector<uint8_t> out(meshopt_encodeVertexBufferBound(count, stride));
  out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), packed.data(), count, stride));
  report_progress(progress, 1.0f);
  return out;
}

std::vector<uint8_t> meshopt_encode_triangles(const Eigen::Ref<const RowMatX3i>& F, int64_t vertex_count,
                                              const ProgressCallback& progress) {
  std::vector<unsigned int> idx = checked_indices(F, vertex_count, "meshopt_encode_triangles: ");
  report_progress(progress, 0.0f);
  meshopt_encodeIndexVersion(1);
  std::vector<uint8_t> out(meshopt_encodeIndexBufferBound(idx.size(), static_cast<size_t>(vertex_count)));
  out.resize(meshopt_encodeIndexBuffer(out.data(), out.size(), idx.data(), idx.size()));
  report_progress(progress, 1.0f);
  return out;
}

}  // namespace rq
