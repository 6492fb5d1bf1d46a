// What machine and build a benchmark ran on, read from /proc and build_info.
#include <unistd.h>

#include <ctime>
#include <fstream>
#include <string>
#include <thread>

#include "hyposcope/bench/benchmark.hpp"
#include "hyposcope/base/build_info.hpp"

namespace hyposcope {
namespace {

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, e - b + 1);
}

// The value after "key:" on the first line of a /proc file that starts with key.
std::string procField(const char* file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    if (trim(line.substr(0, colon)) != key) continue;
    return trim(line.substr(colon + 1));
  }
  return "";
}

}  // namespace

MachineInfo currentMachine() {
  MachineInfo m;
  m.cpu = procField("/proc/cpuinfo", "model name");
  if (m.cpu.empty()) m.cpu = procField("/proc/cpuinfo", "Model");  // some ARM kernels
  if (m.cpu.empty()) m.cpu = "unknown";
  {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("processor", 0) == 0) ++m.cores;
    }
  }
  if (m.cores == 0) m.cores = std::thread::hardware_concurrency();
  const std::string mem = procField("/proc/meminfo", "MemTotal");  // "24683572 kB"
  if (!mem.empty()) {
    try {
      m.ramBytes = static_cast<std::uint64_t>(std::stoull(mem)) * 1024u;
    } catch (const std::exception&) {
      m.ramBytes = 0;
    }
  }
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) == 0) m.hostname = host;
  return m;
}

RunEnvironment currentEnvironment(std::string command, Shard shard, int jobs) {
  RunEnvironment e;
  e.machine = currentMachine();
  const BuildInfo& b = buildInfo();
  e.version = b.version;
  e.gitRev = b.gitRev;
  e.buildType = b.buildType;
  e.compiler = b.compiler;
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  e.date = buf;
  e.command = std::move(command);
  e.shard = shard;
  e.jobs = jobs;
  return e;
}

bool BenchResults::timingComparable() const {
  for (const RunEnvironment& s : sources) {
    if (s.jobs != 1) return false;
    if (s.machine.cpu != sources.front().machine.cpu) return false;
    if (s.buildType != sources.front().buildType) return false;
  }
  return true;
}

}  // namespace hyposcope
