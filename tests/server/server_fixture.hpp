// A test fixture that runs the inspection server in process on a free port (the demo dataset, a
// fresh traces folder), an httplib client for it, and helpers: plan and wait, raw HTTP requests
// (for paths a client library would tidy up), JSON of a response.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "core/temp_dir_test.hpp"
#include "hyposcope/server/inspection_server.hpp"
#include "hyposcope/session/debug_session.hpp"

namespace hyposcope::testing {

inline nlohmann::json jsonOf(const httplib::Result& r) {
  if (!r) return nullptr;
  auto j = nlohmann::json::parse(r->body, nullptr, false);
  return j.is_discarded() ? nlohmann::json(nullptr) : j;
}

// The "parameter" of a JSON error body ("" when there is none).
inline std::string errorParameter(const httplib::Result& r) {
  const auto j = jsonOf(r);
  if (!j.is_object() || !j.contains("error") || !j["error"]["parameter"].is_string()) return "";
  return j["error"]["parameter"].get<std::string>();
}

// Sends `request` verbatim to 127.0.0.1:port and returns the whole response (headers and body).
inline std::string rawRequest(int port, const std::string& request) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return "";
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string out;
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) {
    ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
    char buf[4096];
    for (;;) {
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      out.append(buf, static_cast<std::size_t>(n));
    }
  }
  ::close(fd);
  return out;
}

inline int rawStatus(const std::string& response) {
  // "HTTP/1.1 404 Not Found"
  if (response.size() < 12) return -1;
  return std::atoi(response.substr(9, 3).c_str());
}

class ServerTest : public TempDirTest {
 protected:
  ServerTest() : TempDirTest("server") {}

  // Tests may change options_ before calling start() themselves; SetUp starts with the defaults
  // unless autoStart_ is false.
  void SetUp() override {
    TempDirTest::SetUp();
    options_.port = 0;
    options_.dataDirs = {std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "datasets" / "demo"};
    options_.tracesDir = dir_ / "traces";
    options_.log = &log_;
    if (autoStart_) start();
  }

  void start() {
    auto s = server::InspectionServer::create(options_);
    ASSERT_TRUE(s.ok()) << s.error().message;
    server_ = std::move(*s);
    auto port = server_->bind();
    ASSERT_TRUE(port.ok()) << port.error().message;
    port_ = *port;
    thread_ = std::thread([this] { server_->run(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
    client_->set_read_timeout(60, 0);
    // Wait until it answers.
    for (int i = 0; i < 500; ++i) {
      if (auto r = client_->Get("/api/v1/health"); r && r->status == 200) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    FAIL() << "the server did not answer /api/v1/health";
  }

  void stopServer() {
    if (server_) server_->stop();
    if (thread_.joinable()) thread_.join();
    server_.reset();
  }

  void TearDown() override {
    stopServer();
    TempDirTest::TearDown();
  }

  httplib::Result postJson(const std::string& path, const nlohmann::json& body) {
    return client_->Post(path.c_str(), body.dump(), "application/json");
  }

  // Plans and waits until the plan has ended; returns the trace id ("" on failure).
  std::string planAndWait(const std::string& problem, const std::string& mode, int hypotheses = 2, double timeLimit = 1.0) {
    const nlohmann::json body = {{"dataset", "demo"}, {"problem", problem}, {"mode", mode}, {"timeLimit", timeLimit},
                                 {"hypotheses", hypotheses}};
    auto r = postJson("/api/v1/plans", body);
    if (!r || r->status != 202) {
      ADD_FAILURE() << "plan refused: " << (r ? r->body : "no response");
      return "";
    }
    const std::string id = jsonOf(r)["id"];
    waitEnded(id);
    return id;
  }

  nlohmann::json waitEnded(const std::string& id, double seconds = 60) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      auto info = jsonOf(client_->Get(("/api/v1/traces/" + id).c_str()));
      if (info.is_object() && !info.value("growing", true)) return info;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ADD_FAILURE() << "trace " << id << " did not end";
    return nullptr;
  }

  bool autoStart_ = true;
  server::ServerOptions options_;
  std::ostringstream log_;
  std::unique_ptr<server::InspectionServer> server_;
  std::thread thread_;
  std::unique_ptr<httplib::Client> client_;
  int port_ = 0;
};

// A server with one finished plan (demo-d00_c05 in GEGRH with two maps, id_) and the same trace
// file opened here (session_), so tests compare what the server answers with what it holds.
class ServerWithTrace : public ServerTest {
 protected:
  void SetUp() override {
    ServerTest::SetUp();
    id_ = planAndWait("demo-d00_c05", "gegrh", 2);
    ASSERT_FALSE(id_.empty());
    auto s = DebugSession::openFile(options_.tracesDir / (id_ + ".hpstrace"));
    ASSERT_TRUE(s.ok()) << s.error().message;
    session_.emplace(std::move(*s));
  }

  std::string id_;
  std::optional<DebugSession> session_;
};

}  // namespace hyposcope::testing
