// Damaged inputs: every prefix of a small trace, then 10 000 seeded random corruptions (bit flips,
// byte overwrites, multi-byte bursts, truncations, insertions). Each open and read must return a
// value or a typed Error, never crash or read out of bounds (run under ASan/UBSan to check the
// latter), and whatever it returns as a value must be true: events a prefix of the original,
// fewer events only when the file says it was recovered. Two traces: one written now (the current
// format, with padded and unpadded chunks and the short record forms of a search), and the
// committed version 1 sample, whose decoder the reader keeps.
#include <gtest/gtest.h>

#include <chrono>
#include <set>

#include "hyposcope/trace/trace.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "trace_fixtures.hpp"

namespace hyposcope {
namespace {

using namespace hyposcope::testing;

struct Sample {
  std::vector<Event> events;
  std::vector<std::uint8_t> bytes;
  nlohmann::json metadata;
};

// The current format: every kind with edge values, then a search timed as the planner times it;
// raw chunks of at most 64 events that end on 512-byte file boundaries.
const Sample& current() {
  static const Sample s = [] {
    Sample out;
    out.events = allKindsEvents();
    SyntheticSearch search(99, SyntheticOptions{3, 40, 10, true});
    for (Event e : search.run(900)) {
      e.seq += 5000;
      out.events.push_back(std::move(e));
    }
    out.metadata = {{"problem", {{"name", "fuzz"}}}};
    const auto path = tempTracePath("fuzz_base");
    auto sink = TraceFileSink::create(path, out.metadata, TraceWriteOptions{64, 512});
    for (const Event& e : out.events) (*sink)->record(e);
    EXPECT_TRUE((*sink)->close().ok());
    EXPECT_TRUE(appendTraceBookmark(path, "mark", 10).ok());
    out.bytes = readBytes(path);
    return out;
  }();
  return s;
}

const Sample& versionOne() {
  static const Sample s = [] {
    Sample out;
    out.events = sampleV1Events();
    out.metadata = nlohmann::json::parse(kSampleV1Metadata);
    out.bytes = readBytes(std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "tests/data/traces/trace_v1.hpstrace");
    return out;
  }();
  return s;
}

bool typed(const Error& e) {
  switch (e.kind) {
    case ErrorKind::Io:
    case ErrorKind::Parse:
    case ErrorKind::Invalid:
    case ErrorKind::TooLarge:
    case ErrorKind::Unsupported:
    case ErrorKind::Version:
    case ErrorKind::Corrupt:
      return !e.message.empty();
  }
  return false;
}

struct Outcome {
  bool opened = false;
  bool readAll = false;
  std::size_t events = 0;
};

// Opens and reads `bytes` every way a front end would; checks the invariants against `s`.
Outcome exercise(const Sample& s, std::vector<std::uint8_t> bytes, const std::string& what) {
  Outcome o;
  auto file = TraceFile::openBytes(std::move(bytes), what);
  if (!file) {
    EXPECT_TRUE(typed(file.error())) << what;
    return o;
  }
  o.opened = true;
  EXPECT_EQ(file->metadata(), s.metadata) << what;
  EXPECT_LE(file->eventCount(), s.events.size()) << what;
  for (std::size_t i = 0; i < file->chunks().size(); ++i) {
    auto c = file->readChunk(i);
    if (!c) {
      EXPECT_TRUE(typed(c.error())) << what;
    }
  }
  auto mid = file->readEvents(file->eventCount() / 3, file->eventCount() / 2 + 7);
  if (!mid) {
    EXPECT_TRUE(typed(mid.error())) << what;
  }
  auto all = file->readAll();
  if (!all) {
    EXPECT_TRUE(typed(all.error())) << what;
    return o;
  }
  o.readAll = true;
  o.events = all->size();
  EXPECT_EQ(all->size(), file->eventCount()) << what;
  const std::vector<Event> prefix(s.events.begin(), s.events.begin() + static_cast<long>(all->size()));
  EXPECT_EQ(firstDifference(prefix, *all), -1) << what << ": a successful read returned wrong events";
  if (all->size() < s.events.size()) {
    EXPECT_TRUE(file->recovered()) << what << ": events lost silently";
  }
  return o;
}

void everyPrefix(const Sample& s) {
  ASSERT_FALSE(s.bytes.empty());
  ASSERT_LT(s.bytes.size(), 40000u) << "keep the fuzz sample small";
  ASSERT_GT(TraceFile::openBytes(s.bytes)->chunks().size(), 4u);
  std::size_t opened = 0, lastEvents = 0;
  for (std::size_t n = 0; n <= s.bytes.size(); ++n) {
    const Outcome o = exercise(s, {s.bytes.begin(), s.bytes.begin() + static_cast<long>(n)},
                               "prefix " + std::to_string(n));
    if (o.opened) {
      ++opened;
      EXPECT_GE(o.events, lastEvents) << "a longer prefix recovered fewer events at " << n;
      lastEvents = o.events;
    }
  }
  EXPECT_GT(opened, s.bytes.size() / 2);  // past the metadata, every prefix opens (recovered)
  EXPECT_EQ(lastEvents, s.events.size());
}

TEST(TraceFuzz, EveryPrefixLengthIsAValueOrATypedError) { everyPrefix(current()); }
TEST(TraceFuzz, EveryPrefixOfTheVersionOneSampleIsAValueOrATypedError) { everyPrefix(versionOne()); }

void randomCorruptions(const Sample& s, std::uint64_t seed) {
  ASSERT_FALSE(s.bytes.empty());
  SplitMix64 rng(seed);
  std::set<ErrorKind> kinds;
  int opened = 0, full = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 10000; ++i) {
    auto b = s.bytes;
    const int op = static_cast<int>(rng.below(6));
    const std::size_t at = rng.below(b.size());
    switch (op) {
      case 0: b[at] ^= static_cast<std::uint8_t>(1u << rng.below(8)); break;  // bit flip
      case 1: b[at] = static_cast<std::uint8_t>(rng.next()); break;           // byte overwrite
      case 2:                                                                  // burst of 2..16 bytes
        for (std::size_t k = at, e = std::min(b.size(), at + 2 + rng.below(15)); k < e; ++k) {
          b[k] = static_cast<std::uint8_t>(rng.next());
        }
        break;
      case 3: b.resize(at); break;  // truncation
      case 4:                       // a damaged length field: set 4 bytes to 0xFF
        for (std::size_t k = at; k < std::min(b.size(), at + 4); ++k) b[k] = 0xFF;
        break;
      default: b.insert(b.begin() + static_cast<long>(at), static_cast<std::uint8_t>(rng.next())); break;
    }
    auto probe = TraceFile::openBytes(b, "probe");
    if (!probe) kinds.insert(probe.error().kind);
    const Outcome o = exercise(s, std::move(b), "corruption " + std::to_string(i) + " op " + std::to_string(op) +
                                                    " at " + std::to_string(at));
    opened += o.opened ? 1 : 0;
    full += o.readAll && o.events == s.events.size() ? 1 : 0;
    if (::testing::Test::HasFailure()) break;  // one report is enough
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "10000 corruptions in " << seconds << " s: " << opened << " opened, " << full
            << " read every event, error kinds seen " << kinds.size() << "\n";
  EXPECT_TRUE(kinds.count(ErrorKind::Corrupt));
  EXPECT_GT(opened, 1000);  // most damage after the metadata is recovered, not refused
}

TEST(TraceFuzz, TenThousandRandomCorruptions) { randomCorruptions(current(), 0xC0FFEE); }
TEST(TraceFuzz, TenThousandRandomCorruptionsOfTheVersionOneSample) { randomCorruptions(versionOne(), 0xBEEF); }

TEST(TraceFuzz, OnDiskReaderAgreesWithTheMemoryReader) {
  // The pread-based file source goes through the same checks; spot-check it on damaged files.
  const Sample& s = current();
  SplitMix64 rng(12345);
  const auto path = tempTracePath("fuzz_disk");
  for (int i = 0; i < 200; ++i) {
    auto b = s.bytes;
    if (i % 2) {
      b.resize(rng.below(b.size()));
    } else {
      b[rng.below(b.size())] ^= 0x40;
    }
    writeBytes(path, b);
    auto disk = TraceFile::open(path);
    auto memory = TraceFile::openBytes(b);
    ASSERT_EQ(disk.ok(), memory.ok()) << i;
    if (!disk) {
      EXPECT_EQ(disk.error().kind, memory.error().kind);
      continue;
    }
    EXPECT_EQ(disk->eventCount(), memory->eventCount());
    EXPECT_EQ(disk->recovered(), memory->recovered());
    EXPECT_EQ(disk->readAll().ok(), memory->readAll().ok());
  }
}

}  // namespace
}  // namespace hyposcope
