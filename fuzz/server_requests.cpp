// The server's request handling in process, without sockets: the routes are registered on an
// httplib::Server as the server does (server/src/routes.hpp) and each input is one HTTP request fed
// to httplib's own request parser and router through a stream in memory. Input: the request line's
// method and target ("GET /api/v1/traces/fixture/state?step=3"), a newline, then the body.
//
// The context is the server's, over the demo dataset and a traces folder holding two traces planned
// at start-up ("fixture" in GEGRH and "fixture_sh" in SH, for diffs) and "other" (trace_v3). Plans and benchmarks are refused after
// their requests are read and checked (their pools are stopped), and routes that plan or render
// on the GPU (figure.*, *.png) are left out: they would run for seconds per input. A 500 answer
// is a finding: it is how httplib and the server report an exception from a handler.
#include <sys/types.h>

#include <cstring>
#include <fstream>
#include <iostream>

#include <httplib.h>

#include "fuzz_support.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "routes.hpp"

using namespace hyposcope;
using namespace hyposcope::server;

namespace {

class MemoryStream final : public httplib::Stream {
 public:
  MemoryStream(std::string_view in, std::string& out) : in_(in), out_(out) {}
  bool is_readable() const override { return true; }
  bool is_writable() const override { return true; }
  ssize_t read(char* ptr, size_t size) override {
    const size_t n = std::min(size, in_.size() - pos_);
    std::memcpy(ptr, in_.data() + pos_, n);
    pos_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    out_.append(ptr, size);
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override { ip = "127.0.0.1", port = 40000; }
  void get_local_ip_and_port(std::string& ip, int& port) const override { ip = "127.0.0.1", port = 8080; }
  socket_t socket() const override { return INVALID_SOCKET; }

 private:
  std::string_view in_;
  size_t pos_ = 0;
  std::string& out_;
};

// httplib::Server's request handling (protected) over a stream of our own.
class InProcessServer final : public httplib::Server {
 public:
  std::string handle(std::string_view request) {
    std::string response;
    MemoryStream stream(request, response);
    bool closed = false;
    process_request(stream, true, closed, {});
    return response;
  }
};

void planFixture(const std::filesystem::path& file, Mode mode) {
  auto problem = readProblem(fuzz::sourceDir() / "datasets/demo/demo-d00_c02.json");
  if (!problem) std::abort();
  auto sink = TraceFileSink::create(file, traceMetadata(*problem));
  if (!sink) std::abort();
  StopCondition stop;
  stop.maxExpansions = 200;  // a short, deterministic search
  (void)makePlanner(mode)->solve(*problem, stop, sink->get());
  if (!(*sink)->close()) std::abort();
}

struct Harness {
  ServerContext ctx;
  InProcessServer http;

  Harness() {
    const auto traces = fuzz::scratchDir() / "traces";
    std::filesystem::create_directories(traces);
    planFixture(traces / "fixture.hpstrace", Mode::GEGRH);
    planFixture(traces / "fixture_sh.hpstrace", Mode::SH);  // the same problem: a diff of the two works
    std::filesystem::copy_file(fuzz::sourceDir() / "tests/data/traces/trace_v3.hpstrace", traces / "other.hpstrace");
    ctx.options.dataDirs = {fuzz::sourceDir() / "datasets/demo"};
    ctx.options.tracesDir = traces;
    ctx.options.benchDir = fuzz::scratchDir() / "bench";
    ctx.options.renderWorkers = 0;
    auto catalog = DatasetCatalog::open(ctx.options.dataDirs);
    if (!catalog) std::abort();
    ctx.catalog = std::move(*catalog);
    ctx.store = std::make_unique<TraceStore>(traces, ctx.options.sessionCache);
    if (!ctx.store->prepare()) std::abort();
    ctx.cache = std::make_unique<SnapshotCache>(ctx.options.snapshotCacheBytes);
    ctx.render = std::make_unique<RenderPool>(ctx.options.renderWorkers);
    ctx.plans = std::make_unique<PlanPool>(*ctx.store, 1, 1);
    ctx.plans->stopAccepting();
    ctx.bench = std::make_unique<BenchJobs>(ctx.options.benchDir);
    ctx.bench->shutdown();
    http.set_payload_max_length(std::max(ctx.options.maxUploadBytes, ctx.options.maxJsonBytes));
    registerMetaRoutes(http, ctx);
    registerDatasetRoutes(http, ctx);
    registerBenchRoutes(http, ctx);
    registerPlanRoutes(http, ctx);
    registerTraceRoutes(http, ctx);
    registerStateRoutes(http, ctx);
    registerSnapshotRoutes(http, ctx);
    for (const char* name : {"fixture.hpstrace", "fixture_sh.hpstrace", "other.hpstrace"}) {
      std::ifstream in(traces / name, std::ios::binary);
      kept.push_back({traces / name, std::string(std::istreambuf_iterator<char>(in), {})});
    }
  }

  // Inputs must not pile up state: uploads are forgotten again, bookmarks cut off the fixture.
  void tidy() {
    for (const auto& e : ctx.store->list()) {
      if (e->source != TraceSourceKind::Upload) continue;
      std::error_code ec;
      std::filesystem::remove(e->file, ec);
      ctx.store->remove(e->id);
    }
    for (const auto& [file, bytes] : kept) {
      if (std::filesystem::file_size(file) != bytes.size()) fuzz::writeScratch("traces/" + file.filename().string(), bytes);
    }
  }

  std::vector<std::pair<std::filesystem::path, std::string>> kept;  // the trace files as they were
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Harness* harness = new Harness();
  const std::string_view input = fuzz::asText(data, size);
  const std::size_t eol = std::min(input.find('\n'), input.size());
  const std::string_view line = input.substr(0, eol);
  const std::string_view body = eol < input.size() ? input.substr(eol + 1) : std::string_view{};
  if (line.find(".png") != std::string_view::npos || line.find("/figure") != std::string_view::npos) return 0;
  std::string request(line);
  request += " HTTP/1.1\r\nHost: fuzz\r\nContent-Type: application/json\r\nContent-Length: " +
             std::to_string(body.size()) + "\r\n\r\n";
  request += body;
  const std::string response = harness->http.handle(request);
  static const bool verbose = std::getenv("HYPOSCOPE_FUZZ_VERBOSE") != nullptr;  // to check the seeds reach their routes
  if (verbose) std::cerr << line << " -> " << response.substr(0, response.find('\r')) << " " << response.substr(response.find("\r\n\r\n") + 4, 200) << "\n";
  if (response.rfind("HTTP/1.1 500", 0) == 0) {
    std::cerr << "500 for request:\n" << request << "\nresponse:\n" << response << "\n";
    std::abort();
  }
  harness->tidy();
  return 0;
}
