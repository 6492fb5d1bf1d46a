#include "http_reply.hpp"

#include <cstdio>

namespace hyposcope::server {

nlohmann::json errorJson(const ApiError& e) {
  nlohmann::json err = {{"status", e.status}, {"error", statusText(e.status)}, {"message", e.message}};
  err["parameter"] = e.parameter.empty() ? nlohmann::json(nullptr) : nlohmann::json(e.parameter);
  return {{"error", err}};
}

void replyError(httplib::Response& res, const ApiError& e) {
  res.status = e.status;
  // Messages quote what the client sent (a parameter, an id), which may be invalid UTF-8.
  res.set_content(errorJson(e).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
  res.set_header("Cache-Control", "no-store");
}

void replyJson(httplib::Response& res, const nlohmann::json& body, int status) {
  res.status = status;
  // Non-finite numbers never reach here (the core's JSON views write them as strings); replace
  // invalid UTF-8 in names from files rather than throwing.
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
}

std::string etagOf(std::string_view identity) {
  // FNV-1a 64: collisions only matter within one ETag space, where identities are distinct strings.
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : identity) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "\"%016llx\"", static_cast<unsigned long long>(h));
  return buf;
}

bool notModified(const httplib::Request& req, httplib::Response& res, const std::string& etag) {
  if (!req.has_header("If-None-Match")) return false;
  const std::string header = req.get_header_value("If-None-Match");
  if (header != "*" && header.find(etag) == std::string::npos) return false;
  res.status = 304;
  res.set_header("ETag", etag);
  return true;
}

void setImmutable(httplib::Response& res, const std::string& etag) {
  res.set_header("ETag", etag);
  // A step of a trace never changes once it exists; a day is long enough for a session of
  // debugging and short enough that a replaced trace file is seen again.
  res.set_header("Cache-Control", "private, max-age=86400");
}

void setNoStore(httplib::Response& res) { res.set_header("Cache-Control", "no-store"); }

std::string_view statusText(int status) {
  switch (status) {
    case 200: return "OK";
    case 201: return "Created";
    case 202: return "Accepted";
    case 304: return "Not Modified";
    case 400: return "Bad Request";
    case 403: return "Forbidden";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 409: return "Conflict";
    case 413: return "Payload Too Large";
    case 429: return "Too Many Requests";
    case 500: return "Internal Server Error";
    case 503: return "Service Unavailable";
    default: return "Error";
  }
}

}  // namespace hyposcope::server
