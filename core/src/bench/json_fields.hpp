// The benchmark's JSON pieces shared by results.json (report_json.cpp) and the partial file of
// an unfinished run (journal.cpp): one run, one source, the settings, and a reader of fields
// whose errors name the file and the field.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "hyposcope/bench/benchmark.hpp"
#include "base/json_io.hpp"

namespace hyposcope::benchjson {

using json = nlohmann::json;
// Written with keys in the documented order (format and version first); read order-free.
using ojson = nlohmann::ordered_json;

// Reads fields of the parsed JSON; the first problem found is kept and later reads return
// defaults, so the parser reads straight through and checks once at the end.
class FieldReader {
 public:
  explicit FieldReader(std::string source) : source_(std::move(source)) {}
  [[nodiscard]] const std::optional<Error>& error() const { return error_; }

  const json* object(const json& o, const char* key, const std::string& where) {
    const json* v = find(o, key, where);
    if (v && !v->is_object()) return fail(where, key, "expected an object"), nullptr;
    return v;
  }
  const json* array(const json& o, const char* key, const std::string& where) {
    const json* v = find(o, key, where);
    if (v && !v->is_array()) return fail(where, key, "expected an array"), nullptr;
    return v;
  }
  std::string str(const json& o, const char* key, const std::string& where) {
    const json* v = find(o, key, where);
    if (!v) return "";
    if (!v->is_string()) return fail(where, key, "expected a string"), "";
    return v->get<std::string>();
  }
  bool boolean(const json& o, const char* key, const std::string& where) {
    const json* v = find(o, key, where);
    if (!v) return false;
    if (!v->is_boolean()) return fail(where, key, "expected true or false"), false;
    return v->get<bool>();
  }
  // A finite number; `nullValue` is returned for JSON null when nulls are allowed.
  double num(const json& o, const char* key, const std::string& where,
             std::optional<double> nullValue = std::nullopt) {
    const json* v = find(o, key, where);
    if (!v) return 0.0;
    if (v->is_null() && nullValue) return *nullValue;
    if (!v->is_number()) return fail(where, key, "expected a number"), 0.0;
    const double d = v->get<double>();
    if (!std::isfinite(d)) return fail(where, key, "expected a finite number"), 0.0;
    return d;
  }
  std::uint64_t count(const json& o, const char* key, const std::string& where) {
    const json* v = find(o, key, where);
    if (!v) return 0;
    if (!v->is_number_unsigned() && !(v->is_number_integer() && v->get<std::int64_t>() >= 0)) {
      return fail(where, key, "expected a non-negative integer"), 0;
    }
    return v->get<std::uint64_t>();
  }
  void keys(const json& o, const std::set<std::string>& allowed, const std::string& where) {
    if (error_) return;
    if (auto r = jsonio::checkKeys(o, allowed, source_, where); !r.ok()) error_ = r.error();
  }
  void fail(const std::string& where, const std::string& key, const std::string& what) {
    if (!error_) {
      error_ = jsonio::fieldError(ErrorKind::Invalid, source_,
                                  where.empty() ? key : where + "." + key, what);
    }
  }

 private:
  const json* find(const json& o, const char* key, const std::string& where) {
    if (error_) return nullptr;
    const auto it = o.find(key);
    if (it == o.end()) return fail(where, key, "missing"), nullptr;
    return &*it;
  }
  std::string source_;
  std::optional<Error> error_;
};

[[nodiscard]] ojson number(double v);  // null when not finite
[[nodiscard]] ojson sampleJson(const SampleSummary& s);
[[nodiscard]] ojson runJson(const RunRecord& r);
[[nodiscard]] ojson sourceJson(const RunEnvironment& e);
[[nodiscard]] ojson settingsJson(const BenchSettings& settings);
// Read what the writers above write; the first problem is kept in `f` (check f.error()).
[[nodiscard]] RunRecord parseRun(FieldReader& f, const json& j, const std::string& where);
[[nodiscard]] RunEnvironment parseSource(FieldReader& f, const json& j, const std::string& where);
[[nodiscard]] BenchSettings parseSettings(FieldReader& f, const json& j, const std::string& where);

}  // namespace hyposcope::benchjson
