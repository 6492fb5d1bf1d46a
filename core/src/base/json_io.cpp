#include "base/json_io.hpp"

#include <fstream>
#include <sstream>

namespace hyposcope::jsonio {

using nlohmann::json;

Error fieldError(ErrorKind kind, const std::string& source, const std::string& field,
                 const std::string& what) {
  return makeError(kind, source + ": " + field + ": " + what);
}

Result<std::string> readText(const std::filesystem::path& file, const char* what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    return makeError(ErrorKind::Io, file.string() + ": no such file (expected a " + what + ")");
  }
  std::ifstream is(file, std::ios::binary);
  if (!is) return makeError(ErrorKind::Io, file.string() + ": cannot open for reading");
  std::stringstream ss;
  ss << is.rdbuf();
  if (is.bad()) return makeError(ErrorKind::Io, file.string() + ": read failed");
  return ss.str();
}

Result<json> parseJson(const std::string& text, const std::string& source) {
  try {
    json j = json::parse(text);
    if (!j.is_object())
      return makeError(ErrorKind::Parse, source + ": expected a JSON object at the top level");
    return j;
  } catch (const json::parse_error& e) {
    // Turn the byte offset into line:column for the message.
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    return makeError(ErrorKind::Parse, source + ":" + std::to_string(line) + ":" +
                                           std::to_string(col) + ": invalid JSON (" + e.what() +
                                           ")");
  } catch (const json::out_of_range& e) {
    // A number beyond a double's range (1E10019) is out_of_range, not parse_error, and has no offset.
    return makeError(ErrorKind::Parse, source + ": invalid JSON (" + e.what() + ")");
  }
}

Result<void> checkKeys(const json& obj, const std::set<std::string>& allowed,
                       const std::string& source, const std::string& where) {
  for (const auto& item : obj.items()) {
    if (allowed.count(item.key()) == 0) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      const std::string field = where.empty() ? item.key() : where + "." + item.key();
      return fieldError(ErrorKind::Invalid, source, field,
                        "unknown key (expected one of: " + list + ")");
    }
  }
  return {};
}

Result<void> checkHeader(const json& j, const char* format, int version,
                         const std::string& source) {
  const auto f = j.find("format");
  if (f == j.end() || !f->is_string() || f->get<std::string>() != format) {
    return makeError(ErrorKind::Version, source + ": \"format\" is " +
                                             (f == j.end() ? "missing" : f->dump()) +
                                             ", expected \"" + format + "\"");
  }
  const auto v = j.find("version");
  if (v == j.end() || !v->is_number_integer() || v->get<std::int64_t>() != version) {
    return makeError(ErrorKind::Version,
                     source + ": \"version\" is " + (v == j.end() ? "missing" : v->dump()) +
                         ", this reader knows version " + std::to_string(version));
  }
  return {};
}

Result<void> writeText(const std::string& text, const std::filesystem::path& file) {
  std::ofstream os(file, std::ios::binary | std::ios::trunc);
  if (!os) return makeError(ErrorKind::Io, file.string() + ": cannot open for writing");
  os << text;
  os.close();
  if (!os) return makeError(ErrorKind::Io, file.string() + ": write failed");
  return {};
}

}  // namespace hyposcope::jsonio
