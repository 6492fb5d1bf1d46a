// The journal of a benchmark in progress (kBenchJournalFile, JSON Lines): a header with the
// dataset and settings, one line per session (each start of `hyposcope bench`), one line per
// finished run, flushed as it is written. A killed benchmark keeps every finished run, and
// `--resume` continues from it (docs/benchmark.md, "Resuming").
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hyposcope/bench/benchmark.hpp"
#include "hyposcope/base/result.hpp"

namespace hyposcope::bench {

inline constexpr const char* kJournalFormat = "hyposcope-bench-partial";
inline constexpr int kJournalVersion = 1;

// What a journal's runs belong to; a resumed benchmark must agree on all of it.
struct JournalHeader {
  std::string datasetName;
  std::string datasetPath;  // absolute
  std::size_t datasetProblems = 0;
  std::string fingerprint;  // datasetFingerprint() of the dataset folder
  BenchSettings settings;
  Shard shard;
};

struct JournalContents {
  JournalHeader header;
  std::vector<RunEnvironment> sessions;  // wallTime: the session_time of the session's last run
  std::vector<RunRecord> runs;           // in the order they finished
  std::uintmax_t completeBytes = 0;      // the file up to its last newline
  std::size_t incompleteLine = 0;        // 1-based number of a last line without its newline
};

// Reads a journal. nullopt when it holds no complete line (killed before the header was out);
// an error naming the file and line for anything else that is not what the writer writes.
[[nodiscard]] Result<std::optional<JournalContents>> readJournal(const std::filesystem::path& file);

// Why `journal` cannot be continued by a benchmark with `now` on the build in `build`, whose
// problem ids (relative paths, in index order) are `problemIds`; "" when it can.
[[nodiscard]] std::string journalMismatch(const JournalContents& journal, const JournalHeader& now,
                                          const RunEnvironment& build,
                                          const std::vector<std::string>& problemIds);

// FNV-1a 64 over every file under `root` (sorted relative path, size, bytes), as
// "fnv1a64:<16 hex digits>". Files of `outputDir`, when it lies inside root, are left out: the
// journal grows while the benchmark runs.
[[nodiscard]] std::string datasetFingerprint(const std::filesystem::path& root,
                                             const std::filesystem::path& outputDir);

// Appends lines to a journal, each written whole and flushed before the call returns.
class JournalWriter {
 public:
  // A new journal with its header line (an existing file is replaced).
  [[nodiscard]] static Result<JournalWriter> create(const std::filesystem::path& file,
                                                    const JournalHeader& header);
  // An existing journal, first cut back to `completeBytes` (dropping an incomplete last line).
  [[nodiscard]] static Result<JournalWriter> append(const std::filesystem::path& file,
                                                    std::uintmax_t completeBytes);
  JournalWriter(JournalWriter&& other) noexcept;
  JournalWriter& operator=(JournalWriter&& other) noexcept;
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  ~JournalWriter();

  [[nodiscard]] Result<void> session(const RunEnvironment& environment);
  // sessionTime: s since this session started, when the run finished.
  [[nodiscard]] Result<void> run(const RunRecord& record, double sessionTime);

 private:
  JournalWriter(std::FILE* f, std::filesystem::path file) : f_(f), file_(std::move(file)) {}
  [[nodiscard]] Result<void> line(const std::string& text);
  std::FILE* f_ = nullptr;
  std::filesystem::path file_;
};

}  // namespace hyposcope::bench
