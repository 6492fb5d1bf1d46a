// Faults against the real hyposcope-server process: clients that hang up mid-response, a client
// that reads slowly, trace files deleted or cut short while they are served, and SIGTERM while
// several clients keep asking. None may crash the server, answer 5xx for the trace's own state, or
// leave a trace on disk that does not read. Counts are fixed; nothing here checks wall-clock time.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <mutex>
#include <random>
#include <regex>

#include "hyposcope/trace/trace_file.hpp"
#include "server/server_fixture.hpp"
#include "server/server_process.hpp"

namespace hyposcope::testing {
namespace {

using nlohmann::json;

// Sends a GET and reads until the response has started (its first bytes are in).
std::string startGet(int fd, const std::string& target) {
  const std::string request = "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
  char buf[256];
  const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
}

// Reads to the end; `pause` between reads of `chunk` bytes makes a slow reader.
std::string readRest(int fd, std::size_t chunk = 1 << 16, std::chrono::milliseconds pause = {}) {
  std::string out;
  std::vector<char> buf(chunk);
  for (ssize_t n; (n = ::recv(fd, buf.data(), buf.size(), 0)) > 0;) {
    out.append(buf.data(), static_cast<std::size_t>(n));
    if (pause.count() > 0) std::this_thread::sleep_for(pause);
  }
  return out;
}

std::string bodyOf(const std::string& response) {
  const auto at = response.find("\r\n\r\n");
  return at == std::string::npos ? std::string() : response.substr(at + 4);
}

// Closes with a reset (SO_LINGER 0) rather than a FIN: the server's next write fails at once.
void resetConnection(int fd) {
  linger l{1, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_LINGER, &l, sizeof l);
  ::close(fd);
}

// The request log lines whose status is 5xx.
std::vector<std::string> serverErrorLines(const std::string& log) {
  std::vector<std::string> out;
  static const std::regex line(R"(^\S+ \S+ [A-Z]+ \S+ 5\d\d \d+B)");
  std::istringstream in(log);
  for (std::string l; std::getline(in, l);) {
    if (std::regex_search(l, line)) out.push_back(l);
  }
  return out;
}

class ServerFaults : public TempDirTest {
 protected:
  ServerFaults() : TempDirTest("server_faults") {}

  void start(const std::vector<std::string>& extra = {}) {
    const std::filesystem::path src(HYPOSCOPE_SOURCE_DIR);
    std::vector<std::string> args = {"--port", "0", "--data", (src / "datasets" / "demo").string(),
                                     "--traces", traces().string()};
    args.insert(args.end(), extra.begin(), extra.end());
    child_ = spawnServer(args, logPath());
    ASSERT_GT(child_.port, 0) << slurp(logPath());
    client_ = std::make_unique<httplib::Client>("127.0.0.1", child_.port);
    client_->set_read_timeout(60, 0);
  }

  void TearDown() override {
    if (child_.pid > 0 && stillRunning(child_.pid)) {
      ::kill(child_.pid, SIGTERM);
      EXPECT_EQ(waitExit(child_.pid, 120), 0) << slurp(logPath());
    }
    if (child_.out >= 0) ::close(child_.out);
    TempDirTest::TearDown();
  }

  std::filesystem::path traces() const { return dir_ / "traces"; }
  std::filesystem::path logPath() const { return dir_ / "server.log"; }
  std::filesystem::path fileOf(const std::string& id) const { return traces() / (id + ".hpstrace"); }

  std::string planAndWait(const std::string& problem, const std::string& mode, int hypotheses = 2) {
    auto r = client_->Post("/api/v1/plans",
                           json{{"dataset", "demo"}, {"problem", problem}, {"mode", mode}, {"hypotheses", hypotheses},
                                {"timeLimit", 5}}.dump(),
                           "application/json");
    if (!r || r->status != 202) {
      ADD_FAILURE() << "plan refused: " << (r ? r->body : "no response");
      return "";
    }
    const std::string id = jsonOf(r)["id"];
    for (int i = 0; i < 6000; ++i) {
      const json info = jsonOf(client_->Get(("/api/v1/traces/" + id).c_str()));
      if (info.is_object() && !info.value("growing", true)) return id;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ADD_FAILURE() << "plan " << id << " did not end";
    return id;
  }

  int status(const std::string& target) {
    auto r = client_->Get(target.c_str());
    return r ? r->status : -1;
  }

  Child child_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(ServerFaults, ClientsHangingUpMidResponseLeaveItServing) {
  start();
  const std::string id = planAndWait("demo-d00_c05", "gegrh");
  ASSERT_FALSE(id.empty());
  const std::string original = slurp(fileOf(id));
  const std::string base = "/api/v1/traces/" + id;
  const std::vector<std::string> targets = {base + "/file", base + "/events?limit=5000",
                                            base + "/events?limit=5000&order=desc", base + "/snapshot.svg?step="};
  int hungUp = 0;
  for (int round = 0; round < 8; ++round) {
    for (const auto& t : targets) {
      // A small receive buffer, so the server is still writing when the client goes.
      const int fd = connectTo(child_.port, 4096);
      ASSERT_GE(fd, 0);
      const std::string target = t.back() == '=' ? t + std::to_string(100 + 97 * round) : t;
      const std::string head = startGet(fd, target);
      EXPECT_EQ(head.rfind("HTTP/1.1 200", 0), 0u) << target << ": " << head;
      if (round % 2 == 0) resetConnection(fd);
      else ::close(fd);
      ++hungUp;
    }
  }
  EXPECT_EQ(hungUp, 32);
  EXPECT_TRUE(stillRunning(child_.pid)) << slurp(logPath());
  EXPECT_EQ(status("/api/v1/health"), 200);
  auto whole = client_->Get((base + "/file").c_str());
  ASSERT_TRUE(whole);
  EXPECT_EQ(whole->status, 200);
  EXPECT_EQ(whole->body, original);
  EXPECT_EQ(status(base + "/events?limit=5000"), 200);
  EXPECT_TRUE(serverErrorLines(slurp(logPath())).empty()) << slurp(logPath());
}

TEST_F(ServerFaults, ASlowReaderDoesNotHoldUpOthers) {
  start();
  const std::string id = planAndWait("demo-d00_c05", "gegrh");
  ASSERT_FALSE(id.empty());
  const std::string original = slurp(fileOf(id));
  const std::string base = "/api/v1/traces/" + id;

  // Two slow downloads: 4 KiB every 20 ms until the others are done, then the rest at once.
  std::atomic<bool> othersDone{false};
  std::vector<std::string> slowBodies(2);
  std::vector<std::thread> slow;
  for (std::size_t i = 0; i < slowBodies.size(); ++i) {
    slow.emplace_back([&, i] {
      const int fd = connectTo(child_.port, 4096);
      if (fd < 0) return;
      std::string got = startGet(fd, base + "/file");
      char buf[4096];
      while (!othersDone) {
        const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
        if (n <= 0) break;
        got.append(buf, static_cast<std::size_t>(n));
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      got += readRest(fd);
      ::close(fd);
      slowBodies[i] = bodyOf(got);
    });
  }
  // Meanwhile everything else is answered.
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(status("/api/v1/health"), 200);
    EXPECT_EQ(status(base + "/state?step=" + std::to_string(50 * i)), 200);
    EXPECT_EQ(status(base + "/events?from=" + std::to_string(100 * i) + "&limit=200"), 200);
    EXPECT_EQ(status(base + "/navigate?from=" + std::to_string(10 * i) + "&op=next_kind&kind=node_expanded"), 200);
  }
  othersDone = true;
  for (auto& t : slow) t.join();
  for (const auto& body : slowBodies) EXPECT_EQ(body, original) << "a slow download was cut or garbled";
  EXPECT_TRUE(serverErrorLines(slurp(logPath())).empty()) << slurp(logPath());
}

TEST_F(ServerFaults, TraceFilesDeletedOrCutShortWhileServedAreRefusedClearly) {
  // One open session at a time, so each trace below is reopened from its file when asked again.
  start({"--sessions", "1"});
  const std::string a = planAndWait("demo-d00_c02", "sh"), b = planAndWait("demo-d00_c03", "sh"),
                    c = planAndWait("demo-d00_c04", "gegrh"), d = planAndWait("demo-d00_c05", "gegrh");
  ASSERT_FALSE(a.empty() || b.empty() || c.empty() || d.empty());
  auto api = [](const std::string& id) { return "/api/v1/traces/" + id; };
  auto get = [&](const std::string& target) { return client_->Get(target.c_str()); };

  // Deleted during its download: the open file is still read whole.
  {
    const std::string original = slurp(fileOf(a));
    const int fd = connectTo(child_.port, 4096);
    ASSERT_GE(fd, 0);
    std::string got = startGet(fd, api(a) + "/file");
    ASSERT_TRUE(std::filesystem::remove(fileOf(a)));
    got += readRest(fd, 4096, std::chrono::milliseconds(1));
    ::close(fd);
    EXPECT_EQ(bodyOf(got), original);
  }
  // ...and afterwards it is a 409 naming the trace, wherever it is asked for (its session is closed).
  for (const std::string p : {"/file", "/state?step=0", "/events", "/snapshot.svg?step=0"}) {
    auto r = get(api(a) + p);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 409) << p << ": " << r->body;
    EXPECT_EQ(errorParameter(r), "trace") << p;
  }
  EXPECT_EQ(status(api(a)), 200);  // its listing still says what it was
  EXPECT_EQ(status("/api/v1/traces"), 200);

  // Deleted while its session is open: the session answers from memory; the file and a bookmark
  // (kept in the file) are refused with 409.
  EXPECT_EQ(status(api(b) + "/state?step=0"), 200);
  ASSERT_TRUE(std::filesystem::remove(fileOf(b)));
  EXPECT_EQ(status(api(b) + "/state?step=5"), 200);
  EXPECT_EQ(status(api(b) + "/file"), 409);
  auto mark = client_->Post((api(b) + "/bookmarks").c_str(), R"({"name":"here","event":3})", "application/json");
  ASSERT_TRUE(mark);
  EXPECT_EQ(mark->status, 409) << mark->body;
  EXPECT_EQ(status(api(c) + "/state?step=0"), 200);  // closes b's session
  EXPECT_EQ(status(api(b) + "/state?step=5"), 409);

  // Cut short during its download: what arrives is the file's beginning, never more or other bytes.
  {
    const std::string original = slurp(fileOf(c));
    const int fd = connectTo(child_.port, 4096);
    ASSERT_GE(fd, 0);
    std::string got = startGet(fd, api(c) + "/file");
    std::filesystem::resize_file(fileOf(c), original.size() / 2);
    got += readRest(fd, 4096, std::chrono::milliseconds(1));
    ::close(fd);
    const std::string body = bodyOf(got);
    EXPECT_LE(body.size(), original.size());
    EXPECT_EQ(body, original.substr(0, body.size()));
  }
  EXPECT_EQ(status(api(c) + "/state?step=0"), 200);  // its open session does not need the file
  // Reopened from the half file: the reader recovers the complete chunks, or says why it cannot.
  EXPECT_EQ(status(api(d) + "/state?step=0"), 200);
  const int reopened = status(api(c) + "/state?step=0");
  EXPECT_TRUE(reopened == 200 || reopened == 409) << reopened;
  // Cut to a few bytes, it cannot be read at all: 409 with the reader's message.
  EXPECT_EQ(status(api(d) + "/state?step=0"), 200);
  std::filesystem::resize_file(fileOf(c), 10);
  auto broken = get(api(c) + "/state?step=0");
  ASSERT_TRUE(broken);
  EXPECT_EQ(broken->status, 409) << broken->body;
  EXPECT_EQ(errorParameter(broken), "trace");
  EXPECT_EQ(status(api(c)), 200);
  EXPECT_EQ(status("/api/v1/traces"), 200);

  EXPECT_TRUE(stillRunning(child_.pid));
  EXPECT_TRUE(serverErrorLines(slurp(logPath())).empty()) << slurp(logPath());
}

// What each client thread saw: status codes by kind of request (-1: no response).
struct Seen {
  std::mutex mutex;
  std::map<std::string, std::map<int, int>> codes;
  void add(const std::string& kind, int code) {
    const std::lock_guard lock(mutex);
    ++codes[kind][code];
  }
};

// Request i of client c: client 0 plans (and cancels every third plan), the others read a trace.
// Returns the kind of request and its status (-1: no response).
std::pair<std::string, int> mixedRequest(httplib::Client& http, int c, int i, std::mt19937& rng, const std::string& base,
                                         std::uint64_t events, Seen& seen) {
  auto code = [](const httplib::Result& r) { return r ? r->status : -1; };
  if (c == 0) {
    const char* problems[] = {"demo-d00_c02", "demo-d00_c03", "demo-d00_c04"};
    auto r = http.Post("/api/v1/plans",
                       json{{"dataset", "demo"}, {"problem", problems[i % 3]}, {"mode", i % 2 ? "gegrh" : "sh"},
                            {"timeLimit", 2}}.dump(),
                       "application/json");
    if (r && r->status == 202 && i % 3 == 0) {
      const std::string planned = jsonOf(r)["id"];
      seen.add("cancel", code(http.Post(("/api/v1/traces/" + planned + "/cancel").c_str(), "", "application/json")));
    }
    return {"plan", code(r)};
  }
  const std::string step = std::to_string(rng() % events);
  switch ((c + i) % 5) {
    case 0: return {"state", code(http.Get((base + "/state?step=" + step).c_str()))};
    case 1: return {"events", code(http.Get((base + "/events?from=" + step + "&limit=2000").c_str()))};
    case 2: return {"snapshot.svg", code(http.Get((base + "/snapshot.svg?size=640x480&step=" + step).c_str()))};
    case 3: return {"navigate", code(http.Get((base + "/navigate?op=step_over&from=" + step).c_str()))};
    default: return {"file", code(http.Get((base + "/file").c_str()))};
  }
}

TEST_F(ServerFaults, SigtermUnderLoadExitsZeroAndEveryTraceReads) {
  start({"--plan-workers", "2"});
  const std::string id = planAndWait("demo-d00_c05", "gegrh");
  ASSERT_FALSE(id.empty());
  const std::string base = "/api/v1/traces/" + id;
  const std::uint64_t events = jsonOf(client_->Get(base.c_str()))["events"].get<std::uint64_t>();

  Seen seen;
  std::atomic<int> answered{0};
  std::atomic<bool> signalled{false};
  constexpr int kClients = 6;
  constexpr int kBeforeSignal = 150;  // answers before SIGTERM is sent
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c) {
    clients.emplace_back([&, c] {
      httplib::Client http("127.0.0.1", child_.port);
      http.set_read_timeout(60, 0);
      std::mt19937 rng(static_cast<unsigned>(c));
      int refusedInARow = 0;
      // Bounded: stops after three refused connections in a row (the server has gone) or 3000 requests.
      for (int i = 0; i < 3000 && refusedInARow < 3; ++i) {
        const auto [kind, code] = mixedRequest(http, c, i, rng, base, events, seen);
        seen.add(signalled ? kind : kind + " before SIGTERM", code);
        refusedInARow = code >= 0 ? 0 : refusedInARow + 1;
        if (code >= 0) ++answered;
      }
    });
  }
  for (int i = 0; i < 60000 && answered < kBeforeSignal; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_GE(answered.load(), kBeforeSignal);
  signalled = true;
  ASSERT_EQ(::kill(child_.pid, SIGTERM), 0);
  const int exitCode = waitExit(child_.pid, 120);
  for (auto& t : clients) t.join();
  EXPECT_EQ(exitCode, 0) << slurp(logPath());
  child_.pid = -1;

  // Every answer was whole (httplib checks the length) and none was a server error, but for
  // plans asked for while it was shutting down (503, "the server is shutting down"); before the
  // signal every request was answered. A full plan queue answers 429.
  for (const auto& [kind, codes] : seen.codes) {
    const bool before = kind.find("before") != std::string::npos;
    const bool plan = kind.rfind("plan", 0) == 0;
    for (const auto& [code, count] : codes) {
      const bool fine = (code == -1 && !before) || (code >= 200 && code < 300) || (plan && code == 429) ||
                        (plan && code == 503 && !before);
      EXPECT_TRUE(fine) << kind << ": " << count << " x " << code;
    }
  }
  EXPECT_GT(seen.codes["plan before SIGTERM"][202], 0);
  const std::string log = slurp(logPath());
  EXPECT_NE(log.find("SIGTERM"), std::string::npos);
  // Every trace it wrote reads whole, finished (not recovered from a missing footer).
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(traces())) {
    if (e.path().extension() != ".hpstrace") continue;
    ++files;
    auto f = TraceFile::open(e.path());
    ASSERT_TRUE(f.ok()) << e.path() << ": " << f.error().message;
    EXPECT_FALSE(f->recovered()) << e.path() << ": " << f->recoveryMessage();
    auto all = f->readAll();
    ASSERT_TRUE(all.ok()) << e.path() << ": " << all.error().message;
    EXPECT_EQ(all->size(), f->eventCount());
  }
  EXPECT_GE(files, 2);
}

}  // namespace
}  // namespace hyposcope::testing
