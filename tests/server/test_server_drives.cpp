// Recorded drives on the server: --drives lists them, a drive's index names every cycle's trace,
// each cycle's search is served by the trace routes, the playback picture is an SVG of the cycle,
// and bad ids, cycles and folders are clear errors.
#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "server_fixture.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;

class ServerDrives : public testing::ServerTest {
 protected:
  void SetUp() override {
    autoStart_ = false;
    ServerTest::SetUp();
    const auto rec = testing::runCli("drive " + (fs::path(HYPOSCOPE_SOURCE_DIR) / "tests/data/drives/block.json").string() +
                                     " --mode gegrh --hypotheses 2 --quiet --out " + (dir_ / "drives" / "block").string());
    ASSERT_TRUE(rec.code == 0 || rec.code == 3) << rec.out;
    options_.driveDirs = {dir_ / "drives"};
    start();
  }
};

TEST_F(ServerDrives, ADrivesCyclesAreTracesAndItsPlaybackIsAPicture) {
  const auto list = testing::jsonOf(client_->Get("/api/v1/drives"));
  ASSERT_TRUE(list.is_array()) << list;
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["id"], "block");
  EXPECT_EQ(list[0]["mode"], "gegrh");
  const auto index = testing::jsonOf(client_->Get("/api/v1/drives/block"));
  ASSERT_TRUE(index.is_object()) << index;
  const auto& cycles = index["cycle_list"];
  ASSERT_GE(cycles.size(), 3u);
  ASSERT_EQ(cycles.size(), index["cycles"].get<std::size_t>());
  EXPECT_EQ(cycles[2]["trace"], "block.c0002");
  // Cycle 2's search through the trace routes: its state and a snapshot.
  const auto info = testing::jsonOf(client_->Get("/api/v1/traces/block.c0002"));
  ASSERT_TRUE(info.is_object()) << info;
  EXPECT_GT(info["events"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(info["source"], "drive");
  auto state = client_->Get("/api/v1/traces/block.c0002/state?step=0");
  ASSERT_TRUE(state);
  EXPECT_EQ(state->status, 200) << state->body;
  auto svg = client_->Get("/api/v1/drives/block/cycles/2/playback.svg?width=400");
  ASSERT_TRUE(svg);
  ASSERT_EQ(svg->status, 200) << svg->body;
  EXPECT_EQ(svg->get_header_value("Content-Type"), "image/svg+xml");
  EXPECT_NE(svg->body.find("<svg"), std::string::npos);
  EXPECT_NE(svg->body.find("cycle 2 of"), std::string::npos) << "the panel's title names the cycle";
  EXPECT_NE(svg->body.find("<image"), std::string::npos) << "the truth and the newest map are drawn";
  // The trace list marks the cycles as the drive's.
  const auto traces = testing::jsonOf(client_->Get("/api/v1/traces"));
  std::size_t fromDrive = 0;
  for (const auto& t : traces["traces"]) fromDrive += t["source"] == "drive";
  EXPECT_EQ(fromDrive, cycles.size());
}

TEST_F(ServerDrives, UnknownDrivesAndCyclesAreNotFoundAndBadQueriesRefused) {
  auto r = client_->Get("/api/v1/drives/nope");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  EXPECT_EQ(testing::errorParameter(r), "drive");
  r = client_->Get("/api/v1/drives/block/cycles/99999/playback.svg");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  EXPECT_EQ(testing::errorParameter(r), "cycle");
  r = client_->Get("/api/v1/drives/block/cycles/x/playback.svg");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  r = client_->Get("/api/v1/drives/block?cycle=2");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  r = client_->Get("/api/v1/drives/block/cycles/1/playback.svg?width=abc");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(testing::errorParameter(r), "width");
}

class ServerDriveFolders : public testing::TempDirTest {
 protected:
  ServerDriveFolders() : TempDirTest("server_drives") {}
};

TEST_F(ServerDriveFolders, AFolderWithoutDrivesStopsTheStartNamingIt) {
  server::ServerOptions o;
  o.port = 0;
  o.dataDirs = {fs::path(HYPOSCOPE_SOURCE_DIR) / "datasets" / "demo"};
  o.tracesDir = dir_ / "traces";
  o.driveDirs = {dir_};
  auto s = server::InspectionServer::create(o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("no drive.json"), std::string::npos) << s.error().message;
  o.driveDirs = {dir_ / "missing"};
  auto m = server::InspectionServer::create(o);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("not a folder"), std::string::npos) << m.error().message;
}

}  // namespace
}  // namespace hyposcope
