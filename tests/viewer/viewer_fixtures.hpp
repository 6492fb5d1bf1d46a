// Recorded searches of every mode for the viewer's GL-free tests, and trace files made from them.
#pragma once

#include <filesystem>
#include <string>

#include <unistd.h>

#include "core/planner_fixtures.hpp"
#include "hyposcope/session/debug_session.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "hyposcope/trace/trace_sink.hpp"

namespace hyposcope::testing {

inline Problem viewerProblem(Mode mode, std::uint64_t seed = 5) {
  Problem p = randomProblem(seed, 3);
  p.planner.mode = mode;
  p.planner.rerouteMaxExpansions = 2000;
  return p;
}

inline Trace recordTrace(const Problem& p, std::int64_t maxExpansions = 0) {
  RecordingSink sink;
  StopCondition stop;
  stop.maxExpansions = maxExpansions;
  (void)makePlanner(p.planner.mode)->solve(p, stop, &sink);
  return Trace::fromEvents(traceMetadata(p), sink.take());
}

inline DebugSession recordedSession(Mode mode, std::uint64_t seed = 5) {
  const Problem p = viewerProblem(mode, seed);
  return DebugSession::fromTrace(recordTrace(p, mode == Mode::PEH ? 60 : 0), p);
}

inline std::filesystem::path viewerTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("hyposcope_viewer_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace hyposcope::testing
