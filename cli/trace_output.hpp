// Opens the trace sink `hyposcope plan --trace FILE` writes to.
#pragma once

#include <memory>
#include <string>

#include "hyposcope/problem/problem.hpp"
#include "hyposcope/trace/trace_sink.hpp"

namespace hyposcope::cli {

// FILE ending in .jsonl: one JSON object per event; anything else: a binary trace file.
// The metadata names the problem's file (Problem::sourceFile), so the trace finds it again.
[[nodiscard]] Result<std::unique_ptr<TraceSink>> openTraceOutput(const std::string& file, const Problem& problem);

}  // namespace hyposcope::cli
