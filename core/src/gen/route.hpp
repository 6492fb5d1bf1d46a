// Routes through a grid ground truth for the importers: where a vehicle fits (clearance from a
// distance transform), and shortest paths between drivable cells that keep away from obstacles.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drive.hpp"
#include "hyposcope/world/cost_map.hpp"

namespace hyposcope::gen {

class DrivableGrid {
 public:
  // Obstacles are lethal and unknown cells and everything beyond the grid's edge. `needed` is the
  // clearance in metres (obstacle edge to cell centre) a cell needs to be drivable.
  [[nodiscard]] static DrivableGrid build(const CostMap& truth, double needed);

  [[nodiscard]] const CostMap& truth() const { return *truth_; }
  [[nodiscard]] double clearance(int cx, int cy) const;  // m, 0 on obstacles
  [[nodiscard]] bool drivable(int cx, int cy) const;
  [[nodiscard]] int component(int cx, int cy) const;  // -1 when not drivable
  [[nodiscard]] int largestComponent() const { return largest_; }
  [[nodiscard]] std::size_t drivableCount() const { return drivableCount_; }
  [[nodiscard]] double needed() const { return needed_; }

  // Shortest path (8-neighbour, no corner cutting) from `from` to `to`, the step cost raised near
  // obstacles so routes keep to the middle of passages. nullopt when not connected.
  [[nodiscard]] std::optional<std::vector<CellIndex>> shortestPath(CellIndex from,
                                                                   CellIndex to) const;
  // The drivable cell farthest (by the same cost) from `from`, and the path to it.
  [[nodiscard]] std::vector<CellIndex> pathToFarthest(CellIndex from) const;
  // A drivable cell of the largest component chosen by the seed.
  [[nodiscard]] std::optional<CellIndex> randomCell(std::uint64_t seed) const;

  // Cell path -> world polyline, smoothed over +-1 m and resampled every 0.5 m.
  [[nodiscard]] Route toRoute(const std::vector<CellIndex>& cells) const;

 private:
  [[nodiscard]] double stepFactor(std::size_t i) const;
  // Dijkstra from `from`; stops at `to` when given. Returns the cost of every cell and parents.
  void search(CellIndex from, std::optional<CellIndex> to, std::vector<double>& cost,
              std::vector<std::int32_t>& parent) const;

  const CostMap* truth_ = nullptr;
  double needed_ = 0.0;
  std::vector<float> clearance_;
  std::vector<std::int32_t> component_;
  int largest_ = -1;
  std::size_t drivableCount_ = 0;
};

}  // namespace hyposcope::gen
