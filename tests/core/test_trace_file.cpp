// The trace file: write with TraceFileSink, read back and compare every event; multiple chunks,
// compressed and raw; random access; bookmarks appended without rewriting chunks; typed refusals
// (newer version, bad magic, damaged chunk); the committed sample of every format version; the
// Trace model's summaries; and the zstd measurement quoted in docs/trace_format.md.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <regex>
#include <set>

#include "hyposcope/trace/trace.hpp"
#include "hyposcope/trace/trace_codec.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "trace_fixtures.hpp"

namespace hyposcope {
namespace {

using namespace hyposcope::testing;
namespace fs = std::filesystem;

const nlohmann::json kMeta = {{"problem", {{"name", "unit"}}}, {"mode", "gegrh"}, {"answer", 42}};

fs::path writeTrace(const std::string& name, const std::vector<Event>& events, TraceWriteOptions options = {},
                    const nlohmann::json& meta = kMeta) {
  const auto path = tempTracePath(name);
  auto sink = TraceFileSink::create(path, meta, options);
  EXPECT_TRUE(sink.ok()) << sink.error().describe();
  for (const Event& e : events) (*sink)->record(e);
  EXPECT_TRUE((*sink)->close().ok());
  return path;
}

std::vector<Event> readAllOrFail(const fs::path& path) {
  auto file = TraceFile::open(path);
  EXPECT_TRUE(file.ok()) << file.error().describe();
  if (!file) return {};
  EXPECT_FALSE(file->recovered()) << file->recoveryMessage();
  auto events = file->readAll();
  EXPECT_TRUE(events.ok()) << events.error().describe();
  return events ? *events : std::vector<Event>{};
}

TEST(TraceFile, EveryKindRoundTripsAcrossSeveralChunks) {
  const auto events = allKindsEvents();
  const auto path = writeTrace("every_kind", events, TraceWriteOptions{5});
  auto file = TraceFile::open(path);
  ASSERT_TRUE(file.ok()) << file.error().describe();
  EXPECT_EQ(file->formatVersion(), kTraceFormatVersion);
  EXPECT_EQ(file->metadata(), kMeta);
  EXPECT_NE(file->writer().find("hyposcope"), std::string::npos);
  EXPECT_EQ(file->eventCount(), events.size());
  EXPECT_EQ(file->chunks().size(), (events.size() + 4) / 5);
  for (std::uint64_t c : file->kindCounts()) EXPECT_GE(c, 1u);
  EXPECT_EQ(firstDifference(events, readAllOrFail(path)), -1);
}

TEST(TraceFile, CompressedAndRawChunksReadTheSame) {
  SyntheticSearch search(11);
  const auto events = search.run(30000);
  const auto zstdPath = writeTrace("zstd", events, TraceWriteOptions{4096, 1u << 20, true});
  const auto rawPath = writeTrace("raw", events);
  auto z = TraceFile::open(zstdPath);
  auto r = TraceFile::open(rawPath);
  ASSERT_TRUE(z.ok() && r.ok());
  ASSERT_GT(z->chunks().size(), 3u);
  for (const auto& c : z->chunks()) {
    EXPECT_EQ(c.codec, TraceCodec::Zstd);
    EXPECT_LT(c.storedSize, c.rawSize);
  }
  for (const auto& c : r->chunks()) EXPECT_EQ(c.codec, TraceCodec::Raw);
  EXPECT_LT(fs::file_size(zstdPath), fs::file_size(rawPath) * 3 / 4);
  EXPECT_EQ(firstDifference(events, readAllOrFail(zstdPath)), -1);
  EXPECT_EQ(firstDifference(events, readAllOrFail(rawPath)), -1);
}

TEST(TraceFile, TinyChunksStayRawWhenZstdDoesNotPay) {
  const auto events = allKindsEvents();
  const auto path = writeTrace("tiny", events, TraceWriteOptions{1, 0, true});
  auto file = TraceFile::open(path);
  ASSERT_TRUE(file.ok());
  ASSERT_EQ(file->chunks().size(), events.size());
  int raw = 0;
  for (const auto& c : file->chunks()) raw += c.codec == TraceCodec::Raw ? 1 : 0;
  EXPECT_GT(raw, 0);
  EXPECT_EQ(firstDifference(events, readAllOrFail(path)), -1);
}

// Raw chunks close before a record that would take them past the next multiple of chunkBytes in
// the file and are padded with zeros to end exactly there, so every chunk after the first starts
// on a boundary; chunks closed by the event count (and the last one) are not padded.
TEST(TraceFile, ChunksAlsoCloseAtTheByteLimit) {
  SyntheticSearch search(3);
  const auto events = search.run(5000);
  const auto path = writeTrace("bytes", events, TraceWriteOptions{100000, 8192});
  auto file = TraceFile::open(path);
  ASSERT_TRUE(file.ok());
  const auto& chunks = file->chunks();
  ASSERT_GT(chunks.size(), 5u);
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    const std::uint64_t end = chunks[i].offset + kTraceFrameHeaderSize + chunks[i].storedSize;
    EXPECT_LE(chunks[i].rawSize + kTraceFrameHeaderSize, 8192u + 2048u) << i;
    if (i + 1 < chunks.size()) {
      EXPECT_EQ(end % 8192, 0u) << i;
      EXPECT_EQ(end, chunks[i + 1].offset) << i;
    }
  }
  EXPECT_EQ(firstDifference(events, readAllOrFail(path)), -1);
  // A chunk closed by the event count is not padded; the next one realigns.
  const auto mixed = writeTrace("bytes_mixed", events, TraceWriteOptions{300, 8192});
  auto m = TraceFile::open(mixed);
  ASSERT_TRUE(m.ok());
  int aligned = 0, counted = 0;
  for (const auto& c : m->chunks()) {
    const bool full = c.eventCount == 300;
    counted += full ? 1 : 0;
    aligned += (c.offset + kTraceFrameHeaderSize + c.storedSize) % 8192 == 0 ? 1 : 0;
  }
  EXPECT_GT(counted, 0);
  EXPECT_GT(aligned, 0);
  EXPECT_EQ(firstDifference(events, readAllOrFail(mixed)), -1);
  // Compressed chunks are not padded (their stored size varies anyway).
  const auto z = writeTrace("bytes_zstd", events, TraceWriteOptions{100000, 8192, true});
  EXPECT_EQ(firstDifference(events, readAllOrFail(z)), -1);
}

TEST(TraceFile, RandomAccessReadsAnyRange) {
  SyntheticSearch search(5);
  const auto events = search.run(3000);
  const auto path = writeTrace("ranges", events, TraceWriteOptions{256});
  auto file = TraceFile::open(path);
  ASSERT_TRUE(file.ok());
  for (auto [from, to] : std::vector<std::pair<std::uint64_t, std::uint64_t>>{
           {0, 1}, {255, 257}, {256, 512}, {100, 2999}, {2990, 99999}, {700, 700}, {5000, 6000}}) {
    auto got = file->readEvents(from, to);
    ASSERT_TRUE(got.ok()) << got.error().describe();
    const auto hi = std::min<std::uint64_t>(to, events.size());
    const std::vector<Event> want(events.begin() + static_cast<long>(std::min<std::uint64_t>(from, hi)),
                                  events.begin() + static_cast<long>(hi));
    EXPECT_EQ(firstDifference(want, *got), -1) << from << ".." << to;
  }
  EXPECT_EQ(file->readChunk(file->chunks().size()).error().kind, ErrorKind::Invalid);
  auto c3 = file->readChunk(3);
  ASSERT_TRUE(c3.ok());
  EXPECT_EQ(c3->front().seq, file->chunks()[3].firstSeq);
}

TEST(TraceFile, BookmarksAppendWithoutRewritingChunks) {
  SyntheticSearch search(8);
  const auto events = search.run(2000);
  const auto path = writeTrace("bookmarks", events, TraceWriteOptions{512});
  const auto before = readBytes(path);
  ASSERT_TRUE(appendTraceBookmark(path, "first solution", 1200).ok());
  ASSERT_TRUE(appendTraceBookmark(path, "reroute", 40).ok());
  ASSERT_TRUE(appendTraceBookmark(path, "first solution", 1300).ok());  // moves
  const auto after = readBytes(path);
  ASSERT_GT(after.size(), before.size());
  EXPECT_TRUE(std::equal(before.begin(), before.end(), after.begin())) << "the old bytes must stay untouched";
  auto file = TraceFile::open(path);
  ASSERT_TRUE(file.ok());
  EXPECT_FALSE(file->recovered());
  const std::vector<TraceBookmark> want{{"first solution", 1300}, {"reroute", 40}};
  EXPECT_EQ(file->bookmarks(), want);
  EXPECT_EQ(firstDifference(events, readAllOrFail(path)), -1);

  EXPECT_EQ(appendTraceBookmark(path, "late", events.size()).error().kind, ErrorKind::Invalid);
  EXPECT_EQ(appendTraceBookmark(path, "", 1).error().kind, ErrorKind::Invalid);
  EXPECT_EQ(appendTraceBookmark(tempTracePath("absent"), "x", 1).error().kind, ErrorKind::Io);
}

TEST(TraceFile, BookmarkOnARecoveredFileWritesAFooterFirst) {
  SyntheticSearch search(9);
  const auto events = search.run(2000);
  const auto path = writeTrace("recover_bookmark", events, TraceWriteOptions{256});
  auto bytes = readBytes(path);
  auto file = TraceFile::open(path);
  ASSERT_TRUE(file.ok());
  const auto footerStart = file->chunks().back().offset + kTraceFrameHeaderSize + file->chunks().back().storedSize;
  bytes.resize(footerStart + 10);  // footer cut
  writeBytes(path, bytes);
  auto cut = TraceFile::open(path);
  ASSERT_TRUE(cut.ok());
  ASSERT_TRUE(cut->recovered());
  ASSERT_TRUE(appendTraceBookmark(path, "here", 7).ok());
  auto fixed = TraceFile::open(path);
  ASSERT_TRUE(fixed.ok());
  EXPECT_FALSE(fixed->recovered()) << fixed->recoveryMessage();
  EXPECT_EQ(fixed->bookmarks(), (std::vector<TraceBookmark>{{"here", 7}}));
  EXPECT_EQ(firstDifference(events, *fixed->readAll()), -1);
}

TEST(TraceFile, RefusesNewerAndUnknownVersionsNamingThem) {
  const auto path = writeTrace("version", allKindsEvents());
  auto bytes = readBytes(path);
  bytes[8] = 4;  // format version, little-endian u32 at offset 8
  auto r = TraceFile::openBytes(bytes, "v4");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Version);
  EXPECT_NE(r.error().message.find("format version 4 is newer"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("versions 1 to 3"), std::string::npos) << r.error().message;
  bytes[8] = 0;
  EXPECT_EQ(TraceFile::openBytes(bytes).error().kind, ErrorKind::Version);
}

TEST(TraceFile, RefusesNonTracesAndMissingFiles) {
  EXPECT_EQ(TraceFile::open(tempTracePath("missing")).error().kind, ErrorKind::Io);
  EXPECT_EQ(TraceFile::openBytes({'P', 'N', 'G', 0, 0, 0, 0, 0, 0}).error().kind, ErrorKind::Parse);
  EXPECT_EQ(TraceFile::openBytes({}).error().kind, ErrorKind::Parse);
  EXPECT_EQ(TraceFile::openBytes({'H', 'P', 'S'}).error().kind, ErrorKind::Corrupt);
  EXPECT_EQ(TraceFileSink::create("/nonexistent-dir/x.hpstrace", kMeta).error().kind, ErrorKind::Io);
}

TEST(TraceFile, DamagedChunkIsCorruptAndNamesItsOffset) {
  SyntheticSearch search(4);
  const auto events = search.run(2000);
  const auto path = writeTrace("damaged", events, TraceWriteOptions{256});
  auto file = TraceFile::open(path);
  ASSERT_TRUE(file.ok());
  const TraceChunkInfo c = file->chunks()[2];
  auto bytes = readBytes(path);
  bytes[c.offset + kTraceFrameHeaderSize + c.storedSize / 2] ^= 0x10;
  writeBytes(path, bytes);
  auto damaged = TraceFile::open(path);
  ASSERT_TRUE(damaged.ok());
  EXPECT_TRUE(damaged->readChunk(1).ok());
  auto bad = damaged->readChunk(2);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind, ErrorKind::Corrupt);
  EXPECT_NE(bad.error().message.find("offset " + std::to_string(c.offset)), std::string::npos) << bad.error().message;
  auto trace = Trace::load(path);
  ASSERT_FALSE(trace.ok());
  EXPECT_EQ(trace.error().kind, ErrorKind::Corrupt);
}

TEST(TraceFile, DamagedFooterFallsBackToScanning) {
  SyntheticSearch search(6);
  const auto events = search.run(2000);
  const auto path = writeTrace("footer", events, TraceWriteOptions{256});
  auto bytes = readBytes(path);
  bytes[bytes.size() - kTraceTrailerSize - 5] ^= 0x01;  // inside the footer payload
  auto file = TraceFile::openBytes(bytes, "footer");
  ASSERT_TRUE(file.ok()) << file.error().describe();
  EXPECT_TRUE(file->recovered());
  EXPECT_NE(file->recoveryMessage().find("footer unusable"), std::string::npos) << file->recoveryMessage();
  EXPECT_EQ(firstDifference(events, *file->readAll()), -1);
}

// Every committed sample tests/data/traces/trace_v<N>.hpstrace must keep loading, and the current
// version must have one. HYPOSCOPE_REGENERATE_TRACE_SAMPLES=1 rewrites the current version's sample
// (from sampleV3Events(): change this when version 4 arrives, and never touch older samples).
TEST(TraceFile, EveryCommittedFormatVersionStillLoads) {
  const fs::path dir = fs::path(HYPOSCOPE_SOURCE_DIR) / "tests/data/traces";
  const fs::path current = dir / ("trace_v" + std::to_string(kTraceFormatVersion) + ".hpstrace");
  static_assert(kTraceFormatVersion == 3, "a new format version needs its own frozen sample events");
  if (const char* regen = std::getenv("HYPOSCOPE_REGENERATE_TRACE_SAMPLES"); regen && std::string(regen) == "1") {
    fs::create_directories(dir);
    fs::remove(current);
    // Raw chunks aligned on 4 KiB, so the sample holds both padded chunks (closed by size) and
    // unpadded ones (closed by the event count).
    auto sink = TraceFileSink::create(current, nlohmann::json::parse(kSampleV3Metadata),
                                      TraceWriteOptions{kSampleV3ChunkEvents, kSampleV3ChunkBytes, false});
    ASSERT_TRUE(sink.ok());
    for (const Event& e : sampleV3Events()) (*sink)->record(e);
    ASSERT_TRUE((*sink)->close().ok());
    ASSERT_TRUE(appendTraceBookmark(current, "first solution", 20).ok());
  }
  ASSERT_TRUE(fs::exists(current)) << "no sample for format version " << kTraceFormatVersion;
  const std::regex name("trace_v([0-9]+)\\.hpstrace");
  std::set<std::uint32_t> versions;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (!std::regex_match(file, m, name)) continue;
    versions.insert(static_cast<std::uint32_t>(std::stoul(m[1])));
    auto trace = Trace::load(entry.path());
    ASSERT_TRUE(trace.ok()) << file << ": " << trace.error().describe();
    EXPECT_EQ(trace->origin().formatVersion, static_cast<std::uint32_t>(std::stoul(m[1])));
    EXPECT_FALSE(trace->origin().recovered) << file;
    EXPECT_GT(trace->size(), 0u) << file;
  }
  // One sample for every version ever written.
  for (std::uint32_t v = kTraceOldestReadVersion; v <= kTraceFormatVersion; ++v) {
    EXPECT_TRUE(versions.count(v)) << "no sample for format version " << v;
  }
  // Each sample holds exactly its frozen fixture.
  struct Sample {
    std::uint32_t version;
    const char* metadata;
    std::vector<Event> events;
  };
  const Sample samples[] = {{1, kSampleV1Metadata, sampleV1Events()},
                            {2, kSampleV2Metadata, sampleV2Events()},
                            {3, kSampleV3Metadata, sampleV3Events()}};
  for (const Sample& sample : samples) {
    auto file = TraceFile::open(dir / ("trace_v" + std::to_string(sample.version) + ".hpstrace"));
    ASSERT_TRUE(file.ok()) << "version " << sample.version;
    EXPECT_EQ(file->formatVersion(), sample.version);
    EXPECT_EQ(file->metadata(), nlohmann::json::parse(sample.metadata));
    EXPECT_EQ(file->bookmarks(), (std::vector<TraceBookmark>{{"first solution", 20}}));
    EXPECT_GT(file->chunks().size(), 3u);
    EXPECT_EQ(firstDifference(sample.events, *file->readAll()), -1) << "version " << sample.version;
  }
  auto v2 = TraceFile::open(dir / "trace_v2.hpstrace");
  ASSERT_TRUE(v2.ok());
  int padded = 0, counted = 0;
  for (const auto& c : v2->chunks()) {
    padded += (c.offset + kTraceFrameHeaderSize + c.storedSize) % kSampleV2ChunkBytes == 0 ? 1 : 0;
    counted += c.eventCount == kSampleV2ChunkEvents ? 1 : 0;
  }
  EXPECT_GT(padded, 1);
  EXPECT_GT(counted, 0);
}

TEST(Trace, SummariesFromALiveStream) {
  SyntheticSearch search(12, SyntheticOptions{3, 300, 50});
  const auto events = search.run(20000);
  const Trace t = Trace::fromEvents(kMeta, events);
  EXPECT_EQ(t.size(), events.size());
  EXPECT_EQ(t.origin().source, "live");
  std::uint64_t sum = 0;
  for (auto c : t.kindCounts()) sum += c;
  EXPECT_EQ(sum, events.size());
  EXPECT_GT(t.count(EventKind::EdgeGenerated), t.count(EventKind::NodeExpanded));  // more edges than expansions
  ASSERT_GT(t.contexts().size(), 2u);
  EXPECT_EQ(t.contexts()[0].id, 0u);
  EXPECT_EQ(t.contexts()[0].end, events.size());
  const TraceContext& r = t.contexts()[1];
  EXPECT_EQ(r.id, 1u);
  ASSERT_TRUE(r.hypothesis.has_value());
  EXPECT_EQ(*r.hypothesis, 1u);
  EXPECT_TRUE(std::holds_alternative<RerouteStarted>(events[r.begin].payload));
  EXPECT_TRUE(std::holds_alternative<RerouteFinished>(events[r.end - 1].payload));
  EXPECT_EQ(r.eventCount, r.end - r.begin - 2);  // everything between start and finish is its own
  EXPECT_DOUBLE_EQ(t.duration(), events.back().time);
  ASSERT_NE(t.finalSolution(), nullptr);
  EXPECT_TRUE(std::holds_alternative<SolutionImproved>(events[*t.finalSolutionIndex()].payload));
  EXPECT_EQ(t.finishReason(), FinishReason::TimeLimit);
  EXPECT_EQ(Trace::fromEvents({}, {}).duration(), 0.0);
}

TEST(Trace, LoadsTheSameModelFromAFile) {
  SyntheticSearch search(13, SyntheticOptions{2, 300, 40});
  const auto events = search.run(3000);
  const auto path = writeTrace("model", events, TraceWriteOptions{300});
  auto loaded = Trace::load(path);
  ASSERT_TRUE(loaded.ok());
  const Trace live = Trace::fromEvents(kMeta, events);
  EXPECT_EQ(firstDifference(live.events(), loaded->events()), -1);
  EXPECT_EQ(loaded->kindCounts(), live.kindCounts());
  EXPECT_EQ(loaded->contexts().size(), live.contexts().size());
  EXPECT_EQ(loaded->metadata(), kMeta);
  EXPECT_EQ(loaded->origin().source, path.string());
}

TEST(TraceMetadata, MapHashFollowsContentAndGeometry) {
  auto a = CostMap::create(20, 10, 0.1, {1.0, 2.0, 0.0}).value();
  auto b = a;
  EXPECT_EQ(costMapContentHash(a), costMapContentHash(b));
  b.setCellCost(3, 4, kLethalCost);
  EXPECT_NE(costMapContentHash(a), costMapContentHash(b));
  auto c = CostMap::create(20, 10, 0.1, {1.0, 2.5, 0.0}).value();
  EXPECT_NE(costMapContentHash(a), costMapContentHash(c));
  EXPECT_EQ(costMapContentHashString(a).rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(costMapContentHashString(a).size(), 8u + 16u);

  Problem p;
  p.name = "meta";
  p.mapPaths = {"a.png"};
  p.world = WorldStack::create({a}).value();
  p.planner.mode = Mode::GEH;
  const auto m = traceMetadata(p);
  EXPECT_EQ(m["problem"]["name"], "meta");
  EXPECT_EQ(m["mode"], "geh");
  EXPECT_EQ(m["maps"][0]["path"], "a.png");
  EXPECT_EQ(m["maps"][0]["hash"], costMapContentHashString(a));
  EXPECT_TRUE(m["build"].contains("gitRev"));
}

// The measurement behind the chunk size and the zstd choice (docs/trace_format.md, "Size"). Prints
// bytes per event for a realistic 100k-event stream (timed as the planner times it: an
// expansion's edges share its time); asserts only that compression pays.
TEST(TraceFile, MeasureBytesPerEvent) {
#if defined(__SANITIZE_ADDRESS__)
  // 2.6 s in a Release build; under AddressSanitizer generating the 100k synthetic events alone
  // took more than 10 minutes (docs/fuzzing.md, "Sanitizers"), and it checks no memory handling
  // that the other trace-file tests do not.
  GTEST_SKIP() << "a size measurement over 100k events: too slow under AddressSanitizer (ctest's 600 s limit)";
#endif
  SyntheticSearch search(2024, SyntheticOptions{3, 1500, 120, true});
  const auto events = search.run(100000);
  std::vector<std::uint8_t> raw;
  TraceRecordState state = traceChunkStart(0);
  for (const Event& e : events) encodeTraceEvent(e, state, raw);
  const double n = static_cast<double>(events.size());
  std::cout << "events " << events.size() << ", raw records " << std::fixed << std::setprecision(2)
            << raw.size() / n << " B/event\n";
  std::uintmax_t size4096 = 0, sizeRaw = 0;
  for (std::uint32_t chunk : {1024u, 4096u, 16384u}) {
    for (int level : {1, 3, 9}) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto path = writeTrace("measure", events, TraceWriteOptions{chunk, 0, true, level});
      const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
      const auto size = fs::file_size(path);
      if (chunk == 4096 && level == 3) size4096 = size;
      std::cout << "chunk " << std::setw(5) << chunk << " zstd " << level << ": " << size / n << " B/event, "
                << ns / n << " ns/event written\n";
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  sizeRaw = fs::file_size(writeTrace("measure", events));
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "default (raw, 128 KiB aligned chunks): " << sizeRaw / n << " B/event, " << ns / n
            << " ns/event written\n";
  EXPECT_LT(size4096, sizeRaw * 3 / 4);
}

}  // namespace
}  // namespace hyposcope
