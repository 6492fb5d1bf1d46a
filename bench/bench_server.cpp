// The inspection server's snapshot throughput over loopback, and the page's scrub latency.
//   - An in-process server (the demo dataset, a fresh traces folder, the default two render
//     workers) plans demo-d00_c05 in GEGRH with two maps.
//   - Snapshot requests of 1024x768 PNGs (llvmpipe when there is no GPU) from 1 and from 8
//     concurrent clients, each request a step not asked before (no cache can answer it), spread over
//     the whole trace: in scrubbing order (each client drags over its own stretch) and in
//     random order; requests per second, p50 and p99 latency; and where a request's time went
//     (scene building under the session's lock, drawing, PNG encoding: the Server-Timing header). The same step asked again (the
//     snapshot cache) and revalidated (304) show what the caches save.
//   - Then bench/bench_scrub.mjs drives the page in headless Chromium against this server: the
//     time from a scrub to the new picture on screen.
// Usage: bench_server [--requests N] [--no-browser]
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "hyposcope/base/build_info.hpp"
#include "hyposcope/server/inspection_server.hpp"
#include "hyposcope/world/png_codec.hpp"

using namespace hyposcope;
using Clock = std::chrono::steady_clock;

namespace {

struct Round {
  const char* name;
  int clients;
  std::vector<double> ms;  // every request's latency
  double seconds = 0.0;    // wall time of the round
  int failures = 0;
  std::map<std::string, std::vector<double>> parts;  // Server-Timing: scene, queue, render, encode
};

// "scene;dur=1.5, queue;dur=0.1, ..." -> {scene: 1.5, queue: 0.1, ...}
void addTimings(const std::string& header, std::map<std::string, std::vector<double>>& parts) {
  std::size_t at = 0;
  while (at < header.size()) {
    const auto semi = header.find(";dur=", at);
    if (semi == std::string::npos) break;
    const auto end = std::min(header.find(',', semi), header.size());
    std::string name = header.substr(at, semi - at);
    name.erase(0, name.find_first_not_of(' '));
    parts[name].push_back(std::atof(header.substr(semi + 5, end - semi - 5).c_str()));
    at = end + 1;
  }
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::min<double>(v.size() - 1, std::ceil(p / 100.0 * v.size()) - 1));
  return v[i];
}

// Runs `clients` threads; client c asks for the URLs urls[c] one after the other.
Round runRound(const char* name, int port, const std::vector<std::vector<std::string>>& urls,
               const httplib::Headers& headers = {}) {
  Round r{name, static_cast<int>(urls.size()), {}, 0.0, 0, {}};
  std::vector<std::vector<double>> ms(urls.size());
  std::vector<std::map<std::string, std::vector<double>>> parts(urls.size());
  std::atomic<int> failures{0};
  const auto t0 = Clock::now();
  std::vector<std::thread> threads;
  for (std::size_t c = 0; c < urls.size(); ++c) {
    threads.emplace_back([&, c] {
      httplib::Client client("127.0.0.1", port);
      client.set_read_timeout(120, 0);
      for (const auto& u : urls[c]) {
        const auto s = Clock::now();
        auto res = client.Get(u.c_str(), headers);
        ms[c].push_back(std::chrono::duration<double, std::milli>(Clock::now() - s).count());
        if (!res || (res->status != 200 && res->status != 304)) ++failures;
        if (res) addTimings(res->get_header_value("Server-Timing"), parts[c]);
      }
    });
  }
  for (auto& t : threads) t.join();
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  for (auto& v : ms) r.ms.insert(r.ms.end(), v.begin(), v.end());
  for (auto& p : parts) {
    for (auto& [k, v] : p) r.parts[k].insert(r.parts[k].end(), v.begin(), v.end());
  }
  r.failures = failures;
  return r;
}

void print(const Round& r) {
  std::printf("  %-34s %2d client%s %5zu requests %7.1f req/s   p50 %7.1f ms   p99 %7.1f ms   max %7.1f ms%s\n", r.name, r.clients,
              r.clients == 1 ? " " : "s", r.ms.size(), r.ms.size() / std::max(1e-9, r.seconds), percentile(r.ms, 50),
              percentile(r.ms, 99), percentile(r.ms, 100), r.failures ? ("   " + std::to_string(r.failures) + " FAILED").c_str() : "");
  if (r.parts.empty()) return;
  std::printf("  %-34s   medians:", "");
  for (const char* k : {"scene", "queue", "render", "encode"}) {
    if (r.parts.count(k)) std::printf("  %s %.1f ms", k, percentile(r.parts.at(k), 50));
  }
  std::printf("\n");
}

std::string snapshotUrl(const std::string& id, std::uint64_t step) {
  return "/api/v1/traces/" + id + "/snapshot.png?size=1024x768&step=" + std::to_string(step);
}

// PNG encoding of one snapshot (decoded from the server's PNG) at both efforts: ms and bytes.
void compareEncoding(const std::string& png) {
  const std::vector<std::uint8_t> bytes(png.begin(), png.end());
  auto image = decodePng(bytes, "snapshot");
  if (!image) return;
  std::printf("\nPNG encoding of one %dx%d snapshot (median of 9):\n", image->width, image->height);
  double base = 0.0;
  for (const auto& [name, effort] : {std::pair{"default (level 6, adaptive filters)", PngEffort::Default},
                                     std::pair{"fast (level 1, Up filter)", PngEffort::Fast}}) {
    std::vector<double> ms;
    std::size_t size = 0;
    for (int i = 0; i < 9; ++i) {
      const auto t = Clock::now();
      auto out = encodePng(*image, effort);
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t).count());
      size = out ? out->size() : 0;
    }
    const double median = percentile(ms, 50);
    if (base == 0.0) base = median;
    std::printf("  %-36s %7.1f ms  %8zu bytes  (%.2fx the default's speed)\n", name, median, size, base / median);
  }
}

// Steps no earlier round asked for, spread over the whole trace: `count` per client, in
// scrubbing order (client c drags over its own stretch, events / (clients * count) a move) or
// the same steps shuffled. `offset` differs per round, so no cache holds them.
std::vector<std::vector<std::string>> freshSteps(const std::string& id, std::uint64_t events, int clients, int count,
                                                 bool shuffled, std::uint64_t offset) {
  const std::uint64_t total = static_cast<std::uint64_t>(clients) * static_cast<std::uint64_t>(count);
  const std::uint64_t stride = std::max<std::uint64_t>(1, events / total);
  std::vector<std::uint64_t> steps;
  for (std::uint64_t j = 0; j < total; ++j) steps.push_back((offset + j * stride) % events);
  if (shuffled) std::shuffle(steps.begin(), steps.end(), std::mt19937(7));
  std::vector<std::vector<std::string>> urls(static_cast<std::size_t>(clients));
  for (std::size_t j = 0; j < steps.size(); ++j) urls[j / static_cast<std::size_t>(count)].push_back(snapshotUrl(id, steps[j]));
  return urls;
}

}  // namespace

int main(int argc, char** argv) {
  int requests = 48;
  bool browser = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--requests" && i + 1 < argc) requests = std::max(8, std::atoi(argv[++i]));
    else if (a == "--no-browser") browser = false;
    else {
      std::fprintf(stderr, "usage: bench_server [--requests N] [--no-browser]\n");
      return 2;
    }
  }
  const std::filesystem::path source(HYPOSCOPE_SOURCE_DIR);
  const auto traces = std::filesystem::temp_directory_path() / ("hyposcope_bench_server_" + std::to_string(::getpid()));
  std::ostringstream log;
  server::ServerOptions options;
  options.port = 0;
  options.dataDirs = {source / "datasets" / "demo"};
  options.tracesDir = traces;
  options.log = &log;
  auto created = server::InspectionServer::create(options);
  if (!created) {
    std::fprintf(stderr, "bench_server: %s\n", created.error().message.c_str());
    return 1;
  }
  auto& srv = *created;
  const int port = srv->bind().value();
  std::thread serving([&] { srv->run(); });
  std::printf("bench_server: %s, %u cores\n  %s\n", buildInfoString().c_str(), std::thread::hardware_concurrency(),
              srv->renderDescription().c_str());

  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(120, 0);
  while (!client.Get("/api/v1/health")) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  auto planned = client.Post("/api/v1/plans",
                             R"({"dataset":"demo","problem":"demo-d00_c05","mode":"gegrh","hypotheses":2,"timeLimit":30})",
                             "application/json");
  const std::string id = nlohmann::json::parse(planned->body)["id"];
  nlohmann::json info;
  do {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    info = nlohmann::json::parse(client.Get(("/api/v1/traces/" + id).c_str())->body);
  } while (info["growing"].get<bool>());
  const std::uint64_t events = info["events"];
  std::printf("  trace %s: %llu events\n\n", id.c_str(), static_cast<unsigned long long>(events));

  // Warm-up: the scene builder, the renderers' programs and the map textures.
  runRound("warm-up", port, freshSteps(id, events, 2, 2, false, 5));

  std::printf("snapshot.png 1024x768, every request a new step (rendered):\n");
  std::uint64_t offset = 11;
  std::vector<Round> rounds;
  for (int clients : {1, 8}) {
    const int each = std::max(1, requests / clients);
    rounds.push_back(runRound(clients == 1 ? "scrubbing order" : "scrubbing order, each its stretch", port,
                              freshSteps(id, events, clients, each, false, offset)));
    print(rounds.back());
    offset += 3;
    rounds.push_back(runRound("random order", port, freshSteps(id, events, clients, each, true, offset)));
    print(rounds.back());
    offset += 3;
  }
  compareEncoding(client.Get(snapshotUrl(id, events / 2).c_str())->body);
  std::printf("\nthe same step again (snapshot cache), and revalidated (If-None-Match: 304):\n");
  const std::vector<std::vector<std::string>> same(8, std::vector<std::string>(static_cast<std::size_t>(requests), snapshotUrl(id, 11)));
  print(runRound("cached", port, {same[0]}));
  print(runRound("cached", port, same));
  auto first = client.Get(snapshotUrl(id, 11).c_str());
  print(runRound("304", port, same, {{"If-None-Match", first->get_header_value("ETag")}}));
  std::printf("\n  (target: >= 20 rendered snapshots per second on this machine)\n");

  int status = 0;
  if (browser) {
    const std::string url = "http://127.0.0.1:" + std::to_string(port);
    // node_modules go beside this binary, never into the source tree.
    const auto npmDir = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "scrub-npm";
    const std::string cmd = "\"" + (source / "bench" / "bench_scrub.sh").string() + "\" \"" + url + "\" \"" + id +
                            "\" \"" + npmDir.string() + "\"";
    std::printf("\nscrub in the page to the new picture on screen (bench/bench_scrub.mjs, headless Chromium):\n");
    std::fflush(stdout);
    status = std::system(cmd.c_str());
  }
  srv->stop();
  serving.join();
  std::filesystem::remove_all(traces);
  return status == 0 ? 0 : 1;
}
