#include "trace_output.hpp"

#include <filesystem>
#include <fstream>

#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_json.hpp"
#include "hyposcope/trace/trace_metadata.hpp"

namespace hyposcope::cli {

namespace {

// One JSON object per event, written as the search runs.
class JsonLinesSink final : public TraceSink {
 public:
  explicit JsonLinesSink(std::ofstream out) : out_(std::move(out)) {}
  void record(const Event& event) override { out_ << eventToJson(event).dump() << '\n'; }
  void finish() override { out_.flush(); }

 private:
  std::ofstream out_;
};

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

Result<std::unique_ptr<TraceSink>> openTraceOutput(const std::string& file, const Problem& problem) {
  const nlohmann::json metadata = traceMetadata(problem);  // names problem.sourceFile
  if (endsWith(file, ".jsonl")) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) return makeError(ErrorKind::Io, file + ": cannot open for writing");
    out << metadata.dump() << '\n';  // the first line describes the run
    return std::unique_ptr<TraceSink>(std::make_unique<JsonLinesSink>(std::move(out)));
  }
  auto sink = TraceFileSink::create(file, metadata);
  if (!sink.ok()) return sink.error();
  return std::unique_ptr<TraceSink>(std::move(sink.value()));
}

}  // namespace hyposcope::cli
