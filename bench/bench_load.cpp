// A load test of the inspection server over loopback, bounded in time.
//   - Starts the real hyposcope-server as a separate process on a free port, with the demo
//     dataset and a traces folder of its own, and plans two traces to look at.
//   - For a fixed time, several client threads of this process send mixed traffic: plans (one
//     client plans one after another, polling each until it ends), the state at a step, 1024x768
//     PNG snapshots, events ranges and navigation, over every trace planned so far.
//   - Samples the server's resident memory (VmRSS and VmHWM of /proc/PID/status) meanwhile.
//   - Then stops it with SIGTERM and checks: no 5xx and no request left unanswered, the process
//     ran to the end and exited 0, peak resident memory under the bound of docs/limits.md, and
//     every trace it wrote reads whole.
// Prints requests served, answers by status code, p50/p99 latency per kind of request, peak
// memory; exits 1 when a check fails.
// Usage: bench_load [--seconds S] [--clients N] [--rss-bound-mb M]
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <random>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "hyposcope/base/build_info.hpp"
#include "hyposcope/trace/trace_file.hpp"

using namespace hyposcope;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

namespace {

// docs/limits.md: the bound the server's peak resident memory must stay under in this test.
constexpr double kDefaultRssBoundMb = 1024.0;

struct Server {
  pid_t pid = -1;
  int port = 0;
};

// Starts hyposcope-server; its stderr (one line per request) goes to `log`.
Server spawnServer(const std::filesystem::path& traces, const std::filesystem::path& log) {
  const std::string data = (std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "datasets" / "demo").string();
  std::vector<std::string> args = {HYPOSCOPE_SERVER, "--port", "0", "--data", data, "--traces", traces.string()};
  int out[2];
  if (::pipe(out) != 0) return {};
  Server s;
  s.pid = ::fork();
  if (s.pid == 0) {
    ::dup2(out[1], 1);
    const int err = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(err, 2);
    ::close(out[0]);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(out[1]);
  std::string line;
  char ch = 0;
  while (::read(out[0], &ch, 1) == 1 && ch != '\n') line += ch;
  ::close(out[0]);
  std::smatch m;
  if (std::regex_search(line, m, std::regex(R"(:(\d+)/)"))) s.port = std::stoi(m[1]);
  return s;
}

// VmRSS and VmHWM of a process, in MiB (0 when it has gone).
std::pair<double, double> residentMb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  double rss = 0, hwm = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) rss = std::atof(line.c_str() + 6) / 1024.0;
    if (line.rfind("VmHWM:", 0) == 0) hwm = std::atof(line.c_str() + 6) / 1024.0;
  }
  return {rss, hwm};
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::min<double>(v.size() - 1, std::ceil(p / 100.0 * v.size()) - 1));
  return v[i];
}

// What the clients saw, shared by their threads.
struct Tally {
  std::mutex mutex;
  std::map<std::string, std::vector<double>> ms;  // latency of each answer, by kind
  std::map<int, int> statuses;                    // -1: no answer (connection failed or cut)
  std::map<std::string, int> unanswered;
  std::vector<std::string> traces;  // finished traces the readers pick from

  void add(const std::string& kind, const httplib::Result& r, double ms) {
    const std::lock_guard lock(mutex);
    const int status = r ? r->status : -1;
    ++statuses[status];
    if (r) this->ms[kind].push_back(ms);
    else ++unanswered[kind];
  }
  std::string pickTrace(std::mt19937& rng) {
    const std::lock_guard lock(mutex);
    return traces[rng() % traces.size()];
  }
};

httplib::Result timed(Tally& tally, const std::string& kind, const std::function<httplib::Result()>& request) {
  const auto t0 = Clock::now();
  httplib::Result r = request();
  tally.add(kind, r, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  return r;
}

// Plans one problem and polls it until it ends; returns its id ("" when refused).
std::string planOne(httplib::Client& http, Tally& tally, const json& body, Clock::time_point until) {
  auto r = timed(tally, "plan", [&] { return http.Post("/api/v1/plans", body.dump(), "application/json"); });
  if (!r || r->status != 202) return "";
  const std::string id = json::parse(r->body)["id"];
  while (Clock::now() < until + std::chrono::seconds(30)) {
    auto info = timed(tally, "trace info", [&] { return http.Get(("/api/v1/traces/" + id).c_str()); });
    if (info && info->status == 200 && !json::parse(info->body).value("growing", true)) return id;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return id;
}

// The planning client: the demo problems in turn, in each mode, one plan at a time.
void planClient(int port, Tally& tally, Clock::time_point until) {
  httplib::Client http("127.0.0.1", port);
  http.set_read_timeout(60, 0);
  const char* problems[] = {"demo-d00_c02", "demo-d00_c03", "demo-d00_c04", "demo-d00_c05"};
  const char* modes[] = {"sh", "veh", "peh", "geh", "gegrh"};
  for (int i = 0; Clock::now() < until; ++i) {
    const json body = {{"dataset", "demo"}, {"problem", problems[i % 4]}, {"mode", modes[i % 5]}, {"hypotheses", 2},
                       {"timeLimit", 2}};
    const std::string id = planOne(http, tally, body, until);
    if (id.empty()) continue;
    const std::lock_guard lock(tally.mutex);
    tally.traces.push_back(id);
  }
}

// A reading client: state, snapshots, events and navigation at random steps of random traces.
void readClient(int port, int seed, Tally& tally, std::map<std::string, std::uint64_t>& sizes, std::mutex& sizesMutex,
                Clock::time_point until) {
  httplib::Client http("127.0.0.1", port);
  http.set_read_timeout(60, 0);
  std::mt19937 rng(static_cast<unsigned>(seed));
  const char* ops[] = {"op=next_kind&kind=node_expanded", "op=step_over", "op=previous",
                       "op=next_breakpoint&breakpoints=kind:solution_improved", "op=step_out"};
  while (Clock::now() < until) {
    const std::string id = tally.pickTrace(rng);
    std::uint64_t events = 0;
    {
      const std::lock_guard lock(sizesMutex);
      auto it = sizes.find(id);
      events = it == sizes.end() ? 0 : it->second;
    }
    if (events == 0) {
      auto info = timed(tally, "trace info", [&] { return http.Get(("/api/v1/traces/" + id).c_str()); });
      if (info && info->status == 200) {
        const std::lock_guard lock(sizesMutex);
        sizes[id] = json::parse(info->body).value("events", std::uint64_t{0});
      }
      continue;
    }
    const std::string base = "/api/v1/traces/" + id;
    const std::string step = std::to_string(rng() % events);
    const unsigned pick = rng() % 100;
    if (pick < 25) {
      timed(tally, "state", [&] { return http.Get((base + "/state?step=" + step).c_str()); });
    } else if (pick < 45) {
      timed(tally, "snapshot.png", [&] { return http.Get((base + "/snapshot.png?size=1024x768&step=" + step).c_str()); });
    } else if (pick < 70) {
      const std::string limit = std::to_string(100 + rng() % 1900);
      timed(tally, "events", [&] { return http.Get((base + "/events?from=" + step + "&limit=" + limit).c_str()); });
    } else {
      const std::string op = ops[rng() % 5];
      timed(tally, "navigate", [&] { return http.Get((base + "/navigate?from=" + step + "&" + op).c_str()); });
    }
  }
}

// Opens every trace in the folder and reads all its events; prints and counts the ones that fail.
int unreadableTraces(const std::filesystem::path& dir, int& checked) {
  int bad = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".hpstrace") continue;
    ++checked;
    auto f = TraceFile::open(e.path());
    auto all = f ? f->readAll() : Result<std::vector<Event>>(f.error());
    if (!f || !all || f->recovered() || all->size() != f->eventCount()) {
      ++bad;
      std::printf("  unreadable trace %s: %s\n", e.path().filename().c_str(),
                  !f ? f.error().message.c_str() : !all ? all.error().message.c_str() : f->recoveryMessage().c_str());
    }
  }
  return bad;
}

// SIGTERM, then the exit code once it exits (-1: killed by a signal or still running after 60 s,
// then killed).
int stopWithSigterm(pid_t pid) {
  ::kill(pid, SIGTERM);
  for (int i = 0; i < 600; ++i) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return -1;
}

struct Options {
  double seconds = 30;
  int clients = 6;  // one plans, the others read
  double rssBoundMb = kDefaultRssBoundMb;
};

Options parseArgs(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seconds" && i + 1 < argc) o.seconds = std::clamp(std::atof(argv[++i]), 1.0, 3600.0);
    else if (a == "--clients" && i + 1 < argc) o.clients = std::clamp(std::atoi(argv[++i]), 2, 64);
    else if (a == "--rss-bound-mb" && i + 1 < argc) o.rssBoundMb = std::atof(argv[++i]);
    else {
      std::printf("usage: bench_load [--seconds S (30)] [--clients N (6)] [--rss-bound-mb M (%.0f)]\n", kDefaultRssBoundMb);
      std::exit(a == "--help" || a == "-h" ? 0 : 2);
    }
  }
  return o;
}

void printLatencies(Tally& tally, double seconds) {
  int answered = 0;
  for (const auto& [kind, v] : tally.ms) answered += static_cast<int>(v.size());
  std::printf("requests served: %d in %.1f s (%.1f/s)\n", answered, seconds, answered / seconds);
  std::printf("answers by status:");
  for (const auto& [status, n] : tally.statuses) std::printf("  %s %d", status < 0 ? "none" : std::to_string(status).c_str(), n);
  std::printf("\n%-14s %8s %10s %10s\n", "kind", "count", "p50 ms", "p99 ms");
  for (const auto& [kind, v] : tally.ms) {
    std::printf("%-14s %8zu %10.1f %10.1f\n", kind.c_str(), v.size(), percentile(v, 50), percentile(v, 99));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parseArgs(argc, argv);
  std::signal(SIGPIPE, SIG_IGN);
  char pattern[] = "/tmp/hyposcope_load_XXXXXX";
  const std::filesystem::path work = ::mkdtemp(pattern);
  const auto traces = work / "traces";
  const Server server = spawnServer(traces, work / "server.log");
  if (server.port <= 0) {
    std::printf("bench_load: the server did not start (log in %s)\n", (work / "server.log").c_str());
    return 1;
  }
  std::printf("bench_load: %s, server pid %d on port %d, %d clients for %.0f s, load average %s\n",
              buildInfoString().c_str(), server.pid, server.port, o.clients, o.seconds, loadAverage().c_str());

  Tally tally;
  {
    // Two traces to look at from the start (their requests are not counted).
    Tally warmUp;
    httplib::Client http("127.0.0.1", server.port);
    http.set_read_timeout(60, 0);
    const auto far = Clock::now() + std::chrono::seconds(60);
    for (const auto& [p, m] : {std::pair{"demo-d00_c05", "gegrh"}, std::pair{"demo-d00_c03", "veh"}}) {
      const std::string id = planOne(http, warmUp, {{"dataset", "demo"}, {"problem", p}, {"mode", m}, {"hypotheses", 2}}, far);
      if (!id.empty()) tally.traces.push_back(id);
    }
  }
  if (tally.traces.empty()) {
    std::printf("bench_load: no trace could be planned\n");
    ::kill(server.pid, SIGKILL);
    return 1;
  }

  std::atomic<bool> sampling{true};
  double peakRss = 0, hwm = 0;
  std::vector<std::pair<double, double>> timeline;  // (s, VmRSS MiB), one a tenth of the run
  const auto t0 = Clock::now();
  std::thread sampler([&] {
    double nextMark = 0;
    while (sampling) {
      const auto [rss, high] = residentMb(server.pid);
      peakRss = std::max(peakRss, rss);
      hwm = std::max(hwm, high);
      const double t = std::chrono::duration<double>(Clock::now() - t0).count();
      if (t >= nextMark) {
        timeline.emplace_back(t, rss);
        nextMark += o.seconds / 10;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  const auto until = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.seconds));
  std::map<std::string, std::uint64_t> sizes;
  std::mutex sizesMutex;
  std::vector<std::thread> clients;
  clients.emplace_back([&] { planClient(server.port, tally, until); });
  for (int c = 1; c < o.clients; ++c) {
    clients.emplace_back([&, c] { readClient(server.port, c, tally, sizes, sizesMutex, until); });
  }
  for (auto& t : clients) t.join();
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  int status = 0;
  const bool ranToTheEnd = ::waitpid(server.pid, &status, WNOHANG) == 0;
  sampling = false;
  sampler.join();

  const int exitCode = stopWithSigterm(server.pid);

  printLatencies(tally, seconds);
  int checked = 0;
  const int unreadable = unreadableTraces(traces, checked);
  int serverErrors = 0;
  for (const auto& [s, n] : tally.statuses) serverErrors += (s >= 500 || s < 0) ? n : 0;
  std::printf("server memory: peak VmHWM %.1f MiB (sampled VmRSS peak %.1f MiB), bound %.0f MiB; VmRSS over the run:", hwm,
              peakRss, o.rssBoundMb);
  for (const auto& [t, rss] : timeline) std::printf(" %.0fs %.0f", t, rss);
  std::printf("\n");
  std::printf("traces written: %d, unreadable %d; server ran to the end: %s, exit code after SIGTERM %d; "
              "load average %s\n",
              checked, unreadable, ranToTheEnd ? "yes" : "no", exitCode, loadAverage().c_str());
  const bool pass = serverErrors == 0 && ranToTheEnd && exitCode == 0 && hwm <= o.rssBoundMb && unreadable == 0;
  if (pass) {
    std::printf("bench_load: all checks passed\n");
    std::filesystem::remove_all(work);
  } else {
    std::printf("bench_load: CHECKS FAILED (the server's log and traces are in %s)\n", work.c_str());
  }
  return pass ? 0 : 1;
}
