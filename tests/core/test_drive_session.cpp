// The cycle axis: a drive recorded by `hyposcope drive --out` reads back with every cycle's trace,
// maps and plan; each cycle opens as a debugging session; the event carries across cycles; the
// playback picture shows the truth, the newest map, the path driven so far, the plan and the
// vehicle; bad drive files are errors naming the file and the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "drive_fixtures.hpp"
#include "temp_dir_test.hpp"
#include "hyposcope/session/drive_session.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;

const Layer* layerNamed(const Panel& p, const std::string& path) { return p.findLayer(path); }

std::size_t segments(const Layer* l) {
  if (!l) return 0;
  const auto* line = std::get_if<PolylineLayer>(&l->content);
  return line ? line->segmentCount() : 0;
}

class DriveSessionTest : public testing::TempDirTest {
 protected:
  DriveSessionTest() : TempDirTest("drive_session") {}
  // One recorded GEGRH drive of the block scenario, shared by the tests of this suite.
  static void SetUpTestSuite() {
    dir_s = fs::temp_directory_path() / ("hyposcope_drive_session_" + std::to_string(::getpid()));
    fs::create_directories(dir_s);
    const auto run = testing::runCli("drive " + testing::blockScenario().string() + " --mode gegrh --hypotheses 2 --quiet --out " +
                                     (dir_s / "rec").string());
    recordOut = run.out;
    recordCode = run.code;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_s); }
  static fs::path recorded() { return dir_s / "rec"; }

  static inline fs::path dir_s;
  static inline std::string recordOut;
  static inline int recordCode = -1;
};

TEST_F(DriveSessionTest, ARecordedDriveReadsBackWithEveryCyclesTraceMapsAndPlan) {
  ASSERT_TRUE(recordCode == 0 || recordCode == 3) << recordOut;
  auto r = readDriveRecord(recorded());
  ASSERT_TRUE(r) << r.error().message;
  const auto j = nlohmann::json::parse(testing::slurp(recorded() / kDriveRecordFile));
  ASSERT_EQ(r->cycles.size(), j.at("cycles").size());
  ASSERT_GE(r->cycles.size(), 3u) << recordOut;
  EXPECT_EQ(r->mode, Mode::GEGRH);
  EXPECT_EQ(r->hypotheses, 2);
  ASSERT_TRUE(r->truthMap);
  EXPECT_TRUE(fs::is_regular_file(*r->truthMap));
  ASSERT_TRUE(r->goal);
  EXPECT_DOUBLE_EQ(r->goal->x, 35.0);
  EXPECT_FALSE(r->executed.empty());
  std::size_t withPlan = 0;
  for (std::size_t i = 0; i < r->cycles.size(); ++i) {
    const RecordedCycle& c = r->cycles[i];
    EXPECT_EQ(c.cycle, static_cast<int>(i));
    EXPECT_TRUE(fs::is_regular_file(c.trace)) << c.trace;
    ASSERT_FALSE(c.maps.empty());
    EXPECT_LE(c.maps.size(), 2u);
    for (const auto& m : c.maps) EXPECT_TRUE(fs::is_regular_file(m)) << m;
    withPlan += c.plan.empty() ? 0 : 1;
  }
  EXPECT_GT(withPlan, 0u);
}

TEST_F(DriveSessionTest, EachCycleOpensAsADebuggingSessionAndTheEventCarriesAcross) {
  auto d = DriveSession::open(recorded());
  ASSERT_TRUE(d) << d.error().message;
  auto first = d->openCycle(0);
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_GT(first->size(), 0u);
  EXPECT_NE(first->problem(), nullptr) << "the cycle's problem is found from its trace";
  EXPECT_EQ(first->mode(), Mode::GEGRH);
  // Every cycle's maps are the ones it planned over (older maps held in the newest one's frame),
  // so every cycle's problem is found and checked against the trace's map hashes.
  for (std::size_t i = 0; i < d->cycleCount(); ++i) {
    auto c = d->openCycle(i);
    ASSERT_TRUE(c) << c.error().message;
    EXPECT_NE(c->problem(), nullptr) << "cycle " << i << ": " << (c->problemError() ? c->problemError()->message : "");
    if (i > 0) {
      EXPECT_EQ(c->hypothesisCount(), 2u) << "cycle " << i;
    }
  }
  EXPECT_EQ(d->cycleOfTrace(d->record().cycles.back().trace), d->cycleCount() - 1);
  EXPECT_FALSE(d->openCycle(d->cycleCount()));
  EXPECT_EQ(DriveSession::carryEvent(40233, 50000), 40233u);
  EXPECT_EQ(DriveSession::carryEvent(40233, 1000), 999u);
  EXPECT_EQ(DriveSession::carryEvent(5, 0), 0u);
}

TEST_F(DriveSessionTest, ThePlaybackShowsTruthNewestMapDrivenPathPlanAndVehicle) {
  auto d = DriveSession::open(recorded());
  ASSERT_TRUE(d) << d.error().message;
  std::size_t lastDriven = 0;
  for (std::size_t i : {std::size_t{1}, d->cycleCount() - 1}) {
    std::string missing;
    auto s = d->playbackScene(i, &missing);
    ASSERT_TRUE(s) << s.error().message;
    EXPECT_TRUE(missing.empty()) << missing;
    ASSERT_EQ(s->panels.size(), 1u);
    const Panel& p = s->panels.front();
    ASSERT_NE(layerNamed(p, "drive/truth"), nullptr);
    ASSERT_NE(layerNamed(p, "drive/newest_map"), nullptr);
    const auto* marks = std::get_if<PointLayer>(&layerNamed(p, "drive/vehicle")->content);
    ASSERT_NE(marks, nullptr);
    ASSERT_EQ(marks->markers.size(), 2u);  // goal and vehicle
    const StartState& at = d->record().cycles[i].state;
    EXPECT_NEAR(marks->markers.back().position.x, at.x, 1e-6);
    EXPECT_EQ(segments(layerNamed(p, "drive/plan")) > 0, !d->record().cycles[i].plan.empty());
    const std::size_t driven = segments(layerNamed(p, "drive/driven"));
    EXPECT_GT(driven, lastDriven) << "the driven path grows with the cycle";
    lastDriven = driven;
  }
  EXPECT_FALSE(d->playbackScene(d->cycleCount()));
}

TEST_F(DriveSessionTest, BadDriveFilesAreErrorsNamingTheFileAndTheField) {
  auto missing = readDriveRecord(dir_ / "none");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("none"), std::string::npos);
  auto j = nlohmann::json::parse(testing::slurp(recorded() / kDriveRecordFile));
  auto writeVariant = [&](const nlohmann::json& v) {
    const fs::path f = write("drive.json", v.dump());
    return readDriveRecord(f);
  };
  nlohmann::json other = j;
  other["format"] = "hyposcope-bench";
  EXPECT_EQ(writeVariant(other).error().kind, ErrorKind::Version);
  nlohmann::json badPlan = j;
  badPlan["cycles"][1]["plan"] = nlohmann::json::array({nlohmann::json::array({1, 2})});
  auto bp = writeVariant(badPlan);
  ASSERT_FALSE(bp);
  EXPECT_NE(bp.error().message.find("cycles[1].plan"), std::string::npos) << bp.error().message;
  nlohmann::json noState = j;
  noState["cycles"][0].erase("state");
  auto ns = writeVariant(noState);
  ASSERT_FALSE(ns);
  EXPECT_NE(ns.error().message.find("cycles[0].state: missing"), std::string::npos) << ns.error().message;
  nlohmann::json badMode = j;
  badMode["mode"] = "fast";
  EXPECT_FALSE(writeVariant(badMode));
  nlohmann::json noCycles = j;
  noCycles.erase("cycles");
  auto nc = writeVariant(noCycles);
  ASSERT_FALSE(nc);
  EXPECT_NE(nc.error().message.find("cycles"), std::string::npos);
  // A drive recorded before the truth was kept plays back without it.
  nlohmann::json old = j;
  old.erase("truth_map");
  for (auto& c : old["cycles"]) c["maps"] = nlohmann::json::array();
  write("drive.json", old.dump());
  auto d = DriveSession::open(dir_ / "drive.json");
  ASSERT_TRUE(d) << d.error().message;
  auto s = d->playbackScene(0);
  ASSERT_TRUE(s);
  EXPECT_EQ(layerNamed(s->panels.front(), "drive/truth"), nullptr);
}

}  // namespace
}  // namespace hyposcope
