// Known answers for segment: a hand-built example with offsets, sides and first-match-wins.
#include <gtest/gtest.h>

#include "reliquary/segment.h"

namespace {

rq::CuttingPlane plane(Eigen::Vector3d q, Eigen::Vector3d n, double offset, int side) {
  rq::CuttingPlane p;
  p.point = q;
  p.normal = n;
  p.offset = offset;
  p.side = side;
  return p;
}

TEST(Segment, HandBuiltFirstMatchWins) {
  // Points along x at 0, 1, ..., 9 (y = z = 0) plus one at y = 5.
  rq::RowMatX3f P(11, 3);
  for (int i = 0; i < 10; ++i) P.row(i) << float(i), 0.f, 0.f;
  P.row(10) << 2.f, 5.f, 0.f;
  std::vector<rq::SegmentComponent> comps(3);
  // 1: x >= 2 + 1 (plane x = 2 offset by 1) and x <= 5 (normal (2,0,0) is normalised), y <= 1.
  comps[0].planes = {plane({2, 0, 0}, {1, 0, 0}, 1.0, +1), plane({5, 0, 0}, {2, 0, 0}, 0, -1),
                     plane({0, 1, 0}, {0, 1, 0}, 0, -1)};
  // 2: x >= 4 — overlaps 1 on x = 4, 5, which stay in 1.
  comps[1].planes = {plane({4, 0, 0}, {1, 0, 0}, 0, +1)};
  // 3: x <= 1 via a negative offset: dot(p - (3,0,0), x) - (-2) <= 0.
  comps[2].planes = {plane({3, 0, 0}, {1, 0, 0}, -2.0, -1)};
  const rq::Segmentation s = rq::segment(P, comps);
  const std::vector<int> want = {3, 3, 0, 1, 1, 1, 2, 2, 2, 2, 0};
  for (int i = 0; i < 11; ++i) EXPECT_EQ(s.labels[i], want[i]) << "point " << i;
  EXPECT_EQ(s.counts, (std::vector<int64_t>{2, 3, 4, 2}));
  const auto idx = rq::component_indices(s.labels, 3);
  EXPECT_EQ(idx[0], (std::vector<int64_t>{2, 10}));
  EXPECT_EQ(idx[2], (std::vector<int64_t>{6, 7, 8, 9}));
}

TEST(Segment, BoundaryIsKeptOnBothSides) {
  rq::RowMatX3f P(1, 3);
  P << 1.f, 0.f, 0.f;  // exactly on the plane x = 1
  for (int side : {+1, -1}) {
    std::vector<rq::SegmentComponent> c(1);
    c[0].planes = {plane({1, 0, 0}, {1, 0, 0}, 0, side)};
    EXPECT_EQ(rq::segment(P, c).labels[0], 1);
  }
}

TEST(Segment, EmptyInputsAndErrors) {
  rq::RowMatX3f P = rq::RowMatX3f::Zero(5, 3);
  const rq::Segmentation none = rq::segment(P, {});
  EXPECT_EQ(none.counts, std::vector<int64_t>{5});
  EXPECT_EQ(none.labels.sum(), 0);
  EXPECT_EQ(rq::segment(rq::RowMatX3f(0, 3), {}).labels.size(), 0);
  std::vector<rq::SegmentComponent> c(2);
  c[0].planes = {plane({0, 0, 0}, {0, 0, 1}, 0, 1)};
  EXPECT_THROW(rq::segment(P, c), std::invalid_argument);  // component 2 has no planes
  c[1].planes = {plane({0, 0, 0}, {0, 0, 0}, 0, 1)};
  try {
    rq::segment(P, c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("component 2, plane 1: normal"), std::string::npos) << e.what();
  }
  c[1].planes = {plane({0, 0, 0}, {0, 0, 1}, 0, 2)};
  EXPECT_THROW(rq::segment(P, c), std::invalid_argument);
}

}  // namespace
