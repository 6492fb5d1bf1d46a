// Requests of the server_requests fuzz target (tests/data/fuzz/server_requests/, docs/fuzzing.md)
// sent again to a real server: each must get its 4xx with a JSON error, never a 500.
#include <gtest/gtest.h>

#include "server_fixture.hpp"

namespace hyposcope::testing {
namespace {

// The input's first line is the request line's method and target (the fuzz target's format).
std::string requestOf(const std::string& name) {
  const auto file = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "tests/data/fuzz/server_requests" / name;
  const std::string input = slurp(file);
  EXPECT_FALSE(input.empty()) << file;
  return input.substr(0, input.find('\n')) + " HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n";
}

nlohmann::json bodyOf(const std::string& response) {
  const auto at = response.find("\r\n\r\n");
  if (at == std::string::npos) return nullptr;
  auto j = nlohmann::json::parse(response.substr(at + 4), nullptr, false);
  return j.is_discarded() ? nlohmann::json(nullptr) : j;
}

class ServerFuzzInputs : public ServerTest {};

// %FF in a parameter name or a trace id: the error message quotes it, and dumping that
// invalid UTF-8 threw inside replyError, which httplib answered with a 500.
TEST_F(ServerFuzzInputs, InvalidUtf8InAParameterNameIsA400) {
  const std::string response = rawRequest(port_, requestOf("invalid_utf8_parameter"));
  ASSERT_EQ(rawStatus(response), 400) << response;
  const auto body = bodyOf(response);
  ASSERT_TRUE(body.is_object()) << response;
  EXPECT_EQ(body["error"]["status"], 400);
  EXPECT_EQ(body["error"]["parameter"], "\xEF\xBF\xBD");  // U+FFFD, the replacement character
}

TEST_F(ServerFuzzInputs, InvalidUtf8InATraceIdIsA404) {
  const std::string response = rawRequest(port_, requestOf("invalid_utf8_trace_id"));
  ASSERT_EQ(rawStatus(response), 404) << response;
  const auto body = bodyOf(response);
  ASSERT_TRUE(body.is_object()) << response;
  EXPECT_EQ(body["error"]["parameter"], "trace");
}

}  // namespace
}  // namespace hyposcope::testing
