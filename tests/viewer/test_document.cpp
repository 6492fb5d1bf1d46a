// The viewer's document on bad input: a damaged, truncated or newer-version trace, a file that is
// neither trace nor problem, a problem that fails to read or to plan, each gives a message and
// leaves what was open usable. And on good input: sample traces of every format version open,
// a problem plans live, bookmarks are kept in the trace file.
#include <gtest/gtest.h>

#include <fstream>

#include "document.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "viewer_fixtures.hpp"

namespace hyposcope::viewer {
namespace {

const std::filesystem::path kSource = HYPOSCOPE_SOURCE_DIR;
const std::filesystem::path kSample = kSource / "tests/data/traces/trace_v3.hpstrace";

std::vector<char> bytesOf(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void writeBytes(const std::filesystem::path& p, const std::vector<char>& b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(b.data(), static_cast<std::streamsize>(b.size()));
}

class DocumentTest : public ::testing::Test {
 protected:
  void SetUp() override { dir = testing::viewerTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name()); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  ViewerDocument doc() { return ViewerDocument(dir / "recent.txt"); }
  static bool hasError(const ViewerDocument& d, const std::string& word) {
    for (const auto& m : d.messages()) {
      if (m.level == Message::Level::Error && m.text.find(word) != std::string::npos) return true;
    }
    return false;
  }
  std::filesystem::path dir;
};

TEST_F(DocumentTest, EverySampleTraceVersionOpens) {
  ViewerDocument d = doc();
  for (const char* name : {"trace_v1.hpstrace", "trace_v2.hpstrace", "trace_v3.hpstrace"}) {
    ASSERT_TRUE(d.open(kSource / "tests/data/traces" / name)) << name;
    ASSERT_NE(d.session(), nullptr);
    EXPECT_GT(d.session()->size(), 0u);
    d.tick(0.0);
    EXPECT_NE(d.currentState(), nullptr);
    EXPECT_EQ(d.events.rowCount(), d.session()->size());
  }
  EXPECT_EQ(d.recent.items().size(), 3u);
  EXPECT_NE(d.recent.items().front().find("trace_v3"), std::string::npos);
}

TEST_F(DocumentTest, BadTracesGiveMessagesAndKeepTheOpenSession) {
  ViewerDocument d = doc();
  ASSERT_TRUE(d.open(kSample));
  const std::uint64_t size = d.session()->size();
  const auto good = bytesOf(kSample);

  auto newer = good;
  newer[8] = 99;  // the format version (bytes 8..11, little-endian)
  writeBytes(dir / "newer.hpstrace", newer);
  EXPECT_FALSE(d.open(dir / "newer.hpstrace"));
  EXPECT_TRUE(hasError(d, "newer.hpstrace"));

  writeBytes(dir / "magic_only.hpstrace", std::vector<char>(good.begin(), good.begin() + 8));
  EXPECT_FALSE(d.open(dir / "magic_only.hpstrace"));
  EXPECT_TRUE(hasError(d, "magic_only.hpstrace"));

  writeBytes(dir / "garbage.bin", std::vector<char>(300, '\x07'));
  EXPECT_FALSE(d.open(dir / "garbage.bin"));
  EXPECT_TRUE(hasError(d, "neither a hyposcope trace"));

  EXPECT_FALSE(d.open(dir / "missing.hpstrace"));
  EXPECT_TRUE(hasError(d, "cannot open"));
  EXPECT_FALSE(d.open(dir));
  EXPECT_TRUE(hasError(d, "is a folder"));

  // Still the first trace, still navigable.
  ASSERT_NE(d.session(), nullptr);
  EXPECT_EQ(d.session()->size(), size);
  EXPECT_TRUE(d.apply(Move::Next));
}

TEST_F(DocumentTest, BadDrivesGiveMessagesAndKeepTheOpenSession) {
  ViewerDocument d = doc();
  ASSERT_TRUE(d.open(kSample));
  const std::uint64_t size = d.session()->size();
  // A folder with a drive.json that is not one, one whose cycle traces are missing, no cycles.
  std::filesystem::create_directories(dir / "bad_drive");
  std::ofstream(dir / "bad_drive" / "drive.json") << "{\"format\": ";
  EXPECT_FALSE(d.open(dir / "bad_drive"));
  EXPECT_TRUE(hasError(d, "cannot open drive"));
  std::filesystem::create_directories(dir / "lost_traces");
  std::ofstream(dir / "lost_traces" / "drive.json")
      << R"({"format": "hyposcope-drive", "version": 1, "mode": "sh", "outcome": "reached", "cycles": [)"
      << R"({"cycle": 0, "time": 0, "state": [1, 2, 0, 0.5], "status": "optimal", "trace": "traces/c0000.hpstrace",)"
      << R"( "maps": []}]})";
  EXPECT_FALSE(d.open(dir / "lost_traces" / "drive.json"));
  EXPECT_TRUE(hasError(d, "c0000.hpstrace"));
  std::filesystem::create_directories(dir / "no_cycles");
  std::ofstream(dir / "no_cycles" / "drive.json")
      << R"({"format": "hyposcope-drive", "version": 1, "mode": "sh", "outcome": "reached", "cycles": []})";
  EXPECT_FALSE(d.open(dir / "no_cycles"));
  EXPECT_TRUE(hasError(d, "no cycles"));
  EXPECT_FALSE(d.selectCycle(1));
  EXPECT_NE(d.status.find("no drive is open"), std::string::npos) << d.status;
  // Still the first trace, still navigable.
  ASSERT_NE(d.session(), nullptr);
  EXPECT_EQ(d.session()->size(), size);
  EXPECT_EQ(d.drive(), nullptr);
  EXPECT_TRUE(d.apply(Move::Next));
}

TEST_F(DocumentTest, TruncatedAndCorruptedTracesOpenWhatIsLeftOrSayWhyNot) {
  const auto good = bytesOf(kSample);
  // Cut at many places, and flip bytes at many places: never a throw, always a session or a message.
  for (std::size_t cut = 12; cut < good.size(); cut += good.size() / 23) {
    ViewerDocument d = doc();
    writeBytes(dir / "cut.hpstrace", std::vector<char>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut)));
    const bool opened = d.open(dir / "cut.hpstrace");
    if (opened) {
      d.tick(0.0);
      d.apply(Move::Last);
      (void)d.currentState();
      (void)d.currentScene();
    } else {
      EXPECT_TRUE(hasError(d, "cut.hpstrace")) << "cut at " << cut;
    }
  }
  for (std::size_t at = 40; at < good.size(); at += good.size() / 17) {
    ViewerDocument d = doc();
    auto bad = good;
    for (std::size_t i = at; i < std::min(bad.size(), at + 16); ++i) bad[i] = static_cast<char>(bad[i] ^ 0x5a);
    writeBytes(dir / "flipped.hpstrace", bad);
    if (d.open(dir / "flipped.hpstrace")) {
      d.tick(0.0);
      d.apply(Move::Last);
      (void)d.currentState();
    } else {
      EXPECT_TRUE(hasError(d, "flipped.hpstrace")) << "flipped at " << at;
    }
  }
}

TEST_F(DocumentTest, ProblemsThatFailToReadOrPlanSaySo) {
  ViewerDocument d = doc();
  writeBytes(dir / "broken.json", {'{', '"', 'f', 'o'});
  EXPECT_FALSE(d.open(dir / "broken.json"));
  EXPECT_TRUE(hasError(d, "cannot read problem"));

  // A goal outside every map: read fine, refused by the planner (or by the reader's check).
  std::ifstream in(kSource / "datasets/demo/demo-d00_c02.json");
  nlohmann::json doc = nlohmann::json::parse(in);
  doc["goal"]["x"] = 5000.0;
  std::ofstream(dir / "demo-d00_c02.json") << doc.dump();
  std::filesystem::create_symlink(kSource / "datasets/demo/maps", dir / "maps");
  const bool planning = d.open(dir / "demo-d00_c02.json");
  for (int i = 0; i < 200 && d.session() && d.session()->status().growing; ++i) {
    d.session()->wait(std::chrono::milliseconds(50));
    d.tick(0.05);
  }
  d.tick(0.0);
  EXPECT_TRUE(hasError(d, "demo-d00_c02")) << (planning ? "planned" : "refused");
  // The viewer stays usable: the next open works.
  EXPECT_TRUE(d.open(kSample));
}

TEST_F(DocumentTest, PlansLiveFollowsTheGrowingTraceAndBookmarksPersist) {
  ViewerDocument d = doc();
  ASSERT_TRUE(d.open(kSource / "datasets/demo/demo-d00_c02.json", Mode::GEGRH));
  ASSERT_NE(d.session(), nullptr);
  EXPECT_TRUE(d.state.selection.followLive);
  std::uint64_t seenBefore = 0;
  while (d.session()->status().growing) {
    d.session()->wait(std::chrono::milliseconds(20));
    d.tick(0.02);
    if (d.session()->size() > 0) {
      EXPECT_EQ(d.current(), d.session()->size() - 1);
    }
    seenBefore = d.session()->size();
  }
  d.tick(0.0);
  EXPECT_EQ(d.session()->mode(), Mode::GEGRH);
  EXPECT_GE(d.session()->size(), seenBefore);
  EXPECT_EQ(d.events.rowCount(), d.session()->size());
  ASSERT_TRUE(d.currentScene().ok());
  // While the event moves the map draws the coarse scene: the same layers, fewer segments.
  auto segments = [](const Scene& scene) {
    std::size_t n = 0;
    for (const Panel& panel : scene.panels) {
      for (const Layer& l : panel.layers) {
        if (const auto* lines = std::get_if<PolylineLayer>(&l.content)) n += lines->segmentCount();
      }
    }
    return n;
  };
  const std::size_t fine = segments(**d.currentScene());
  const std::uint64_t version = d.sceneVersion();
  const auto coarse = d.currentScene(true);
  ASSERT_TRUE(coarse.ok());
  EXPECT_GT(d.sceneVersion(), version);
  EXPECT_LT(segments(**coarse), fine);
  EXPECT_GT(segments(**coarse), fine / 10);
  EXPECT_EQ((*coarse)->panels.size(), (*d.currentScene())->panels.size());
  const std::uint64_t unchanged = d.sceneVersion();
  (void)d.currentScene(true);
  EXPECT_EQ(d.sceneVersion(), unchanged) << "the same event and options: nothing built";
  // Run to the first graph revision from the start, as a person would with R.
  d.perform(Action::First);
  d.perform(Action::NextRevision);
  if (d.session()->trace().count(EventKind::GraphRevised) > 0) {
    EXPECT_TRUE(std::holds_alternative<GraphRevised>(d.session()->trace().at(d.current()).payload));
  } else {
    EXPECT_NE(d.status.find("no graph_revised"), std::string::npos) << d.status;
  }
  // Bookmarks of a trace file are written into it and read back on the next open.
  const auto file = dir / "bookmarked.hpstrace";
  std::filesystem::copy_file(kSample, file);
  ASSERT_TRUE(d.open(file));
  d.moveTo(7);
  EXPECT_TRUE(d.setBookmark("seven"));
  ViewerDocument again = doc();
  ASSERT_TRUE(again.open(file));
  EXPECT_EQ(again.session()->bookmark("seven"), 7u);
}

TEST_F(DocumentTest, ActionsMoveSelectAndToggle) {
  ViewerDocument d = doc();
  ASSERT_TRUE(d.open(kSample));
  d.perform(Action::Last);
  const std::uint64_t last = d.current();
  d.perform(Action::First);
  EXPECT_EQ(d.current(), 0u);
  d.perform(Action::NextEvent);
  EXPECT_EQ(d.current(), 1u);
  d.perform(Action::PageForward);
  EXPECT_EQ(d.current(), std::min<std::uint64_t>(last, 1001));
  d.perform(Action::ToggleNodeBreakpoint);
  EXPECT_NE(d.status.find("select a node first"), std::string::npos);
  d.select(0, 0);
  d.perform(Action::ToggleNodeBreakpoint);
  EXPECT_TRUE(d.breakpoints.hasNode(0, 0));
  d.perform(Action::ClearSelection);
  EXPECT_FALSE(d.state.selection.node);
  d.perform(Action::ToggleOverlay);
  EXPECT_TRUE(d.arrangement.overlay);
  d.perform(Action::ShowPanel2);
  EXPECT_EQ(d.arrangement.only, 1u);
  d.perform(Action::ShowAllPanels);
  EXPECT_FALSE(d.arrangement.only);
  d.perform(Action::Help);
  EXPECT_TRUE(d.state.windows.help);
  EXPECT_FALSE(d.addBreakpoint("f>>3"));
  EXPECT_TRUE(hasError(d, "breakpoint"));
  EXPECT_TRUE(d.addBreakpoint("kind:solution_improved"));
  d.perform(Action::First);
  d.perform(Action::PlayPause);
  EXPECT_TRUE(d.playback.playing());
  for (int i = 0; i < 10000 && d.playback.playing(); ++i) d.tick(1.0 / 60.0);
  EXPECT_FALSE(d.playback.playing());
}

}  // namespace
}  // namespace hyposcope::viewer
