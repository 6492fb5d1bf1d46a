// Plans over HTTP: a trace id at once, the trace growing to the planner's own result, refusals
// that name the field, 413 for an oversize body, 429 beyond the pool, cancelling, and 8 plans at
// once each ending with exactly what planning the same problem in process gives.
#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <future>
#include <mutex>

#include "hyposcope/problem/problem.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/session/debug_session.hpp"
#include "hyposcope/trace/trace_sink.hpp"
#include "server/server_fixture.hpp"

namespace hyposcope::testing {
namespace {

using nlohmann::json;
using ServerPlans = ServerTest;

const std::filesystem::path kDemo = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "datasets" / "demo";
const std::filesystem::path kField = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "datasets" / "field221";

// The solution planning `problem` in `mode` with `hyps` maps gives in process.
SolveResult planDirectly(const std::string& problem, Mode mode, std::size_t hyps) {
  auto p = readProblem(kDemo / (problem + ".json"));
  EXPECT_TRUE(p.ok());
  Problem q = *p;
  q.world = q.world.newest(hyps);
  q.mapPaths.resize(hyps);
  q.planner.mode = mode;
  q.planner.timeLimit = 30;
  return makePlanner(mode)->solve(q, StopCondition::after(30), nullptr);
}

TEST_F(ServerPlans, PlanReturnsAnIdAtOnceAndTheTraceGrowsToTheResult) {
  auto r = postJson("/api/v1/plans", {{"dataset", "demo"}, {"problem", "demo-d00_c05"}, {"mode", "gegrh"},
                                      {"hypotheses", 2}, {"timeLimit", 5}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  const json accepted = jsonOf(r);
  const std::string id = accepted["id"];
  EXPECT_EQ(r->get_header_value("Location"), "/api/v1/traces/" + id);
  const json info = waitEnded(id);
  EXPECT_EQ(info["phase"], "finished");
  EXPECT_EQ(info["mode"], "gegrh");
  EXPECT_EQ(info["hypotheses"], 2);
  EXPECT_EQ(info["result"]["status"], "optimal");
  EXPECT_GT(info["events"].get<int>(), 1000);
  EXPECT_EQ(info["summary"]["events"], info["events"]);

  const SolveResult direct = planDirectly("demo-d00_c05", Mode::GEGRH, 2);
  EXPECT_DOUBLE_EQ(info["result"]["searchCost"].get<double>(), direct.searchCost);
  // The trace is on disk and reads back the same.
  auto file = DebugSession::openFile(options_.tracesDir / (id + ".hpstrace"));
  ASSERT_TRUE(file.ok()) << file.error().message;
  EXPECT_EQ(file->size(), info["events"].get<std::uint64_t>());
  ASSERT_NE(file->trace().finalSolution(), nullptr);
  EXPECT_DOUBLE_EQ(file->trace().finalSolution()->cost, direct.searchCost);

  auto list = jsonOf(client_->Get("/api/v1/traces"));
  ASSERT_EQ(list["traces"].size(), 1u);
  EXPECT_EQ(list["traces"][0]["id"], id);
  EXPECT_EQ(list["traces"][0]["source"], "plan");
}

TEST_F(ServerPlans, BadRequestsNameTheField) {
  const std::vector<std::pair<json, std::string>> cases = {
      {{{"problem", "demo-d00_c05"}}, "dataset"},
      {{{"dataset", "demo"}}, "problem"},
      {{{"dataset", "demo"}, {"problem", "demo-d00_c05"}, {"mode", "fastest"}}, "mode"},
      {{{"dataset", "demo"}, {"problem", "demo-d00_c05"}, {"mode", "gegrh"}, {"hypotheses", 9}}, "hypotheses"},
      {{{"dataset", "demo"}, {"problem", "demo-d00_c05"}, {"hypotheses", "two"}}, "hypotheses"},
      {{{"dataset", "demo"}, {"problem", "demo-d00_c05"}, {"timeLimit", 3600}}, "timeLimit"},
      {{{"dataset", "demo"}, {"problem", "demo-d00_c05"}, {"timeLimit", 0}}, "timeLimit"},
      {{{"dataset", "demo"}, {"problem", "demo-d00_c05"}, {"epsilon", 0.5}}, "epsilon"},
      {{{"dataset", "demo"}, {"problem", "demo-d00_c05"}, {"colour", "red"}}, "colour"},
  };
  for (const auto& [body, field] : cases) {
    auto r = postJson("/api/v1/plans", body);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << body.dump();
    EXPECT_EQ(errorParameter(r), field) << body.dump() << " -> " << r->body;
  }
  auto notJson = client_->Post("/api/v1/plans", "{not json", "application/json");
  ASSERT_TRUE(notJson);
  EXPECT_EQ(notJson->status, 400);
  EXPECT_EQ(errorParameter(notJson), "body");
  auto unknown = postJson("/api/v1/plans", {{"dataset", "demo"}, {"problem", "demo-zzz"}});
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  EXPECT_EQ(errorParameter(unknown), "problem");
  auto unknownSet = postJson("/api/v1/plans", {{"dataset", "elsewhere"}, {"problem", "demo-d00_c05"}});
  ASSERT_TRUE(unknownSet);
  EXPECT_EQ(unknownSet->status, 404);
  EXPECT_EQ(errorParameter(unknownSet), "dataset");
  // Nothing refused was kept.
  EXPECT_TRUE(jsonOf(client_->Get("/api/v1/traces"))["traces"].empty());
}

TEST_F(ServerPlans, OversizeJsonBodyIs413) {
  const std::string big = "{\"dataset\": \"" + std::string(2u << 20, 'x') + "\"}";
  auto r = client_->Post("/api/v1/plans", big, "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_EQ(errorParameter(r), "body");
}

// Holds the planning thread at its `at`-th event until released, so the plan cannot end before
// the test lets it: what the test does meanwhile finds it running, on any machine.
class PlanGate final : public TraceSink {
 public:
  explicit PlanGate(std::uint64_t at) : at_(at) {}
  void record(const Event&) override {
    if (++seen_ != at_) return;
    std::unique_lock lock(mutex_);
    reached_ = true;
    changed_.notify_all();
    changed_.wait(lock, [&] { return open_; });
  }
  // False when the plan never got there (a guard against hanging, not a timing check).
  bool waitReached() {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, std::chrono::seconds(120), [&] { return reached_; });
  }
  void release() {
    const std::lock_guard lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }
  [[nodiscard]] std::uint64_t at() const { return at_; }

 private:
  const std::uint64_t at_;
  std::uint64_t seen_ = 0;  // planning thread only
  std::mutex mutex_;
  std::condition_variable changed_;
  bool reached_ = false;
  bool open_ = false;
};

class ServerSmallPool : public ServerTest {
 protected:
  ServerSmallPool() {
    autoStart_ = false;
  }
  void SetUp() override {
    ServerTest::SetUp();
    options_.planWorkers = 1;
    options_.planQueue = 1;
    options_.dataDirs.push_back(kField);
    // The first plan started is held at its 1000th event; later ones run free.
    options_.planObserver = [this](const std::string&) -> std::shared_ptr<TraceSink> {
      return gateGiven_.exchange(true) ? nullptr : gate_;
    };
    start();
  }
  void TearDown() override {
    gate_->release();  // a failed test must not leave the plan (and the server's stop) waiting
    ServerTest::TearDown();
  }
  std::shared_ptr<PlanGate> gate_ = std::make_shared<PlanGate>(1000);
  std::atomic<bool> gateGiven_{false};
};

TEST_F(ServerSmallPool, BeyondWorkersAndQueueIs429AndCancelStopsAPlan) {
  const json slow = {{"dataset", "field221"}, {"problem", "field221-d06_c09"}, {"mode", "gegrh"},
                     {"hypotheses", 3}, {"epsilon", 1.0}, {"timeLimit", 30}};
  auto a = postJson("/api/v1/plans", slow);
  auto b = postJson("/api/v1/plans", slow);
  auto c = postJson("/api/v1/plans", slow);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->status, 202);
  EXPECT_EQ(b->status, 202);
  EXPECT_EQ(c->status, 429) << c->body;
  EXPECT_NE(jsonOf(c)["error"]["message"].get<std::string>().find("too many plans"), std::string::npos);
  // The first plan is mid-search, held there until it has been cancelled.
  ASSERT_TRUE(gate_->waitReached());

  const std::string first = jsonOf(a)["id"], second = jsonOf(b)["id"];
  EXPECT_EQ(jsonOf(client_->Get(("/api/v1/traces/" + first).c_str()))["phase"], "planning");
  // The second waits in the queue: its state is not there yet.
  auto queued = jsonOf(client_->Get(("/api/v1/traces/" + second).c_str()));
  EXPECT_EQ(queued["phase"], "queued");
  EXPECT_EQ(queued["position"], 1);
  auto early = client_->Get(("/api/v1/traces/" + second + "/state?step=0").c_str());
  ASSERT_TRUE(early);
  EXPECT_EQ(early->status, 409);

  for (const auto& id : {second, first}) {
    auto r = client_->Post(("/api/v1/traces/" + id + "/cancel").c_str(), "", "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
  }
  gate_->release();
  const json one = waitEnded(first);
  EXPECT_EQ(one["phase"], "cancelled");
  EXPECT_EQ(one["finishReason"], "cancelled");
  EXPECT_EQ(jsonOf(client_->Get(("/api/v1/traces/" + second).c_str()))["phase"], "cancelled");
  // The cancelled plan's trace file is complete and readable.
  auto file = DebugSession::openFile(options_.tracesDir / (first + ".hpstrace"));
  ASSERT_TRUE(file.ok()) << file.error().message;
  EXPECT_EQ(file->trace().finishReason(), FinishReason::Cancelled);
  EXPECT_GE(file->size(), gate_->at());  // it was stopped where it was held, not before it started
  // With the pool free again, a plan is accepted.
  auto d = postJson("/api/v1/plans", {{"dataset", "demo"}, {"problem", "demo-d00_c02"}, {"mode", "sh"}});
  ASSERT_TRUE(d);
  EXPECT_EQ(d->status, 202);
  auto notPlan = client_->Post("/api/v1/traces/nope/cancel", "", "application/json");
  ASSERT_TRUE(notPlan);
  EXPECT_EQ(notPlan->status, 404);
}

TEST_F(ServerPlans, EightConcurrentPlansEachGiveTheirOwnResult) {
  struct Job {
    std::string problem;
    Mode mode;
    std::string id;
  };
  std::vector<Job> jobs;
  for (const char* p : {"demo-d00_c02", "demo-d00_c03", "demo-d00_c04", "demo-d00_c05"}) {
    for (Mode m : {Mode::VEH, Mode::GEGRH}) jobs.push_back({p, m, ""});
  }
  std::vector<std::future<std::string>> posted;
  for (const Job& j : jobs) {
    posted.push_back(std::async(std::launch::async, [this, j] {
      httplib::Client c("127.0.0.1", port_);
      auto r = c.Post("/api/v1/plans",
                      json{{"dataset", "demo"}, {"problem", j.problem}, {"mode", modeName(j.mode)}, {"hypotheses", 2},
                           {"timeLimit", 30}}.dump(),
                      "application/json");
      return r && r->status == 202 ? jsonOf(r)["id"].get<std::string>() : std::string();
    }));
  }
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    jobs[i].id = posted[i].get();
    ASSERT_FALSE(jobs[i].id.empty()) << jobs[i].problem;
  }
  for (const Job& j : jobs) {
    const json info = waitEnded(j.id);
    ASSERT_EQ(info["result"]["status"], "optimal") << j.id;
    const SolveResult direct = planDirectly(j.problem, j.mode, 2);
    EXPECT_DOUBLE_EQ(info["result"]["searchCost"].get<double>(), direct.searchCost) << j.id;
    EXPECT_EQ(info["result"]["expansions"].get<std::uint64_t>(), direct.stats.expansions) << j.id;
    EXPECT_EQ(info["problemId"], j.problem);
    EXPECT_EQ(info["mode"], modeName(j.mode));
  }
}

}  // namespace
}  // namespace hyposcope::testing
