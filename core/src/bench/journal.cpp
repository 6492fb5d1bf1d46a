// The journal of a benchmark in progress: written line by line as runs finish, read back by
// --resume, which keeps the recorded runs only when dataset, settings, shard and build agree.
#include "bench/journal.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>
#include <tuple>
#include <utility>

#include "bench/json_fields.hpp"
#include "base/json_io.hpp"

namespace hyposcope::bench {

namespace {

using benchjson::FieldReader;
using benchjson::json;
using benchjson::ojson;

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;
constexpr std::uint64_t kFnvPrime = 0x100000001b3ull;

void mixBytes(std::uint64_t& h, const char* data, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= kFnvPrime;
  }
}

void mixU64(std::uint64_t& h, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) {
    h ^= (v >> (8 * i)) & 0xFFu;
    h *= kFnvPrime;
  }
}

std::string hashString(std::uint64_t h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string settingsText(const BenchSettings& s) {
  std::ostringstream os;
  os << "modes ";
  for (std::size_t i = 0; i < s.modes.size(); ++i) os << (i ? "," : "") << modeName(s.modes[i]);
  os << ", hypotheses ";
  for (std::size_t i = 0; i < s.hypotheses.size(); ++i) os << (i ? "," : "") << s.hypotheses[i];
  os << ", time limit " << s.timeLimit << " s, epsilon " << s.epsilon;
  return os.str();
}

std::string buildText(const RunEnvironment& e) {
  return e.version + " " + e.gitRev + " " + e.buildType + " (" + e.compiler + ")";
}

ojson headerJson(const JournalHeader& h) {
  ojson j;
  j["format"] = kJournalFormat;
  j["version"] = kJournalVersion;
  j["dataset"] = {{"name", h.datasetName},
                  {"path", h.datasetPath},
                  {"problems", h.datasetProblems},
                  {"fingerprint", h.fingerprint}};
  j["settings"] = benchjson::settingsJson(h.settings);
  j["shard"] = {{"index", h.shard.index}, {"count", h.shard.count}};
  return j;
}

std::string dump(const ojson& j) {
  // File names and messages may hold bytes that are not UTF-8: replace them, never throw.
  return j.dump(-1, ' ', false, ojson::error_handler_t::replace);
}

JournalHeader parseHeader(FieldReader& f, const json& j) {
  JournalHeader h;
  f.keys(j, {"format", "version", "dataset", "settings", "shard"}, "");
  if (const json* d = f.object(j, "dataset", "")) {
    f.keys(*d, {"name", "path", "problems", "fingerprint"}, "dataset");
    h.datasetName = f.str(*d, "name", "dataset");
    h.datasetPath = f.str(*d, "path", "dataset");
    h.datasetProblems = f.count(*d, "problems", "dataset");
    h.fingerprint = f.str(*d, "fingerprint", "dataset");
  }
  if (const json* s = f.object(j, "settings", "")) {
    h.settings = benchjson::parseSettings(f, *s, "settings");
  }
  if (const json* s = f.object(j, "shard", "")) {
    f.keys(*s, {"index", "count"}, "shard");
    h.shard.index = f.count(*s, "index", "shard");
    h.shard.count = f.count(*s, "count", "shard");
    if (!f.error() && h.shard.index >= h.shard.count)
      f.fail("shard", "index", "must be below count");
  }
  return h;
}

}  // namespace

Result<std::optional<JournalContents>> readJournal(const std::filesystem::path& file) {
  auto text = jsonio::readText(file, "benchmark journal");
  if (!text.ok()) return text.error();
  const std::string& t = *text;
  const std::size_t lastNewline = t.rfind('\n');
  if (lastNewline == std::string::npos) return std::optional<JournalContents>();
  JournalContents out;
  out.completeBytes = lastNewline + 1;
  using Key = std::tuple<std::size_t, Mode, int>;
  std::set<Key> seen;
  std::size_t lineNo = 0;
  std::size_t pos = 0;
  for (; pos < out.completeBytes; ++lineNo) {
    const std::size_t end = t.find('\n', pos);
    const std::string line = t.substr(pos, end - pos);
    pos = end + 1;
    const std::string where = file.string() + " line " + std::to_string(lineNo + 1);
    if (line.empty()) continue;
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
      return makeError(ErrorKind::Parse, where + ": not a JSON object (the journal is damaged)");
    }
    FieldReader f(where);
    if (lineNo == 0) {
      if (auto h = jsonio::checkHeader(j, kJournalFormat, kJournalVersion, where); !h.ok())
        return h.error();
      out.header = parseHeader(f, j);
      if (f.error()) return *f.error();
      continue;
    }
    if (j.contains("session")) {
      f.keys(j, {"session"}, "");
      if (const json* s = f.object(j, "session", ""))
        out.sessions.push_back(benchjson::parseSource(f, *s, "session"));
      if (f.error()) return *f.error();
      continue;
    }
    f.keys(j, {"run", "session_time"}, "");
    RunRecord r;
    if (const json* run = f.object(j, "run", "")) r = benchjson::parseRun(f, *run, "run");
    const double sessionTime = f.num(j, "session_time", "");
    if (f.error()) return *f.error();
    if (out.sessions.empty()) {
      return makeError(ErrorKind::Invalid, where + ": a run before any session line");
    }
    const BenchSettings& settings = out.header.settings;
    const auto counts = hypothesisCountsFor(r.mode, settings);
    if (std::find(settings.modes.begin(), settings.modes.end(), r.mode) == settings.modes.end() ||
        std::find(counts.begin(), counts.end(), r.hypotheses) == counts.end()) {
      return makeError(ErrorKind::Invalid, where + ": a run in " + std::string(modeName(r.mode)) +
                                               " with " + std::to_string(r.hypotheses) +
                                               " hypotheses is not in the journal's settings");
    }
    if (r.problemIndex >= out.header.datasetProblems) {
      return makeError(
          ErrorKind::Invalid,
          where + ": problem index " + std::to_string(r.problemIndex) + " is outside the dataset");
    }
    if (!seen.insert({r.problemIndex, r.mode, r.hypotheses}).second) {
      return makeError(ErrorKind::Invalid, where + ": " + r.problem + " in " +
                                               std::string(modeName(r.mode)) + " with " +
                                               std::to_string(r.hypotheses) +
                                               " hypotheses is recorded twice");
    }
    out.sessions.back().wallTime = sessionTime;
    out.runs.push_back(std::move(r));
  }
  if (out.completeBytes < t.size()) out.incompleteLine = lineNo + 1;
  return std::optional<JournalContents>(std::move(out));
}

std::string journalMismatch(const JournalContents& journal, const JournalHeader& now,
                            const RunEnvironment& build,
                            const std::vector<std::string>& problemIds) {
  const JournalHeader& was = journal.header;
  if (was.datasetName != now.datasetName || was.datasetPath != now.datasetPath ||
      was.datasetProblems != now.datasetProblems) {
    return "its runs are of dataset '" + was.datasetName + "' (" +
           std::to_string(was.datasetProblems) + " problems in " + was.datasetPath +
           "), this benchmark's of '" + now.datasetName + "' (" +
           std::to_string(now.datasetProblems) + " problems in " + now.datasetPath + ")";
  }
  if (was.fingerprint != now.fingerprint) {
    return "the files of dataset '" + now.datasetName + "' in " + now.datasetPath +
           " have changed since its runs were planned (content " + was.fingerprint + ", now " +
           now.fingerprint + ")";
  }
  if (!(was.settings == now.settings)) {
    return "its runs were planned with " + settingsText(was.settings) +
           "; this benchmark asks for " + settingsText(now.settings);
  }
  if (!(was.shard == now.shard)) {
    return "its runs are of shard " + std::to_string(was.shard.index) + "/" +
           std::to_string(was.shard.count) + ", this benchmark's of " +
           std::to_string(now.shard.index) + "/" + std::to_string(now.shard.count);
  }
  for (const RunEnvironment& s : journal.sessions) {
    if (s.version != build.version || s.gitRev != build.gitRev || s.buildType != build.buildType ||
        s.compiler != build.compiler) {
      return "its runs were planned by build " + buildText(s) + ", this is " + buildText(build) +
             " (one table would mix the outcomes of two programs)";
    }
  }
  for (const RunRecord& r : journal.runs) {
    if (r.problemIndex >= problemIds.size() || problemIds[r.problemIndex] != r.problem) {
      return "problem " + std::to_string(r.problemIndex) + " is " + r.problem +
             " there, but not in the dataset's index.json";
    }
    if (r.problemIndex % now.shard.count != now.shard.index) {
      return "problem " + std::to_string(r.problemIndex) + " (" + r.problem +
             ") is recorded there but is not in shard " + std::to_string(now.shard.index) + "/" +
             std::to_string(now.shard.count);
    }
  }
  return "";
}

std::string datasetFingerprint(const std::filesystem::path& root,
                               const std::filesystem::path& outputDir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(root, ec);
  fs::path skip;
  if (!outputDir.empty()) skip = fs::weakly_canonical(outputDir, ec);
  const std::set<std::string> outputs = {kBenchJournalFile,     kBenchJsonFile,
                                         kBenchCsvFile,         kBenchMarkdownFile,
                                         kBenchPathDurationSvg, kBenchPlanningTimeSvg};
  std::vector<std::pair<std::string, fs::path>> files;
  fs::recursive_directory_iterator it(base, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    std::error_code e2;
    if (it->is_directory(e2)) {
      if (!skip.empty() && it->path() == skip) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file(e2)) continue;
    // An output folder that is the dataset folder itself: leave out the benchmark's own files.
    if (!skip.empty() && it->path().parent_path() == skip &&
        outputs.count(it->path().filename().string())) {
      continue;
    }
    files.emplace_back(it->path().lexically_relative(base).generic_string(), it->path());
  }
  std::sort(files.begin(), files.end());
  std::uint64_t h = kFnvOffset;
  std::vector<char> buf(1 << 16);
  for (const auto& [rel, path] : files) {
    mixBytes(h, rel.data(), rel.size() + 1);  // with the terminating NUL between names
    std::ifstream in(path, std::ios::binary);
    std::uint64_t size = 0;
    while (in) {
      in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
      const auto n = static_cast<std::size_t>(in.gcount());
      mixBytes(h, buf.data(), n);
      size += n;
    }
    mixU64(h, size);
  }
  return hashString(h);
}

Result<JournalWriter> JournalWriter::create(const std::filesystem::path& file,
                                            const JournalHeader& header) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (f == nullptr) return makeError(ErrorKind::Io, file.string() + ": cannot open for writing");
  JournalWriter w(f, file);
  if (auto r = w.line(dump(headerJson(header))); !r.ok()) return r.error();
  return w;
}

Result<JournalWriter> JournalWriter::append(const std::filesystem::path& file,
                                            std::uintmax_t completeBytes) {
  std::error_code ec;
  if (std::filesystem::file_size(file, ec) != completeBytes) {
    std::filesystem::resize_file(file, completeBytes, ec);
    if (ec) {
      return makeError(
          ErrorKind::Io,
          file.string() + ": cannot cut off its incomplete last line: " + ec.message());
    }
  }
  std::FILE* f = std::fopen(file.c_str(), "ab");
  if (f == nullptr) return makeError(ErrorKind::Io, file.string() + ": cannot open for appending");
  return JournalWriter(f, file);
}

JournalWriter::JournalWriter(JournalWriter&& other) noexcept
    : f_(std::exchange(other.f_, nullptr)), file_(std::move(other.file_)) {}

JournalWriter& JournalWriter::operator=(JournalWriter&& other) noexcept {
  if (this != &other) {
    if (f_) std::fclose(f_);
    f_ = std::exchange(other.f_, nullptr);
    file_ = std::move(other.file_);
  }
  return *this;
}

JournalWriter::~JournalWriter() {
  if (f_) std::fclose(f_);
}

Result<void> JournalWriter::session(const RunEnvironment& environment) {
  ojson j;
  j["session"] = benchjson::sourceJson(environment);
  return line(dump(j));
}

Result<void> JournalWriter::run(const RunRecord& record, double sessionTime) {
  ojson j;
  j["run"] = benchjson::runJson(record);
  j["session_time"] = sessionTime;
  return line(dump(j));
}

Result<void> JournalWriter::line(const std::string& text) {
  // One write of the whole line, then a flush: a kill leaves at most this line incomplete.
  const std::string withNewline = text + "\n";
  if (std::fwrite(withNewline.data(), 1, withNewline.size(), f_) != withNewline.size() ||
      std::fflush(f_) != 0) {
    return makeError(ErrorKind::Io, file_.string() + ": write failed");
  }
  return {};
}

}  // namespace hyposcope::bench
