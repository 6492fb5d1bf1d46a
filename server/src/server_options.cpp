// `hyposcope serve` arguments: --flag VALUE or --flag=VALUE, --data repeatable, every value checked.
#include <charconv>
#include <functional>
#include <map>
#include <string_view>

#include "hyposcope/server/inspection_server.hpp"
#include "query.hpp"

namespace hyposcope::server {
namespace {

constexpr const char* kHelp = R"(Usage: hyposcope serve [--port 8080] [--host 127.0.0.1] [--data DIR]... [--traces DIR] [options]

Serves the web inspector (open the printed URL) and its JSON API under /api/v1 (docs/server.md):
datasets and their maps, plans that run while you watch, stored and uploaded traces, the state,
events and navigation of every step, and snapshots of any step as PNG (OpenGL off screen through
EGL) or SVG. Stop it with Ctrl+C (SIGINT) or SIGTERM: it stops accepting, cancels the plans,
finishes the responses in flight and exits 0; the traces written so far stay readable.

Options:
  --port N            TCP port (default 8080; 0 picks a free one and prints it)
  --host ADDR         address to listen on (default 127.0.0.1, this machine only; 0.0.0.0
                      listens on every interface: anyone who reaches it can plan and upload)
  --data DIR          a dataset folder holding index.json; repeat for several
  --traces DIR        where plans and uploads are stored (default ./hyposcope-traces)
  --drives DIR        recorded drives (hyposcope drive --out): DIR/drive.json, or every
                      sub-folder holding one; their cycles step in the Drive tab. Repeatable
  --web DIR           the inspector's static files (default: web/ of the source tree)
  --bench DIR         where benchmarks run on request keep their results (default TRACES/bench)
  --render-workers N  off-screen renderers, each with its own EGL context (default 2, 1..16)
  --plan-workers N    plans running at once (default 2, 1..16)
  --plan-queue N      plans waiting beyond those; more get 429 (default 14, 0..1000)
  --max-plan-seconds S  cap of a plan's time limit (default 30)
  --max-upload-mb N   largest trace upload in MiB (default 64); larger bodies get 413
  --max-image-side N  largest snapshot side in pixels (default 4096, at most 16384)
  --sessions N        open sessions kept in memory (default 8)
  --snapshot-cache-mb N  recent snapshots kept in memory (default 64)
  --http-threads N    connections served at once (default 24)
Exit codes: 0 stopped by a signal, 1 could not start (port taken, unreadable dataset), 2 bad arguments.
)";

Result<long long> integerArg(std::string_view flag, const std::string& v, long long min, long long max) {
  long long n = 0;
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  if (v.empty() || ec != std::errc() || p != v.data() + v.size() || n < min || n > max) {
    return makeError(ErrorKind::Invalid, "--" + std::string(flag) + " must be an integer in " + std::to_string(min) +
                                             ".." + std::to_string(max) + ", got '" + v + "'");
  }
  return n;
}

}  // namespace

const char* serverHelp() { return kHelp; }

Result<ParsedServerArgs> parseServerArgs(std::span<const std::string> args) {
  ParsedServerArgs parsed;
  ServerOptions& o = parsed.options;
  using Setter = std::function<Result<void>(const std::string&)>;
  auto intInto = [](auto& field, std::string_view flag, long long min, long long max, long long scale = 1) {
    return Setter([&field, flag, min, max, scale](const std::string& v) -> Result<void> {
      auto n = integerArg(flag, v, min, max);
      if (!n) return n.error();
      field = static_cast<std::remove_reference_t<decltype(field)>>(*n * scale);
      return {};
    });
  };
  const std::map<std::string, Setter, std::less<>> flags{
      {"port", intInto(o.port, "port", 0, 65535)},
      {"host", [&o](const std::string& v) -> Result<void> {
         if (v.empty()) return makeError(ErrorKind::Invalid, "--host must not be empty");
         o.host = v;
         return {};
       }},
      {"data", [&o](const std::string& v) -> Result<void> { o.dataDirs.emplace_back(v); return {}; }},
      {"traces", [&o](const std::string& v) -> Result<void> { o.tracesDir = v; return {}; }},
      {"drives", [&o](const std::string& v) -> Result<void> { o.driveDirs.emplace_back(v); return {}; }},
      {"web", [&o](const std::string& v) -> Result<void> { o.webDir = v; return {}; }},
      {"bench", [&o](const std::string& v) -> Result<void> { o.benchDir = v; return {}; }},
      {"render-workers", intInto(o.renderWorkers, "render-workers", 1, 16)},
      {"plan-workers", intInto(o.planWorkers, "plan-workers", 1, 16)},
      {"plan-queue", intInto(o.planQueue, "plan-queue", 0, 1000)},
      {"max-plan-seconds", [&o](const std::string& v) -> Result<void> {
         const auto n = parseNumber(v);
         if (!n || *n <= 0 || *n > 3600) return makeError(ErrorKind::Invalid, "--max-plan-seconds must be in (0, 3600], got '" + v + "'");
         o.maxPlanSeconds = *n;
         return {};
       }},
      {"max-upload-mb", intInto(o.maxUploadBytes, "max-upload-mb", 1, 4096, 1 << 20)},
      {"max-image-side", intInto(o.maxImageSide, "max-image-side", 16, 16384)},
      {"sessions", intInto(o.sessionCache, "sessions", 1, 256)},
      {"snapshot-cache-mb", intInto(o.snapshotCacheBytes, "snapshot-cache-mb", 0, 4096, 1 << 20)},
      {"http-threads", intInto(o.httpThreads, "http-threads", 2, 256)},
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      parsed.help = true;
      return parsed;
    }
    if (a.rfind("--", 0) != 0) return makeError(ErrorKind::Invalid, "unexpected argument '" + a + "' (see --help)");
    std::string name = a.substr(2), value;
    const auto eq = name.find('=');
    const bool inlineValue = eq != std::string::npos;
    if (inlineValue) {
      value = name.substr(eq + 1);
      name.resize(eq);
    }
    const auto it = flags.find(name);
    if (it == flags.end()) return makeError(ErrorKind::Invalid, "unknown option --" + name + " (see --help)");
    if (!inlineValue) {
      if (i + 1 >= args.size()) return makeError(ErrorKind::Invalid, "--" + name + " needs a value");
      value = args[++i];
    }
    if (auto r = it->second(value); !r) return r.error();
  }
  return parsed;
}

}  // namespace hyposcope::server
