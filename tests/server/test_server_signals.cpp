// The real hyposcope-server binary stopped by SIGTERM and SIGINT: it stops accepting, cancels the
// running plan, finishes a request in flight (an upload half sent when the signal arrives),
// exits 0, and every trace it wrote opens afterwards.
#include <gtest/gtest.h>
#include <signal.h>

#include "hyposcope/session/debug_session.hpp"
#include "server/server_fixture.hpp"
#include "server/server_process.hpp"

namespace hyposcope::testing {
namespace {

using nlohmann::json;

class ServerSignals : public TempDirTest {
 protected:
  ServerSignals() : TempDirTest("server_signals") {}
  std::vector<std::string> args() const {
    const std::filesystem::path src(HYPOSCOPE_SOURCE_DIR);
    return {"--port", "0", "--data", (src / "datasets" / "demo").string(), "--data", (src / "datasets" / "field221").string(),
            "--traces", (dir_ / "traces").string(), "--plan-workers", "1"};
  }
};

TEST_F(ServerSignals, SigtermCancelsPlansFinishesInFlightAndExitsZero) {
  Child c = spawnServer(args(), dir_ / "server.log");
  ASSERT_GT(c.port, 0) << slurp(dir_ / "server.log");
  httplib::Client client("127.0.0.1", c.port);
  client.set_read_timeout(30, 0);

  // A finished trace, then a long plan still running when the signal comes.
  auto done = client.Post("/api/v1/plans", R"({"dataset":"demo","problem":"demo-d00_c02","mode":"gegrh","hypotheses":2})",
                          "application/json");
  ASSERT_TRUE(done && done->status == 202);
  const std::string doneId = jsonOf(done)["id"];
  for (int i = 0; i < 3000 && jsonOf(client.Get(("/api/v1/traces/" + doneId).c_str())).value("growing", true); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  auto slow = client.Post("/api/v1/plans",
                          R"({"dataset":"field221","problem":"field221-d06_c09","mode":"gegrh","hypotheses":3,"epsilon":1,"timeLimit":30})",
                          "application/json");
  ASSERT_TRUE(slow && slow->status == 202);
  const std::string slowId = jsonOf(slow)["id"];

  // An upload in flight: headers and half the body now, the rest after the signal.
  const std::string body = slurp(dir_ / "traces" / (doneId + ".hpstrace"));
  ASSERT_GT(body.size(), 1000u);
  const int upload = connectTo(c.port);
  ASSERT_GE(upload, 0);
  const std::string head = "POST /api/v1/traces?name=inflight HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n"
                           "Content-Type: application/octet-stream\r\nContent-Length: " + std::to_string(body.size()) + "\r\n\r\n";
  ::send(upload, head.data(), head.size(), MSG_NOSIGNAL);
  ::send(upload, body.data(), body.size() / 2, MSG_NOSIGNAL);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));

  ASSERT_EQ(::kill(c.pid, SIGTERM), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  // No longer accepting, though still finishing the upload.
  const int late = connectTo(c.port);
  EXPECT_LT(late, 0) << "a connection was accepted after SIGTERM";
  if (late >= 0) ::close(late);

  ::send(upload, body.data() + body.size() / 2, body.size() - body.size() / 2, MSG_NOSIGNAL);
  std::string response;
  char buf[4096];
  for (ssize_t n; (n = ::recv(upload, buf, sizeof buf, 0)) > 0;) response.append(buf, static_cast<std::size_t>(n));
  ::close(upload);
  EXPECT_EQ(rawStatus(response), 201) << response;

  EXPECT_EQ(waitExit(c.pid, 30), 0) << slurp(dir_ / "server.log");
  ::close(c.out);

  auto finished = DebugSession::openFile(dir_ / "traces" / (doneId + ".hpstrace"));
  ASSERT_TRUE(finished.ok()) << finished.error().message;
  EXPECT_EQ(finished->trace().finishReason(), FinishReason::Optimal);
  auto cancelled = DebugSession::openFile(dir_ / "traces" / (slowId + ".hpstrace"));
  ASSERT_TRUE(cancelled.ok()) << cancelled.error().message;
  EXPECT_EQ(cancelled->trace().finishReason(), FinishReason::Cancelled);
  EXPECT_FALSE(cancelled->trace().origin().recovered);
  const json uploaded = json::parse(response.substr(response.find("\r\n\r\n") + 4), nullptr, false);
  ASSERT_TRUE(uploaded.is_object()) << response;
  auto copy = DebugSession::openFile(dir_ / "traces" / (uploaded["id"].get<std::string>() + ".hpstrace"));
  ASSERT_TRUE(copy.ok());
  EXPECT_EQ(copy->size(), finished->size());
  const std::string log = slurp(dir_ / "server.log");
  EXPECT_NE(log.find("SIGTERM"), std::string::npos) << log;
  EXPECT_NE(log.find("POST /api/v1/traces?name=inflight 201"), std::string::npos) << log;
}

TEST_F(ServerSignals, SigintExitsZero) {
  Child c = spawnServer(args(), dir_ / "server.log");
  ASSERT_GT(c.port, 0) << slurp(dir_ / "server.log");
  httplib::Client client("127.0.0.1", c.port);
  ASSERT_TRUE(client.Get("/api/v1/health"));
  ASSERT_EQ(::kill(c.pid, SIGINT), 0);
  EXPECT_EQ(waitExit(c.pid, 30), 0) << slurp(dir_ / "server.log");
  ::close(c.out);
}

TEST_F(ServerSignals, BadArgumentsExitTwoAndHelpZero) {
  auto run = [](const std::string& a) {
    const int status = std::system((std::string(HYPOSCOPE_SERVER) + " " + a + " >/dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run("--help"), 0);
  EXPECT_EQ(run("--port 70000"), 2);
  EXPECT_EQ(run("--colour red"), 2);
  EXPECT_EQ(run("--data /no/such/dataset --port 0"), 1);
}

}  // namespace
}  // namespace hyposcope::testing
