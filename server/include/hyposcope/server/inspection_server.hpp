// The HTTP inspection server behind `hyposcope serve`: the JSON API under /api/v1 (datasets,
// plans, traces, states, navigation, snapshots) and the static web inspector (web/).
// docs/server.md describes every endpoint, the limits and the threads.
//
// The tests run it in process: create(), bind() on port 0 (any free port), run() on a thread of
// their own, requests with the httplib client, stop(). The executable (main.cpp) does the same
// with the command line's options and stops on SIGINT or SIGTERM.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "hyposcope/base/result.hpp"

namespace hyposcope {
class TraceSink;
}

namespace hyposcope::server {

struct ServerOptions {
  std::string host = "127.0.0.1";  // --host: another address (0.0.0.0) listens beyond this machine
  int port = 8080;                 // 0: any free port (bind() says which)
  std::vector<std::filesystem::path> dataDirs;  // dataset folders (index.json); --data, repeatable
  std::filesystem::path tracesDir = "hyposcope-traces";  // where plans and uploads are kept
  std::vector<std::filesystem::path> driveDirs;  // recorded drives (drive.json, or folders of them); --drives, repeatable
  std::filesystem::path webDir;   // empty: the web/ folder of the source tree this was built from
  std::filesystem::path benchDir;  // empty: tracesDir/bench (results of benchmarks run on request)
  int httpThreads = 24;        // connections served at once (browsers keep 6 open per host)
  int renderWorkers = 2;       // off-screen renderers, one EGL context each
  int planWorkers = 2;         // plans running at once
  int planQueue = 14;          // plans waiting beyond those; more are refused with 429
  double maxPlanSeconds = 30.0;               // cap of a plan's time limit
  std::size_t maxUploadBytes = 64u << 20;     // trace uploads; larger bodies get 413
  std::size_t maxJsonBytes = 1u << 20;        // JSON request bodies
  int maxImageSide = 4096;                    // snapshot width and height cap (pixels)
  std::size_t sessionCache = 8;               // open sessions kept (running plans are never closed)
  std::size_t snapshotCacheBytes = 64u << 20;  // recent snapshots kept in memory
  std::size_t benchMaxProblems = 8;           // a benchmark run on request plans at most this many problems
  std::ostream* log = nullptr;                 // one line per request; null: stderr
  // Tests only: a sink that also gets each plan's events on its planning thread (one that blocks
  // holds the plan mid-search). Empty: none.
  std::function<std::shared_ptr<TraceSink>(const std::string& traceId)> planObserver;
};

// Parses `hyposcope serve` arguments. `help` is set (and nothing else checked) for --help.
struct ParsedServerArgs {
  ServerOptions options;
  bool help = false;
};
[[nodiscard]] Result<ParsedServerArgs> parseServerArgs(std::span<const std::string> args);
[[nodiscard]] const char* serverHelp();

class InspectionServer {
 public:
  // Reads the datasets, scans the traces folder and starts the render and plan workers. Fails
  // (naming the folder) when a dataset cannot be read or the traces folder cannot be created.
  [[nodiscard]] static Result<std::unique_ptr<InspectionServer>> create(ServerOptions options);
  ~InspectionServer();
  InspectionServer(const InspectionServer&) = delete;
  InspectionServer& operator=(const InspectionServer&) = delete;

  // Binds options.host:options.port; returns the port bound (the free one when port is 0).
  [[nodiscard]] Result<int> bind();
  // Serves until stop(); returns after the responses in flight are written and the plans have
  // ended (their trace files finished).
  void run();
  // Any thread, idempotent: cancels the plans, stops accepting connections; run() then returns.
  void stop();

  [[nodiscard]] const ServerOptions& options() const;
  // "EGL 1.5 (Mesa Project), surfaceless; llvmpipe ..." or why PNG snapshots are unavailable.
  [[nodiscard]] std::string renderDescription() const;

  struct Impl;

 private:
  explicit InspectionServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyposcope::server
