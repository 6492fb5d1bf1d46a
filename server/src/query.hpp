// Query parameters, read and checked: unknown names, repeated names, non-numbers and values out
// of range are refused with a 400 that names the parameter. The first error is kept; later reads
// return nullopt, so a handler reads everything and checks ok() once.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <httplib.h>

#include "http_reply.hpp"

namespace hyposcope::server {

class QueryReader {
 public:
  // Refuses any parameter not in `allowed`, and any given twice.
  QueryReader(const httplib::Request& req, std::initializer_list<std::string_view> allowed);

  [[nodiscard]] bool has(std::string_view name) const;
  [[nodiscard]] std::optional<std::string> text(std::string_view name, std::size_t maxLength = 4096);
  [[nodiscard]] std::optional<std::uint64_t> unsignedInt(std::string_view name, std::uint64_t max);
  [[nodiscard]] std::optional<std::int64_t> integer(std::string_view name, std::int64_t min, std::int64_t max);
  [[nodiscard]] std::optional<double> number(std::string_view name, double min, double max);
  // "true"/"1" or "false"/"0".
  [[nodiscard]] std::optional<bool> flag(std::string_view name);
  // One of `choices`.
  [[nodiscard]] std::optional<std::string> choice(std::string_view name, std::initializer_list<std::string_view> choices);
  // Records an error found by the handler itself (keeps the first).
  void fail(ApiError error);
  // A required parameter that is absent.
  void require(std::string_view name);

  [[nodiscard]] bool ok() const { return !error_; }
  [[nodiscard]] const ApiError& error() const { return *error_; }

 private:
  const std::string* raw(std::string_view name) const;
  std::multimap<std::string, std::string> params_;  // from the target's query only, never the body
  std::optional<ApiError> error_;
};

// The query of a request target ("/p?a=1&b=x%2Cy" -> a: 1, b: x,y), '+' read as a space.
// httplib's own params also hold a form-encoded body's fields; a query must not.
[[nodiscard]] std::multimap<std::string, std::string> parseQuery(std::string_view target);
[[nodiscard]] std::string percentDecode(std::string_view text);
// Splits "a,b,c" (empty items dropped).
[[nodiscard]] std::vector<std::string> splitList(std::string_view text, char separator = ',');
// A whole-string decimal number, or nullopt (no locale, no trailing characters, finite).
[[nodiscard]] std::optional<double> parseNumber(std::string_view text);
[[nodiscard]] std::optional<std::uint64_t> parseUnsigned(std::string_view text);

}  // namespace hyposcope::server
