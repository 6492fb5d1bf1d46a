// Replies of the JSON API: errors that name the parameter at fault, JSON bodies, and the ETag /
// Cache-Control pair that lets a browser reuse what does not change.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

#include <httplib.h>
#include <nlohmann/json.hpp>

namespace hyposcope::server {

// An HTTP error the client caused (4xx) or the server could not serve (5xx). `parameter` names
// the query parameter, path segment or body field at fault ("" when none does).
struct ApiError {
  int status = 400;
  std::string parameter;
  std::string message;
};

[[nodiscard]] inline ApiError badParameter(std::string parameter, std::string message) {
  return {400, std::move(parameter), std::move(message)};
}
[[nodiscard]] inline ApiError notFound(std::string parameter, std::string message) {
  return {404, std::move(parameter), std::move(message)};
}

// A value or an ApiError: what the request helpers hand back to a handler.
template <class T>
class [[nodiscard]] Checked {
 public:
  Checked(T value) : v_(std::move(value)) {}        // NOLINT(google-explicit-constructor)
  Checked(ApiError error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)
  [[nodiscard]] bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  [[nodiscard]] T& value() { return std::get<0>(v_); }
  [[nodiscard]] const T& value() const { return std::get<0>(v_); }
  T* operator->() { return &value(); }
  T& operator*() { return value(); }
  [[nodiscard]] const ApiError& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, ApiError> v_;
};

// {"error": {"status": 400, "parameter": "step", "message": "..."}}
[[nodiscard]] nlohmann::json errorJson(const ApiError& e);
void replyError(httplib::Response& res, const ApiError& e);
void replyJson(httplib::Response& res, const nlohmann::json& body, int status = 200);

// Strong ETag of a body's identity (not its bytes: the caller names what determines them).
[[nodiscard]] std::string etagOf(std::string_view identity);
// True (and a 304 set on res) when the request's If-None-Match holds `etag`.
bool notModified(const httplib::Request& req, httplib::Response& res, const std::string& etag);
// Sets ETag and Cache-Control for a body that never changes under that ETag.
void setImmutable(httplib::Response& res, const std::string& etag);
// Sets Cache-Control for a body that changes (state of a growing trace, listings).
void setNoStore(httplib::Response& res);

// The reason phrase's short form for logs and error bodies ("Not Found").
[[nodiscard]] std::string_view statusText(int status);

}  // namespace hyposcope::server
