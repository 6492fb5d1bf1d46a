#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/world/world_stack.hpp"

namespace hyposcope {
namespace {

TEST(CostMap, CreateRejectsBadSizesAndResolutions) {
  EXPECT_EQ(CostMap::create(0, 10, 0.1, {}).error().kind, ErrorKind::Invalid);
  EXPECT_EQ(CostMap::create(10, -1, 0.1, {}).error().kind, ErrorKind::Invalid);
  EXPECT_EQ(CostMap::create(100000, 100000, 0.1, {}).error().kind, ErrorKind::TooLarge);
  EXPECT_EQ(CostMap::create(10, 10, -0.5, {}).error().kind, ErrorKind::Invalid);
  EXPECT_EQ(CostMap::create(10, 10, std::nan(""), {}).error().kind, ErrorKind::Invalid);
  EXPECT_EQ(CostMap::create(10, 10, 0.1, {std::nan(""), 0, 0}).error().kind, ErrorKind::Invalid);
}

TEST(CostMap, WorldToCellHonoursOriginAndResolution) {
  auto m = CostMap::create(4, 3, 0.5, {10.0, -2.0, 0.0}).value();
  EXPECT_FALSE(m.worldToCell(9.99, -1.0));
  EXPECT_EQ(m.worldToCell(10.0, -2.0), (CellIndex{0, 0}));
  EXPECT_EQ(m.worldToCell(11.9, -0.6), (CellIndex{3, 2}));
  EXPECT_FALSE(m.worldToCell(12.0, -1.0));
  EXPECT_FALSE(m.worldToCell(std::nan(""), 0.0));
  m.setCellCost(3, 2, kLethalCost);
  EXPECT_EQ(m.costAt(11.75, -0.75), kLethalCost);
  EXPECT_EQ(m.cellCost(3, 2), kLethalCost);
  EXPECT_FALSE(m.cellCost(4, 0));
  EXPECT_THROW(m.setCellCost(-1, 0, 1), std::out_of_range);
}

TEST(CostMap, RotatedOriginMapsCellCentresBack) {
  const double yaw = std::numbers::pi / 2;  // x axis of the grid points along world +y
  auto m = CostMap::create(5, 2, 1.0, {0.0, 0.0, yaw}).value();
  const auto c = m.cellCenter(3, 1);
  EXPECT_NEAR(c[0], -1.5, 1e-9);
  EXPECT_NEAR(c[1], 3.5, 1e-9);
  EXPECT_EQ(m.worldToCell(c[0], c[1]), (CellIndex{3, 1}));
  const Bounds2 b = m.worldBounds();
  EXPECT_NEAR(b.minX, -2.0, 1e-9);
  EXPECT_NEAR(b.maxY, 5.0, 1e-9);
}

TEST(CostMap, HistogramCountsEveryCell) {
  auto m = CostMap::create(3, 3, 1.0, {}).value();
  m.setCellCost(0, 0, kLethalCost);
  m.setCellCost(1, 0, kUnknownCost);
  const auto h = m.histogram();
  EXPECT_EQ(h[kFreeCost], 7u);
  EXPECT_EQ(h[kLethalCost], 1u);
  EXPECT_EQ(h[kUnknownCost], 1u);
}

TEST(WorldStack, RejectsEmptyAndTooManyAndKeepsOrder) {
  EXPECT_FALSE(WorldStack::create({}).ok());
  std::vector<CostMap> many(kMaxHypotheses + 1, CostMap::create(2, 2, 1.0, {}).value());
  EXPECT_EQ(WorldStack::create(many).error().kind, ErrorKind::TooLarge);
  auto a = CostMap::create(2, 2, 1.0, {}).value();
  auto b = CostMap::create(3, 3, 1.0, {5.0, 5.0, 0.0}).value();
  auto w = WorldStack::create({a, b}).value();
  EXPECT_EQ(w.size(), 2u);
  EXPECT_EQ(w.primary().width(), 2);
  EXPECT_TRUE(w.insideAny(6.0, 6.0));
  EXPECT_FALSE(w.insideAny(3.0, 3.0));
  EXPECT_EQ(w.newest(1).size(), 1u);
  EXPECT_NEAR(w.worldBounds().maxX, 8.0, 1e-12);
}

}  // namespace
}  // namespace hyposcope
