// hyposcope-server (run as `hyposcope serve`): parses the options, starts the server and stops it
// on SIGINT or SIGTERM. The signals are blocked in every thread and taken by one thread with
// sigwait, so the stop runs as ordinary code, not inside a signal handler.
#include <malloc.h>
#include <pthread.h>

#include <algorithm>
#include <csignal>
#include <cstring>
#include <iostream>
#include <thread>

#include "hyposcope/server/inspection_server.hpp"

int main(int argc, char** argv) {
  using namespace hyposcope::server;
  std::vector<std::string> args(argv + 1, argv + argc);
  auto parsed = parseServerArgs(args);
  if (!parsed) {
    std::cerr << "hyposcope serve: " << parsed.error().message << "\n";
    return 2;
  }
  if (parsed->help) {
    std::cout << serverHelp();
    return 0;
  }
  // glibc gives each of the server's ~30 threads an arena of its own (up to 8 per core), and
  // memory freed in one (a closed session) stays mapped for its thread: under bench_load the
  // server's peak resident memory was 1.37 GiB with the default and 0.86 GiB with two arenas,
  // at the same request rate (docs/limits.md).
  mallopt(M_ARENA_MAX, static_cast<int>(std::max(2u, std::thread::hardware_concurrency())));
  // Before any thread starts, so every thread inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // a client that hangs up mid-response is not a reason to exit

  auto server = InspectionServer::create(parsed->options);
  if (!server) {
    std::cerr << "hyposcope serve: " << server.error().message << "\n";
    return 1;
  }
  auto port = (*server)->bind();
  if (!port) {
    std::cerr << "hyposcope serve: " << port.error().message << "\n";
    return 1;
  }
  const ServerOptions& o = (*server)->options();
  const std::string shownHost = o.host == "0.0.0.0" ? "127.0.0.1" : o.host;
  std::cerr << "hyposcope serve: " << (*server)->renderDescription() << "\n"
            << "hyposcope serve: traces in " << o.tracesDir.string() << "\n";
  std::cout << "hyposcope serve: listening on http://" << shownHost << ":" << *port << "/" << std::endl;

  InspectionServer* s = server->get();
  std::thread waiter([&signals, s] {
    int sig = 0;
    sigwait(&signals, &sig);
    std::cerr << "hyposcope serve: " << (sig == SIGINT ? "SIGINT" : "SIGTERM")
              << ": stopping (cancelling plans, finishing responses in flight)\n";
    s->stop();
  });
  (*server)->run();
  // run() returns only after stop(), which only the waiter calls.
  waiter.join();
  server->reset();
  std::cerr << "hyposcope serve: stopped\n";
  return 0;
}
