// The limits of docs/limits.md, each at its value (accepted) and one past it (refused with a
// message, never a crash or an allocation of the refused size).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hyposcope/scene/scene.hpp"
#include "hyposcope/trace/trace.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/world/world_stack.hpp"
#include "temp_dir_test.hpp"

namespace hyposcope {
namespace {

TEST(Limits, MapSide) {
  EXPECT_TRUE(CostMap::create(static_cast<int>(kMaxMapSide), 1, 0.1, {}).ok());
  const auto past = CostMap::create(static_cast<int>(kMaxMapSide) + 1, 1, 0.1, {});
  ASSERT_FALSE(past.ok());
  EXPECT_EQ(past.error().kind, ErrorKind::TooLarge);
  EXPECT_NE(past.error().message.find("65537x1"), std::string::npos) << past.error().message;
}

TEST(Limits, MapCells) {
  // 16384 x 16384 is exactly 2^28 cells (256 MiB of costs).
  const auto at = CostMap::create(16384, 16384, 0.1, {});
  ASSERT_TRUE(at.ok()) << at.error().message;
  EXPECT_EQ(static_cast<std::int64_t>(at->width()) * at->height(), kMaxMapCells);
  const auto past = CostMap::create(16384, 16385, 0.1, {});
  ASSERT_FALSE(past.ok());
  EXPECT_EQ(past.error().kind, ErrorKind::TooLarge);
}

TEST(Limits, Hypotheses) {
  const CostMap map = CostMap::create(4, 4, 0.5, {}).value();
  EXPECT_TRUE(WorldStack::create(std::vector<CostMap>(kMaxHypotheses, map)).ok());
  const auto past = WorldStack::create(std::vector<CostMap>(kMaxHypotheses + 1, map));
  ASSERT_FALSE(past.ok());
  EXPECT_EQ(past.error().kind, ErrorKind::TooLarge);
}

TEST(Limits, ImageSide) {
  EXPECT_TRUE(checkImageSize(kMaxImageSide, 1).ok());
  EXPECT_TRUE(checkImageSize(1, kMaxImageSide).ok());
  EXPECT_EQ(checkImageSize(kMaxImageSide + 1, 1).error().kind, ErrorKind::TooLarge);
  EXPECT_EQ(checkImageSize(1, kMaxImageSide + 1).error().kind, ErrorKind::TooLarge);
}

class LimitsOnFiles : public testing::TempDirTest {
 protected:
  LimitsOnFiles() : TempDirTest("limits") {}
};

TEST_F(LimitsOnFiles, BookmarkName) {
  const auto file = dir_ / "t.hpstrace";
  std::filesystem::copy_file(HYPOSCOPE_SOURCE_DIR "/tests/data/traces/trace_v3.hpstrace", file);
  const std::size_t before = Trace::load(file)->origin().bookmarks.size();
  const std::string at(kTraceMaxBookmarkName, 'b');
  ASSERT_TRUE(appendTraceBookmark(file, at, 1).ok());
  const auto past = appendTraceBookmark(file, at + "b", 1);
  ASSERT_FALSE(past.ok());
  EXPECT_EQ(past.error().kind, ErrorKind::Invalid);
  const auto t = Trace::load(file);
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_EQ(t->origin().bookmarks.size(), before + 1);  // the long name kept whole, the longer one refused
  EXPECT_EQ(t->origin().bookmarks.back().name, at);
}

TEST_F(LimitsOnFiles, TraceFrame) {
  // {"x":"..."} is 8 bytes of JSON around the string: the metadata frame holds exactly the limit.
  const std::size_t fill = kTraceMaxFramePayload - 8;
  nlohmann::json meta{{"x", std::string(fill, 'm')}};
  ASSERT_EQ(meta.dump().size(), kTraceMaxFramePayload);
  {
    auto sink = TraceFileSink::create(dir_ / "at.hpstrace", meta);
    ASSERT_TRUE(sink.ok()) << sink.error().message;
    ASSERT_TRUE((*sink)->close().ok());
  }
  const auto back = Trace::load(dir_ / "at.hpstrace");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->metadata()["x"].get_ref<const std::string&>().size(), fill);

  meta["x"] = std::string(fill + 1, 'm');
  const auto past = TraceFileSink::create(dir_ / "past.hpstrace", meta);
  ASSERT_FALSE(past.ok());
  EXPECT_EQ(past.error().kind, ErrorKind::TooLarge);
}

}  // namespace
}  // namespace hyposcope
