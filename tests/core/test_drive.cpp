// Closed-loop drives: the scripted flicker between two corridors (SH switches sides and the
// detector counts it), and every driven path collision-free in the ground truth unless the drive
// reports the collision.
#include <gtest/gtest.h>

#include <cmath>

#include "hyposcope/drive/drive.hpp"
#include "hyposcope/drive/drive_figure.hpp"
#include "hyposcope/drive/drive_scenario.hpp"
#include "planner_fixtures.hpp"

namespace hyposcope {
namespace {

using testing::blankMap;
using testing::fillBox;

// 40 x 30 m: outer walls, a central block from x 16 to 24 between a north and a south corridor.
CostMap corridors() {
  CostMap m = blankMap(40, 30);
  fillBox(m, 0, 0, 40, 3, kLethalCost);
  fillBox(m, 0, 27, 40, 30, kLethalCost);
  fillBox(m, 16, 11, 24, 19, kLethalCost);
  return m;
}

// The truth, with a phantom wall across one corridor that alternates every cycle: the south one
// on even cycles, the north one on odd cycles (a rock lethal in one frame, free in the next).
DriveWorld flickerWorld() {
  DriveWorld w;
  w.truth = corridors();
  w.perceive = [truth = w.truth](const Pose2&, int cycle) {
    CostMap m = truth;
    if (cycle % 2 == 0) fillBox(m, 19, 3, 21, 11, kLethalCost);
    else fillBox(m, 19, 19, 21, 27, kLethalCost);
    return m;
  };
  w.start = {4.0, 15.0, 0.0, 1.0};
  w.goal.x = 36.0;
  w.goal.y = 15.0;
  w.goal.positionTolerance = 2.0;
  w.planner.timeLimit = 0.0;
  return w;
}

void expectDrivenPathHonest(const DriveWorld& w, const DriveResult& r) {
  ASSERT_FALSE(r.executed.empty());
  for (std::size_t i = 0; i < r.executed.size(); ++i) {
    const auto& p = r.executed[i];
    const bool hit = footprintCollides(w.truth, w.vehicle, p.x, p.y, p.heading);
    if (r.outcome == DriveOutcome::Collision && i + 1 == r.executed.size()) {
      EXPECT_TRUE(hit) << "the reported collision is at the path's last pose";
    } else {
      EXPECT_FALSE(hit) << "pose " << i << " at (" << p.x << ", " << p.y << ") hits the truth unreported";
    }
  }
}

TEST(Drive, ShSwitchesSidesAroundAFlickeringObstacleAndTheDetectorCountsIt) {
  const DriveWorld w = flickerWorld();
  DriveConfig c;
  c.mode = Mode::SH;
  c.hypotheses = 1;
  c.timeCap = 60.0;
  const DriveResult r = runDrive(w, c);
  ASSERT_GE(r.cycles.size(), 3u);
  // The first two plans take opposite corridors: the central block lies between them.
  ASSERT_TRUE(r.cycles[1].compared);
  EXPECT_GE(r.cycles[1].vsPrevious.sideSwitches, 1);
  EXPECT_GE(r.sideSwitches, 1);
  EXPECT_GT(r.maxDeviation, 4.0);
  expectDrivenPathHonest(w, r);
}

TEST(Drive, TheFigureShowsEachShownCyclesMapPlanAndVehicle) {
  const DriveWorld w = flickerWorld();
  DriveConfig c;
  c.hypotheses = 1;
  c.timeCap = 10.0;
  c.keepMapsAt = {0, 1, 2};
  const DriveResult sh = runDrive(w, c);
  ASSERT_TRUE(sh.cycles.at(1).newestMap);
  EXPECT_FALSE(sh.cycles.at(3).newestMap) << "only the asked cycles keep their maps";
  EXPECT_FALSE(*sh.cycles[0].newestMap == *sh.cycles[1].newestMap) << "the phantom moved between the two";
  const std::vector<DriveFigureRun> runs{{Mode::SH, &sh}, {Mode::SH, &sh}};
  const std::vector<int> cycles{0, 1, 2};
  const Scene f = driveFigure(runs, cycles);
  ASSERT_EQ(f.panels.size(), 2u);
  EXPECT_EQ(f.legend.entries.size(), 3u);
  std::size_t maps = 0, plans = 0, vehicles = 0;
  for (const Layer& l : f.panels[0].layers) {
    maps += l.path.rfind("maps/", 0) == 0;
    plans += l.path.rfind("plans/", 0) == 0;
    vehicles += l.path.rfind("vehicle/", 0) == 0;
  }
  EXPECT_EQ(maps, 3u);
  EXPECT_EQ(plans, 3u);
  EXPECT_EQ(vehicles, 3u);
  const Bounds2 r = *f.panels[0].region;
  for (int k = 0; k < 3; ++k) {
    for (const auto& q : sh.cycles[static_cast<std::size_t>(k)].plan) EXPECT_TRUE(r.contains(q.x, q.y));
  }
}

TEST(Drive, EveryModeDrivesHonestlyAndReportsItsOutcome) {
  const DriveWorld w = flickerWorld();
  for (Mode m : {Mode::SH, Mode::VEH, Mode::GEGRH}) {
    DriveConfig c;
    c.mode = m;
    c.hypotheses = 2;
    c.timeCap = 60.0;
    const DriveResult r = runDrive(w, c);
    SCOPED_TRACE(std::string(modeName(m)) + ": " + r.message);
    expectDrivenPathHonest(w, r);
    EXPECT_EQ(r.collisions, r.outcome == DriveOutcome::Collision ? 1 : 0);
    EXPECT_LE(r.time, c.timeCap + 1.0 / c.cycleHz);
    if (r.outcome == DriveOutcome::Reached) {
      EXPECT_LE(std::hypot(r.executed.back().x - w.goal.x, r.executed.back().y - w.goal.y), w.goal.positionTolerance + 1e-3);
    }
    // From the second cycle VEH sees both corridors blocked in the union of its two maps: no plan
    // (it drives on along its first).
    if (m == Mode::VEH) {
      EXPECT_FALSE(hasSolution(r.cycles.at(1).status));
    }
  }
}

TEST(Drive, AStartInsideAnObstacleOfTheTruthIsACollisionAtOnce) {
  DriveWorld w = flickerWorld();
  w.perceive = [truth = corridors()](const Pose2&, int) { return truth; };
  w.truth = corridors();
  fillBox(w.truth, 5, 14, 7, 16, kLethalCost);  // a rock the maps never show, just ahead
  DriveConfig c;
  c.hypotheses = 1;
  const DriveResult r = runDrive(w, c);
  EXPECT_EQ(r.outcome, DriveOutcome::Collision) << r.message;
  EXPECT_EQ(r.collisions, 1);
  expectDrivenPathHonest(w, r);
}

// Seen in the debugger (docs/drives.md): in drive 17 of the bundled scenario a rock the newest
// map shows just ahead leaves GEGRH no primary trajectory from the start. It used to spend each
// cycle's 50 000 expansions evaluating goals it then dropped (time_limit_no_solution after ~800
// evaluations); the primary reroute from the start proves it at once, so the cycle ends no_path.
TEST(Drive, GegrhEndsAHopelessCycleAtOnceInsteadOfSpendingItsBudget) {
  auto scenario = readDriveScenario(std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/drives/demo_field.json");
  ASSERT_TRUE(scenario) << scenario.error().message;
  auto world = makeDriveWorld(*scenario, 17);
  ASSERT_TRUE(world) << world.error().message;
  DriveConfig c = scenario->config;
  c.mode = Mode::GEGRH;
  c.hypotheses = 3;
  c.timeCap = 6.0;
  const DriveResult r = runDrive(*world, c);
  std::size_t hopeless = 0;
  for (const DriveCycleRecord& rec : r.cycles) {
    SCOPED_TRACE("cycle " + std::to_string(rec.cycle));
    EXPECT_NE(rec.status, SolveStatus::TimeLimitNoSolution);
    if (rec.status == SolveStatus::NoPath) {
      ++hopeless;
      EXPECT_LT(rec.expansions, c.expansionsPerCycle / 4);
    }
  }
  EXPECT_GE(hopeless, 1u) << "the drive still meets its hopeless cycles";
}

}  // namespace
}  // namespace hyposcope
