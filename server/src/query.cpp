#include "query.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace hyposcope::server {

std::vector<std::string> splitList(std::string_view text, char separator) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(separator, start), text.size());
    if (end > start) out.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::optional<double> parseNumber(std::string_view text) {
  if (text.empty()) return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::uint64_t> parseUnsigned(std::string_view text) {
  if (text.empty()) return std::nullopt;
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

std::string percentDecode(std::string_view text) {
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '+') {
      out += ' ';
    } else if (text[i] == '%' && i + 2 < text.size() && hex(text[i + 1]) >= 0 && hex(text[i + 2]) >= 0) {
      out += static_cast<char>(hex(text[i + 1]) * 16 + hex(text[i + 2]));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::multimap<std::string, std::string> parseQuery(std::string_view target) {
  std::multimap<std::string, std::string> out;
  const auto q = target.find('?');
  if (q == std::string_view::npos) return out;
  for (const auto& pair : splitList(target.substr(q + 1), '&')) {
    const auto eq = pair.find('=');
    out.emplace(percentDecode(pair.substr(0, eq)), eq == std::string::npos ? std::string() : percentDecode(pair.substr(eq + 1)));
  }
  return out;
}

QueryReader::QueryReader(const httplib::Request& req, std::initializer_list<std::string_view> allowed)
    : params_(parseQuery(req.target)) {
  for (auto it = params_.begin(); it != params_.end(); ++it) {
    if (std::find(allowed.begin(), allowed.end(), it->first) == allowed.end()) {
      std::string known;
      for (auto a : allowed) known += (known.empty() ? "" : ", ") + std::string(a);
      fail(badParameter(it->first, "unknown parameter '" + it->first + "'" +
                                       (known.empty() ? " (this endpoint takes none)" : " (known: " + known + ")")));
      return;
    }
    if (params_.count(it->first) > 1) {
      fail(badParameter(it->first, "parameter '" + it->first + "' is given more than once"));
      return;
    }
  }
}

const std::string* QueryReader::raw(std::string_view name) const {
  auto it = params_.find(std::string(name));
  return it == params_.end() ? nullptr : &it->second;
}

bool QueryReader::has(std::string_view name) const { return raw(name) != nullptr; }

void QueryReader::fail(ApiError error) {
  if (!error_) error_ = std::move(error);
}

void QueryReader::require(std::string_view name) {
  if (!has(name)) fail(badParameter(std::string(name), "parameter '" + std::string(name) + "' is required"));
}

std::optional<std::string> QueryReader::text(std::string_view name, std::size_t maxLength) {
  const std::string* v = raw(name);
  if (v == nullptr || error_) return std::nullopt;
  if (v->size() > maxLength) {
    fail(badParameter(std::string(name), "parameter '" + std::string(name) + "' is longer than " +
                                             std::to_string(maxLength) + " characters"));
    return std::nullopt;
  }
  return *v;
}

std::optional<std::uint64_t> QueryReader::unsignedInt(std::string_view name, std::uint64_t max) {
  const std::string* v = raw(name);
  if (v == nullptr || error_) return std::nullopt;
  const auto n = parseUnsigned(*v);
  if (!n || *n > max) {
    fail(badParameter(std::string(name), "parameter '" + std::string(name) + "' must be an integer in 0.." +
                                             std::to_string(max) + ", got '" + v->substr(0, 40) + "'"));
    return std::nullopt;
  }
  return n;
}

std::optional<std::int64_t> QueryReader::integer(std::string_view name, std::int64_t min, std::int64_t max) {
  const std::string* v = raw(name);
  if (v == nullptr || error_) return std::nullopt;
  std::int64_t n = 0;
  const auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), n);
  if (v->empty() || ec != std::errc() || ptr != v->data() + v->size() || n < min || n > max) {
    fail(badParameter(std::string(name), "parameter '" + std::string(name) + "' must be an integer in " +
                                             std::to_string(min) + ".." + std::to_string(max) + ", got '" +
                                             v->substr(0, 40) + "'"));
    return std::nullopt;
  }
  return n;
}

std::optional<double> QueryReader::number(std::string_view name, double min, double max) {
  const std::string* v = raw(name);
  if (v == nullptr || error_) return std::nullopt;
  const auto n = parseNumber(*v);
  if (!n || *n < min || *n > max) {
    char range[96];
    std::snprintf(range, sizeof range, "%g..%g", min, max);
    fail(badParameter(std::string(name), "parameter '" + std::string(name) + "' must be a number in " + range +
                                             ", got '" + v->substr(0, 40) + "'"));
    return std::nullopt;
  }
  return n;
}

std::optional<bool> QueryReader::flag(std::string_view name) {
  const auto v = choice(name, {"true", "false", "1", "0"});
  if (!v) return std::nullopt;
  return *v == "true" || *v == "1";
}

std::optional<std::string> QueryReader::choice(std::string_view name, std::initializer_list<std::string_view> choices) {
  const std::string* v = raw(name);
  if (v == nullptr || error_) return std::nullopt;
  if (std::find(choices.begin(), choices.end(), *v) != choices.end()) return *v;
  std::string list;
  for (auto c : choices) list += (list.empty() ? "" : ", ") + std::string(c);
  fail(badParameter(std::string(name), "parameter '" + std::string(name) + "' must be one of " + list + ", got '" +
                                           v->substr(0, 40) + "'"));
  return std::nullopt;
}

}  // namespace hyposcope::server
