#include <gtest/gtest.h>

#include <cmath>

#include "hyposcope/render/geometry.hpp"

namespace hyposcope::render {
namespace {

double trianglesArea(std::span<const Vec2f> p, const std::vector<std::uint32_t>& idx) {
  double a = 0.0;
  for (std::size_t i = 0; i < idx.size(); i += 3) {
    const Vec2f tri[3] = {p[idx[i]], p[idx[i + 1]], p[idx[i + 2]]};
    a += std::abs(signedArea2(tri)) / 2.0;
  }
  return a;
}

TEST(Geometry, TriangulatesConvexAndConcavePolygonsOfEitherWinding) {
  const std::vector<Vec2f> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  auto t = triangulatePolygon(square);
  EXPECT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(trianglesArea(square, t), 4.0);

  // An L shape (concave), clockwise.
  const std::vector<Vec2f> ell{{0, 0}, {0, 3}, {1, 3}, {1, 1}, {3, 1}, {3, 0}};
  t = triangulatePolygon(ell);
  EXPECT_EQ(t.size(), 12u);
  EXPECT_DOUBLE_EQ(trianglesArea(ell, t), 5.0);
  EXPECT_DOUBLE_EQ(std::abs(signedArea2(ell)) / 2.0, 5.0);
}

TEST(Geometry, DegeneratePolygonsGiveNoTriangles) {
  EXPECT_TRUE(triangulatePolygon(std::vector<Vec2f>{{0, 0}, {1, 1}}).empty());
  EXPECT_TRUE(triangulatePolygon(std::vector<Vec2f>{{0, 0}, {1, 1}, {2, 2}}).empty());
}

}  // namespace
}  // namespace hyposcope::render
