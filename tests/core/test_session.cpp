// DebugSession: a live plan and a followed file grow step by step into the finished trace; every
// state seen while growing equals the finished replay's; picking equals a brute-force search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <thread>

#include "hyposcope/base/rng.hpp"
#include "hyposcope/session/debug_session.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_follower.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "planner_fixtures.hpp"
#include "trace_fixtures.hpp"

namespace hyposcope {
namespace {

// What a front end reads of a state, compared between a growing and a finished replay.
struct StateSummary {
  std::uint64_t step = 0;
  std::array<std::size_t, kReplayStatusCount> counts{};
  std::vector<NodeId> openTop;
  std::vector<ContextId> stack;
  std::optional<std::uint64_t> best;
  std::vector<NodeId> goals;
  double epsilon = 0.0;
  std::vector<NodeId> pathToLast;
  bool operator==(const StateSummary&) const = default;
};

StateSummary summarise(const TraceState& s) {
  StateSummary m;
  m.step = s.step();
  m.counts = s.statusCounts(0);
  m.openTop = s.openList(0, 5);
  m.stack = s.contextStack();
  m.best = s.bestSolutionEvent();
  for (const auto& h : s.hypotheses()) m.goals.push_back(h.goalNode);
  m.epsilon = s.epsilon();
  if (s.nodeCount(0) > 0) m.pathToLast = s.pathTo(static_cast<NodeId>(s.nodeCount(0) - 1));
  return m;
}

// Reads states of the growing session at several steps each time it grew; returns them.
std::vector<StateSummary> watch(DebugSession& session, std::size_t& rounds) {
  std::vector<StateSummary> seen;
  Rng rng(7);
  rounds = 0;
  while (true) {
    const bool more = session.status().growing;
    session.refresh();
    if (session.size() > 0) {
      ++rounds;
      const std::uint64_t last = session.size() - 1;
      for (std::uint64_t k : {last, rng.below(last + 1), last / 2}) seen.push_back(summarise(session.stateAt(k).value()));
    }
    if (!more) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return seen;
}

void expectSameAsFinished(const std::vector<StateSummary>& seen, const Trace& finished) {
  const Trace copy = Trace::fromEvents(finished.metadata(), finished.events());
  const Replay replay(copy);
  for (const StateSummary& m : seen) {
    const StateSummary want = summarise(replay.stateAt(m.step).value());
    ASSERT_TRUE(m == want) << "step " << m.step << " differs from the finished replay";
  }
}

Problem liveProblem() {
  Problem p = testing::randomProblem(12, 3);
  p.planner.mode = Mode::GEGRH;
  p.planner.rerouteMaxExpansions = 2000;
  return p;
}

TEST(DebugSession, PlanGrowsWhileAnotherThreadStepsThroughIt) {
  auto session = DebugSession::plan(liveProblem());
  ASSERT_TRUE(session.ok()) << session.error().describe();
  std::size_t rounds = 0;
  const auto seen = watch(*session, rounds);
  EXPECT_GT(rounds, 3u) << "the trace should have been seen growing";
  const SessionStatus st = session->status();
  EXPECT_FALSE(st.growing);
  ASSERT_TRUE(st.result.has_value());
  EXPECT_TRUE(hasSolution(st.result->status));
  ASSERT_NE(session->trace().searchFinished(), nullptr);
  expectSameAsFinished(seen, session->trace());
  // The live trace is the trace the planner makes with a sink of its own.
  RecordingSink sink;
  Problem p = liveProblem();
  (void)makePlanner(p.planner.mode)->solve(p, StopCondition::none(), &sink);
  EXPECT_EQ(session->trace().size(), sink.events().size());
  EXPECT_EQ(session->trace().kindCounts(), Trace::fromEvents({}, sink.events()).kindCounts());
}

TEST(DebugSession, CancelStopsAPlanAndKeepsWhatItMade) {
  Problem p = liveProblem();
  p.planner.mode = Mode::PEH;  // slow by design: still running when cancelled
  auto session = DebugSession::plan(p);
  ASSERT_TRUE(session.ok());
  while (session->size() < 1000) {
    session->refresh();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  session->cancel();
  ASSERT_TRUE(session->wait(std::chrono::seconds(60)));
  ASSERT_NE(session->trace().searchFinished(), nullptr);
  EXPECT_EQ(*session->trace().finishReason(), FinishReason::Cancelled);
  EXPECT_TRUE(session->stateAt(session->size() - 1).ok());
}

// Writes the events to a trace file from another thread, a chunk at a time with pauses, while a
// followed session reads it.
TEST(DebugSession, FollowsAFileWhileAnotherThreadWritesIt) {
  // A problem read from a file: the trace names it, so the follower finds it again.
  Problem p = readProblem(std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/demo/demo-d00_c05.json").value();
  p.planner.mode = Mode::GEGRH;
  RecordingSink sink;
  (void)makePlanner(p.planner.mode)->solve(p, StopCondition::none(), &sink);
  const std::vector<Event> events = sink.take();
  const auto path = testing::tempTracePath("followed.hpstrace");
  auto file = TraceFileSink::create(path, traceMetadata(p), TraceWriteOptions{1000, 0, false});
  ASSERT_TRUE(file.ok());
  SessionFileOptions following;
  following.follow = true;
  auto session = DebugSession::openFile(path, following);
  ASSERT_TRUE(session.ok()) << session.error().describe();
  std::thread writer([&] {
    for (std::size_t i = 0; i < events.size(); ++i) {
      (*file)->record(events[i]);
      if (i % 5000 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    (*file)->finish();
  });
  std::size_t rounds = 0;
  const auto seen = watch(*session, rounds);
  writer.join();
  EXPECT_GT(rounds, 3u);
  EXPECT_FALSE(session->status().error.has_value());
  ASSERT_EQ(session->size(), events.size());
  EXPECT_EQ(testing::firstDifference(session->trace().events(), events), -1);
  expectSameAsFinished(seen, session->trace());
  // The followed file names its problem, so the session can draw it.
  ASSERT_NE(session->problem(), nullptr) << (session->problemError() ? session->problemError()->message : "");
  EXPECT_TRUE(session->scene(session->size() - 1).ok());
}

// A file cut anywhere, as a reader may find it while the writer is mid-write, is read up to its
// last complete chunk: never an error, never an event that is not the writer's.
TEST(TraceFollower, AFileCutAnywhereGivesAPrefixOfItsEvents) {
  testing::SyntheticSearch search(3, testing::SyntheticOptions{3, 300, 40, true});
  const auto events = search.run(6000);
  const auto full = testing::tempTracePath("whole.hpstrace");
  {
    auto sink = TraceFileSink::create(full, nlohmann::json{{"mode", "gegrh"}}, TraceWriteOptions{700, 0, false});
    ASSERT_TRUE(sink.ok());
    for (const Event& e : events) (*sink)->record(e);
    ASSERT_TRUE((*sink)->close().ok());
  }
  const auto bytes = testing::readBytes(full);
  const auto cut = testing::tempTracePath("cut.hpstrace");
  std::ofstream(cut, std::ios::binary | std::ios::trunc).close();
  auto follower = TraceFollower::open(cut);
  ASSERT_TRUE(follower.ok()) << follower.error().describe();
  std::vector<Event> got;
  Rng rng(11);
  std::size_t at = 0;
  while (at < bytes.size()) {
    at = std::min(bytes.size(), at + 1 + static_cast<std::size_t>(rng.below(3000)));
    std::ofstream(cut, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(at));
    auto more = follower->poll();
    ASSERT_TRUE(more.ok()) << "cut at " << at << ": " << more.error().describe();
    got.insert(got.end(), more->begin(), more->end());
    ASSERT_LE(got.size(), events.size());
    ASSERT_EQ(testing::firstDifference(std::vector<Event>(events.begin(), events.begin() + static_cast<std::ptrdiff_t>(got.size())), got), -1);
  }
  EXPECT_TRUE(follower->finished());
  EXPECT_EQ(got.size(), events.size());
  // Damage inside a complete chunk is an error, not a wait.
  auto damaged = bytes;
  damaged[bytes.size() / 2] ^= 0x40;
  std::ofstream(cut, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(damaged.data()), static_cast<std::streamsize>(damaged.size()));
  auto again = TraceFollower::open(cut);
  ASSERT_TRUE(again.ok());
  Result<std::vector<Event>> r = again->poll();
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Corrupt);
}

// The node nearest a point equals the one a scan of every node finds, in every mode.
TEST(DebugSession, PickingEqualsABruteForceSearch) {
  for (Mode mode : kAllModes) {
    Problem p = testing::randomProblem(21, 2);
    p.planner.mode = mode;
    p.planner.rerouteMaxExpansions = 2000;
    RecordingSink sink;
    StopCondition stop;
    stop.maxExpansions = mode == Mode::PEH ? 40 : 0;
    (void)makePlanner(mode)->solve(p, stop, &sink);
    DebugSession session = DebugSession::fromTrace(Trace::fromEvents(traceMetadata(p), sink.take()), p);
    ASSERT_NE(session.sceneSource(), nullptr);
    const SceneSource& source = *session.sceneSource();
    Rng rng(static_cast<std::uint64_t>(mode) + 5);
    std::size_t found = 0;
    for (int trial = 0; trial < 120; ++trial) {
      const std::uint64_t k = rng.below(session.size());
      const TraceState s = session.stateAt(k).value();
      const Point2 q{rng.uniform(0.0, 24.0), rng.uniform(0.0, 16.0)};
      const PickOptions o{0, trial % 3 == 0 ? 50.0 : 1.5, trial % 2 == 0};
      std::optional<NodeId> want;
      double best = o.maxDistance;
      for (NodeId id = 0; id < s.nodeCount(0); ++id) {
        const ReplayNode n = s.node(id);
        if (!n.stateKnown || (o.reachedOnly && !n.expanded && n.status == ReplayStatus::New)) continue;
        const Point2 at = source.position(n.state);
        const double d = std::hypot(at.x - q.x, at.y - q.y);
        if (d < best - 1e-9 || (!want && d <= best)) {
          best = d;
          want = id;
        }
      }
      const auto got = session.nodeNear(k, q, o);
      ASSERT_EQ(got.has_value(), want.has_value()) << modeName(mode) << " step " << k << " at " << q.x << "," << q.y;
      if (!got) continue;
      ++found;
      const Point2 a = source.position(s.node(*got).state), b = source.position(s.node(*want).state);
      EXPECT_NEAR(std::hypot(a.x - q.x, a.y - q.y), std::hypot(b.x - q.x, b.y - q.y), 1e-9) << modeName(mode);
    }
    EXPECT_GT(found, 40u) << modeName(mode) << ": the trials must mostly find a node";
  }
}

TEST(DebugSession, BookmarksAreKeptInTheTraceFile) {
  Problem p = liveProblem();
  const auto path = testing::tempTracePath("marks.hpstrace");
  SessionPlanOptions options;
  options.traceFile = path;
  auto planned = DebugSession::plan(p, options);
  ASSERT_TRUE(planned.ok());
  ASSERT_TRUE(planned->wait());
  const auto revision = planned->next(EventKind::GraphRevised, 0);
  ASSERT_TRUE(revision.has_value());
  ASSERT_TRUE(planned->setBookmark("first revision", *revision).ok());
  auto reopened = DebugSession::openFile(path);
  ASSERT_TRUE(reopened.ok()) << reopened.error().describe();
  EXPECT_EQ(reopened->bookmark("first revision"), revision);
  ASSERT_TRUE(reopened->setBookmark("first revision", *revision + 1).ok());  // moves
  ASSERT_TRUE(reopened->setBookmark("end", reopened->size() - 1).ok());
  auto third = DebugSession::openFile(path);
  ASSERT_TRUE(third.ok());
  EXPECT_EQ(third->bookmark("first revision"), *revision + 1);
  EXPECT_EQ(third->bookmark("end"), third->size() - 1);
  EXPECT_FALSE(third->setBookmark("late", third->size()).ok());
  EXPECT_FALSE(third->setBookmark("", 0).ok());
}

TEST(DebugSession, OpeningBadFilesSaysWhatIsWrong) {
  EXPECT_EQ(DebugSession::openFile("/nonexistent/x.hpstrace").error().kind, ErrorKind::Io);
  const auto path = testing::tempTracePath("junk.hpstrace");
  std::ofstream(path) << "not a trace";
  EXPECT_EQ(DebugSession::openFile(path).error().kind, ErrorKind::Parse);
  // A trace whose problem cannot be found still opens: it answers states, not pictures.
  testing::SyntheticSearch search(4);
  DebugSession s = DebugSession::fromTrace(Trace::fromEvents(nlohmann::json::object(), search.run(500)));
  ASSERT_NE(s.problemError(), nullptr);
  EXPECT_NE(s.problemError()->message.find("--problem"), std::string::npos) << s.problemError()->message;
  EXPECT_TRUE(s.stateAt(10).ok());
  auto scene = s.scene(10);
  ASSERT_FALSE(scene.ok());
  EXPECT_NE(scene.error().message.find("problem"), std::string::npos);
}

}  // namespace
}  // namespace hyposcope
