// Small text helpers shared by the benchmarks' reports: numbers, CSV fields, Markdown cells.
#pragma once

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "hyposcope/bench/bench_stats.hpp"
#include "hyposcope/bench/benchmark.hpp"

namespace hyposcope::report {

// Shortest text that reads back as the same double.
inline std::string roundTrip(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) return "";
  return {buf, ptr};
}

inline std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

inline std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

inline std::string mdCell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

inline std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// "sh,veh,gegrh".
inline std::string modeList(const std::vector<Mode>& modes) {
  std::string out;
  for (Mode m : modes) {
    if (!out.empty()) out += ',';
    out += modeName(m);
  }
  return out;
}

inline std::string gib(std::uint64_t bytes) {
  return fixed(static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0), 1) + " GiB";
}

inline std::string sourceLine(const RunEnvironment& e) {
  return "shard " + std::to_string(e.shard.index) + "/" + std::to_string(e.shard.count) +
         ", jobs " + std::to_string(e.jobs) + ", " + e.date + ", " + e.machine.cpu + ", " +
         std::to_string(e.machine.cores) + " logical CPUs, " + gib(e.machine.ramBytes) + " RAM" +
         (e.machine.hostname.empty() ? "" : " (" + e.machine.hostname + ")") + ", hyposcope " +
         e.version + " (" + e.gitRev + ", " + e.buildType + ", " + e.compiler + "), " +
         fixed(e.wallTime, 1) + " s wall";
}

// "0.123 ± 0.010"; "0.123 (n=1)" without an interval; "-" without data.
inline std::string meanCi(const SampleSummary& s, int decimals) {
  if (s.n == 0) return "-";
  if (s.n == 1 || !std::isfinite(s.ci95)) return fixed(s.mean, decimals) + " (n=1)";
  return fixed(s.mean, decimals) + " ± " + fixed(s.ci95, decimals);
}

}  // namespace hyposcope::report
