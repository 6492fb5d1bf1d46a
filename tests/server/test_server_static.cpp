// The web folder's files, and every way out of it refused: "..", percent-encoded dots and
// slashes, absolute paths, dot files and a symbolic link pointing outside.
#include <gtest/gtest.h>

#include "server/server_fixture.hpp"

namespace hyposcope::testing {
namespace {

using ServerStatic = ServerTest;

std::string get(int port, const std::string& target) {
  return rawRequest(port, "GET " + target + " HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n");
}

TEST_F(ServerStatic, ServesThePageAndItsModules) {
  auto index = client_->Get("/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->status, 200);
  EXPECT_EQ(index->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(index->body.find("<title>hyposcope inspector</title>"), std::string::npos);
  EXPECT_EQ(client_->Get("/index.html")->body, index->body);
  // The page's view lives in its query: the file is the same.
  EXPECT_EQ(client_->Get("/?trace=x&step=3")->body, index->body);
  auto js = client_->Get("/js/app.js");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->status, 200);
  EXPECT_EQ(js->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  const std::string etag = js->get_header_value("ETag");
  auto again = client_->Get("/js/app.js", {{"If-None-Match", etag}});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 304);
  auto missing = client_->Get("/js/nothing.js");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

TEST_F(ServerStatic, PathsCannotLeaveTheWebFolder) {
  // Each names a file that exists outside web/ (the repository's CMakeLists.txt, /etc/passwd).
  const std::vector<std::string> attempts = {
      "/../CMakeLists.txt",
      "/js/../../CMakeLists.txt",
      "/%2e%2e/CMakeLists.txt",
      "/%2E%2E%2FCMakeLists.txt",
      "/js/%2e%2e/%2e%2e/CMakeLists.txt",
      "/..%2f..%2f..%2f..%2f..%2f..%2fetc%2fpasswd",
      "/%252e%252e/CMakeLists.txt",
      "//etc/passwd",
      "/%2Fetc%2Fpasswd",
      "/etc/passwd",
      "/./index.html/../../CMakeLists.txt",
      "/.git/HEAD",
      "/js\\..\\..\\CMakeLists.txt",
  };
  for (const auto& target : attempts) {
    const std::string response = get(port_, target);
    const int status = rawStatus(response);
    EXPECT_TRUE(status == 400 || status == 403 || status == 404) << target << " -> " << status;
    EXPECT_EQ(response.find("cmake_minimum_required"), std::string::npos) << target;
    EXPECT_EQ(response.find("root:"), std::string::npos) << target;
  }
  EXPECT_EQ(rawStatus(get(port_, "/index.html")), 200);
}

class ServerStaticLink : public ServerTest {
 protected:
  ServerStaticLink() { autoStart_ = false; }
  void SetUp() override {
    ServerTest::SetUp();
    std::filesystem::create_directories(dir_ / "web");
    spit(dir_ / "web" / "index.html", "<p>inside</p>");
    spit(dir_ / "secret.txt", "outside the web folder");
    std::filesystem::create_symlink(dir_ / "secret.txt", dir_ / "web" / "link.txt");
    options_.webDir = dir_ / "web";
    start();
  }
};

TEST_F(ServerStaticLink, ASymbolicLinkOutOfTheFolderIsRefused) {
  EXPECT_EQ(client_->Get("/")->body, "<p>inside</p>");
  auto r = client_->Get("/link.txt");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  EXPECT_EQ(r->body.find("outside the web folder"), std::string::npos);
}

}  // namespace
}  // namespace hyposcope::testing
