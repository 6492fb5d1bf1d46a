// The map YAML of a ROS map, parsed by yaml-cpp (the library map_server itself uses) so that every
// YAML spelling map_server reads is read here too: block and flow sequences, quoting, comments,
// anchors. On top of yaml-cpp come hyposcope's stricter rules (docs/formats.md, "ROS maps").
#include "ros_map_yaml.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

namespace hyposcope {
namespace {

constexpr std::array<const char*, 8> kKnownKeys = {"image",  "resolution",      "origin",
                                                   "negate", "occupied_thresh", "free_thresh",
                                                   "mode",   kRawCostsKey};

bool isKnownKey(const std::string& key) {
  for (const char* k : kKnownKeys) {
    if (key == k) return true;
  }
  return false;
}

// strtod rather than yaml-cpp's as<double>, which fails on "nan" or "1e999" without a reason: here
// they parse and are then refused as not finite, saying so.
bool parseDouble(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

// What a node is, for "got ..." in messages: a scalar's text in quotes, else its kind.
std::string shown(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a sequence";
  if (n.IsMap()) return "a map";
  return "nothing";
}

int lineOf(const YAML::Node& n) {
  return n.Mark().is_null() ? 0 : n.Mark().line + 1;
}

// Records where a document starts and ignores its content.
class DocumentStart : public YAML::EventHandler {
 public:
  YAML::Mark mark;
  void OnDocumentStart(const YAML::Mark& m) override { mark = m; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// Where a second document starts, if the text has one (or text yaml-cpp takes for one, such as a
// stray ',' after a flow map). Not YAML::LoadAll: on such a ',' yaml-cpp 0.7's LoadAll adds
// empty documents forever until memory runs out (yaml-cpp issue 1040); here the parser is asked
// for two documents at most.
std::optional<YAML::Mark> secondDocument(const std::string& text) {
  std::istringstream is(text);
  YAML::Parser parser(is);
  DocumentStart first;
  DocumentStart second;
  if (!parser.HandleNextDocument(first) || !parser.HandleNextDocument(second)) return std::nullopt;
  return second.mark;
}

class MapYamlReader {
 public:
  MapYamlReader(const std::string& text, const std::string& source)
      : text_(text), source_(source), bom_(text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0) {}

  Result<RosMapYaml> read() const;

 private:
  Result<RosMapYaml> readDocument(const YAML::Node& doc) const;
  Result<void> readEntry(const std::string& key, const YAML::Node& keyNode, const YAML::Node& v,
                         RosMapYaml& out) const;
  Result<void> readOrigin(const YAML::Node& keyNode, const YAML::Node& v, Pose2& out) const;
  bool unterminatedQuote(const YAML::Node& n) const;

  Error error(ErrorKind kind, int line, const std::string& what) const {
    if (line <= 0) return makeError(kind, source_ + ": " + what);
    return makeError(kind, source_ + ":" + std::to_string(line) + ": " + what);
  }

  const std::string& text_;
  const std::string& source_;
  std::size_t bom_;  // yaml-cpp's marks count bytes after a UTF-8 byte order mark
};

Result<RosMapYaml> MapYamlReader::read() const {
  try {
    const YAML::Node doc = YAML::Load(text_);
    if (const auto next = secondDocument(text_)) {
      const std::size_t at = bom_ + static_cast<std::size_t>(std::max(next->pos, 0));
      if (at < text_.size() && text_.compare(at, 3, "---") == 0) {
        return error(ErrorKind::Parse, next->line + 1,
                     "a second YAML document ('---'): a map YAML holds one");
      }
      const std::string what = at < text_.size() ? std::string{'\'', text_[at], '\''} : "text";
      return error(ErrorKind::Parse, next->line + 1,
                   "YAML syntax error at column " + std::to_string(next->column + 1) +
                       ": unexpected " + what + " after the map");
    }
    return readDocument(doc);
  } catch (const YAML::DeepRecursion&) {
    // No line: yaml-cpp's mark here is where its scanner had read to, often the end of the text.
    return error(ErrorKind::Parse, 0, "YAML nested more deeply than yaml-cpp allows");
  } catch (const YAML::Exception& e) {
    if (e.mark.is_null()) return error(ErrorKind::Parse, 0, "YAML syntax error: " + e.msg);
    return error(ErrorKind::Parse, e.mark.line + 1,
                 "YAML syntax error at column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  } catch (const std::exception& e) {
    return error(ErrorKind::Parse, 0, std::string("cannot read the YAML: ") + e.what());
  }
}

Result<RosMapYaml> MapYamlReader::readDocument(const YAML::Node& doc) const {
  RosMapYaml out;
  if (doc.IsNull()) return error(ErrorKind::Invalid, 0, "missing required key 'image'");
  if (!doc.IsMap()) {
    if (unterminatedQuote(doc))
      return error(ErrorKind::Parse, lineOf(doc), "unterminated quoted string");
    return error(ErrorKind::Parse, lineOf(doc), "expected 'key: value' pairs, got " + shown(doc));
  }
  std::set<std::string> seen;
  for (const auto& entry : doc) {  // by value from yaml-cpp's iterator: `it->first` would dangle
    const YAML::Node& keyNode = entry.first;
    const int line = lineOf(keyNode);
    if (!keyNode.IsScalar() || keyNode.Scalar().empty())
      return error(ErrorKind::Parse, line, "expected a key name, got " + shown(keyNode));
    if (unterminatedQuote(keyNode)) return error(ErrorKind::Parse, line, "unterminated quoted key");
    const std::string& key = keyNode.Scalar();
    if (!isKnownKey(key)) {
      return error(ErrorKind::Invalid, line,
                   "unknown key '" + key +
                       "' (expected image, resolution, origin, negate, occupied_thresh, "
                       "free_thresh, mode" +
                       (key == "<<" ? "; YAML merge keys are not supported)" : ")"));
    }
    if (!seen.insert(key).second)
      return error(ErrorKind::Invalid, line, "duplicate key '" + key + "'");
    if (auto r = readEntry(key, keyNode, entry.second, out); !r.ok()) return r.error();
  }
  for (const char* required : {"image", "resolution", "origin"}) {
    if (seen.count(required) == 0)
      return error(ErrorKind::Invalid, 0, std::string("missing required key '") + required + "'");
  }
  const auto& m = out.meta;
  if (m.freeThresh < 0.0 || m.occupiedThresh > 1.0 || !(m.freeThresh < m.occupiedThresh)) {
    return error(ErrorKind::Invalid, 0,
                 "thresholds free_thresh " + formatShortestDouble(m.freeThresh) +
                     ", occupied_thresh " + formatShortestDouble(m.occupiedThresh) +
                     ": expected 0 <= free_thresh < occupied_thresh <= 1");
  }
  if (out.rawCosts && m.mode != RosMapMode::Raw) {
    return error(ErrorKind::Invalid, 0,
                 std::string(kRawCostsKey) + " is only meaningful with mode: raw");
  }
  return out;
}

Result<void> MapYamlReader::readEntry(const std::string& key, const YAML::Node& keyNode,
                                      const YAML::Node& v, RosMapYaml& out) const {
  const int line = lineOf(keyNode);
  if (unterminatedQuote(v))
    return error(ErrorKind::Parse, lineOf(v), key + ": unterminated quoted string");
  const std::string text = v.IsScalar() ? v.Scalar() : std::string();
  auto number = [&](double& dst) -> Result<void> {
    if (!v.IsScalar() || !parseDouble(text, dst) || !std::isfinite(dst))
      return error(ErrorKind::Invalid, line, key + ": expected a finite number, got " + shown(v));
    return {};
  };
  if (key == "image") {
    if (!v.IsScalar() || text.empty())
      return error(ErrorKind::Invalid, line, "image: expected a file name, got " + shown(v));
    out.meta.image = text;
  } else if (key == "resolution") {
    if (auto r = number(out.meta.resolution); !r.ok()) return r;
    if (out.meta.resolution <= 0.0) {
      return error(ErrorKind::Invalid, line,
                   "resolution: expected a value > 0 (m/cell), got " + text);
    }
  } else if (key == "origin") {
    return readOrigin(keyNode, v, out.meta.origin);
  } else if (key == "negate" || key == kRawCostsKey) {
    const bool isFalse = v.IsScalar() && (text == "0" || text == "false");
    const bool isTrue = v.IsScalar() && (text == "1" || text == "true");
    if (!isFalse && !isTrue) {
      return error(ErrorKind::Invalid, line,
                   key + ": expected 0, 1, true or false, got " + shown(v));
    }
    (key == "negate" ? out.meta.negate : out.rawCosts) = isTrue;
  } else if (key == "occupied_thresh") {
    return number(out.meta.occupiedThresh);
  } else if (key == "free_thresh") {
    return number(out.meta.freeThresh);
  } else if (key == "mode") {
    if (v.IsScalar() && text == "trinary") {
      out.meta.mode = RosMapMode::Trinary;
    } else if (v.IsScalar() && text == "scale") {
      out.meta.mode = RosMapMode::Scale;
    } else if (v.IsScalar() && text == "raw") {
      out.meta.mode = RosMapMode::Raw;
    } else {
      return error(ErrorKind::Invalid, line,
                   "mode: expected trinary, scale or raw, got " + shown(v));
    }
  }
  return {};
}

// A sequence of three finite numbers, flow ([x, y, yaw]) or block (one "- v" per line).
Result<void> MapYamlReader::readOrigin(const YAML::Node& keyNode, const YAML::Node& v,
                                       Pose2& out) const {
  const int line = lineOf(keyNode);
  if (!v.IsSequence())
    return error(ErrorKind::Parse, line, "origin: expected [x, y, yaw], got " + shown(v));
  std::vector<double> parts;
  for (const YAML::Node& item : v) {
    if (unterminatedQuote(item))
      return error(ErrorKind::Parse, lineOf(item), "origin: unterminated quoted string");
    double d = 0.0;
    if (!item.IsScalar() || !parseDouble(item.Scalar(), d) || !std::isfinite(d)) {
      return error(ErrorKind::Invalid, lineOf(item),
                   "origin: expected three finite numbers [x, y, yaw], got " + shown(item));
    }
    parts.push_back(d);
  }
  if (parts.size() != 3) {
    return error(ErrorKind::Invalid, line,
                 "origin: expected three numbers [x, y, yaw], got " + std::to_string(parts.size()));
  }
  out = Pose2{parts[0], parts[1], parts[2]};
  return {};
}

// yaml-cpp 0.7 ends a quoted scalar that reaches the end of the text without its closing quote
// and raises no error, so `image: "a.pgm` would swallow the rest of the file. Checked here from the
// node's opening quote: a closing one must follow (`\"` escapes in double, `''` in single quotes).
bool MapYamlReader::unterminatedQuote(const YAML::Node& n) const {
  if (!n.IsScalar() || n.Mark().is_null()) return false;
  std::size_t i = bom_ + static_cast<std::size_t>(n.Mark().pos);
  // The mark is at the node's properties, if any: skip `&anchor` and `!tag` and the blanks after.
  while (i < text_.size() && (text_[i] == '&' || text_[i] == '!')) {
    while (i < text_.size() && text_[i] != ' ' && text_[i] != '\t' && text_[i] != '\n') ++i;
    while (i < text_.size() &&
           (text_[i] == ' ' || text_[i] == '\t' || text_[i] == '\n' || text_[i] == '\r'))
      ++i;
  }
  if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\'')) return false;
  const char quote = text_[i];
  for (++i; i < text_.size(); ++i) {
    if (quote == '"' && text_[i] == '\\') {
      ++i;
    } else if (text_[i] == quote) {
      if (quote == '\'' && i + 1 < text_.size() && text_[i + 1] == '\'') {
        ++i;
      } else {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

std::string formatShortestDouble(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

Result<RosMapYaml> readRosMapYamlText(const std::string& text, const std::string& source) {
  return MapYamlReader(text, source).read();
}

Result<RosMapMeta> parseRosMapYaml(const std::string& text, const std::string& sourceName) {
  auto r = readRosMapYamlText(text, sourceName);
  if (!r.ok()) return r.error();
  return r->meta;
}

}  // namespace hyposcope
