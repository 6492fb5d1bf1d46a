// The server: httplib with a fixed thread pool, the routes, one log line per request, JSON bodies
// for the errors httplib answers itself (404 of an unknown path, 413 of an oversize body), and
// the shutdown order (plans cancelled, connections drained, workers joined).
#include "hyposcope/server/inspection_server.hpp"

#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <ctime>
#include <iostream>
#include <mutex>
#include <thread>

#include "routes.hpp"

#ifndef HYPOSCOPE_WEB_DIR
#define HYPOSCOPE_WEB_DIR "web"
#endif

namespace hyposcope::server {

namespace {

thread_local std::chrono::steady_clock::time_point requestStarted;

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

struct InspectionServer::Impl {
  ServerContext ctx;
  httplib::Server http;
  std::mutex logMutex;
  std::ostream* log = &std::cerr;
  std::atomic<bool> runEntered{false};
  std::atomic<bool> runReturned{false};
  std::once_flag stopOnce;
  int listenSocket = -1;  // the socket httplib made last, for the longer backlog
  static constexpr int kListenBacklog = 128;

  int listened(int port) const {
    if (port > 0 && listenSocket >= 0) ::listen(listenSocket, kListenBacklog);
    return port;
  }

  void logRequest(const httplib::Request& req, const httplib::Response& res) {
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - requestStarted).count();
    char timing[32];
    std::snprintf(timing, sizeof timing, "%.1fms", ms);
    const std::lock_guard lock(logMutex);
    *log << utcNow() << " " << req.remote_addr << " " << req.method << " " << req.target << " " << res.status << " "
         << res.body.size() << "B " << timing << "\n"
         << std::flush;
  }

  void configure() {
    // Debian's httplib listens with a backlog of 5: a browser's 6 connections (or 8 clients)
    // opened at once overflow it and wait a second for the SYN-ACK to be sent again. bind()
    // lists the socket again with a longer queue. SO_REUSEADDR only (httplib's default also sets
    // SO_REUSEPORT, which lets a second server take a port that is in use).
    http.set_socket_options([this](int sock) {
      int yes = 1;
      ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
      listenSocket = sock;
    });
    const int threads = ctx.options.httpThreads;
    http.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<std::size_t>(threads)); };
    http.set_payload_max_length(std::max(ctx.options.maxUploadBytes, ctx.options.maxJsonBytes));
    http.set_keep_alive_timeout(5);
    http.set_pre_routing_handler([](const httplib::Request&, httplib::Response&) {
      requestStarted = std::chrono::steady_clock::now();
      return httplib::Server::HandlerResponse::Unhandled;
    });
    http.set_logger([this](const httplib::Request& req, const httplib::Response& res) { logRequest(req, res); });
    // httplib answers some errors itself with an empty body (no route, body too large): give
    // them the API's JSON error.
    http.set_error_handler(httplib::Server::HandlerWithResponse([this](const httplib::Request& req, httplib::Response& res) {
      if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
      if (res.status == 413) {
        replyError(res, {413, "body", "the body is larger than " + std::to_string(ctx.options.maxUploadBytes) + " bytes"});
      } else if (res.status == 404) {
        replyError(res, notFound("path", "no endpoint " + req.method + " " + req.path + " (docs/server.md lists them)"));
      } else {
        replyError(res, {res.status, "", std::string(statusText(res.status))});
      }
      return httplib::Server::HandlerResponse::Handled;
    }));
    http.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
      std::string what = "unexpected error";
      try {
        if (ep) std::rethrow_exception(ep);
      } catch (const std::exception& e) {
        what = e.what();
      } catch (...) {
      }
      replyError(res, {500, "", what});
    });
    registerMetaRoutes(http, ctx);
    registerDatasetRoutes(http, ctx);
    registerBenchRoutes(http, ctx);
    registerDriveRoutes(http, ctx);
    registerPlanRoutes(http, ctx);
    registerTraceRoutes(http, ctx);
    registerStateRoutes(http, ctx);
    registerSnapshotRoutes(http, ctx);
    registerStaticRoutes(http, ctx);
  }
};

InspectionServer::InspectionServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

InspectionServer::~InspectionServer() {
  stop();
  // Workers first (they hold sessions of entries the store owns), then the rest in member order.
  impl_->ctx.plans->shutdown();
  impl_->ctx.bench->shutdown();
  impl_->ctx.render->shutdown();
}

Result<std::unique_ptr<InspectionServer>> InspectionServer::create(ServerOptions options) {
  auto impl = std::make_unique<Impl>();
  if (options.log != nullptr) impl->log = options.log;
  if (options.webDir.empty()) options.webDir = HYPOSCOPE_WEB_DIR;
  if (options.benchDir.empty()) options.benchDir = options.tracesDir / "bench";
  ServerContext& ctx = impl->ctx;
  ctx.options = options;
  auto catalog = DatasetCatalog::open(options.dataDirs);
  if (!catalog) return catalog.error();
  ctx.catalog = std::move(*catalog);
  ctx.store = std::make_unique<TraceStore>(options.tracesDir, options.sessionCache);
  if (auto r = ctx.store->prepare(); !r) return r.error();
  auto drives = DriveCatalog::open(options.driveDirs, *ctx.store);
  if (!drives) return drives.error();
  ctx.drives = std::move(*drives);
  ctx.cache = std::make_unique<SnapshotCache>(options.snapshotCacheBytes);
  ctx.render = std::make_unique<RenderPool>(options.renderWorkers);
  ctx.plans = std::make_unique<PlanPool>(*ctx.store, options.planWorkers, options.planQueue, options.planObserver);
  ctx.bench = std::make_unique<BenchJobs>(options.benchDir);
  ctx.render->waitReady();
  impl->configure();
  return std::unique_ptr<InspectionServer>(new InspectionServer(std::move(impl)));
}

Result<int> InspectionServer::bind() {
  const ServerOptions& o = impl_->ctx.options;
  if (o.port == 0) {
    const int port = impl_->listened(impl_->http.bind_to_any_port(o.host));
    if (port <= 0) return makeError(ErrorKind::Io, "cannot listen on " + o.host + " (any port)");
    return port;
  }
  if (!impl_->http.bind_to_port(o.host, o.port)) {
    return makeError(ErrorKind::Io, "cannot listen on " + o.host + ":" + std::to_string(o.port) +
                                        " (in use? try --port 0 for a free one)");
  }
  return impl_->listened(o.port);
}

void InspectionServer::run() {
  impl_->runEntered = true;
  if (!impl_->ctx.stopping) impl_->http.listen_after_bind();
  // listen_after_bind returns once stop() closed the socket and the pool finished the requests
  // in flight. The plans were cancelled by stop(); wait for them to end and write their files.
  impl_->ctx.plans->shutdown();
  impl_->ctx.bench->shutdown();
  impl_->runReturned = true;
}

void InspectionServer::stop() {
  std::call_once(impl_->stopOnce, [this] {
    impl_->ctx.stopping = true;
    impl_->ctx.plans->stopAccepting();  // run() waits for the running plans to end
    if (!impl_->runEntered) return;
    // run() may be between entering and listening: wait until httplib is listening (or gone).
    while (!impl_->http.is_running() && !impl_->runReturned) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (impl_->http.is_running()) impl_->http.stop();
  });
}

const ServerOptions& InspectionServer::options() const { return impl_->ctx.options; }

std::string InspectionServer::renderDescription() const { return impl_->ctx.render->description(); }

}  // namespace hyposcope::server
