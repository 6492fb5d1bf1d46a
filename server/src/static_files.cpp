// The web inspector's files. A request path maps to a file under the web folder only when every
// segment is a plain name: no "..", no ".", no empty segment (so "//etc/passwd" is no absolute
// path), no dot files, no backslash or NUL. httplib has already percent-decoded the path, so
// "%2e%2e" and "%2f" arrive here as ".." and "/" and are refused the same way. The resolved file
// must still lie inside the folder (a symbolic link pointing out of it is refused too).
#include <algorithm>
#include <fstream>
#include <sstream>

#include "routes.hpp"

namespace hyposcope::server {

namespace {

std::string mimeType(const std::filesystem::path& p) {
  const std::string ext = p.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".md" || ext == ".txt") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

// The file a request path names under root, or a 403 / 404 naming the path.
Checked<std::filesystem::path> resolveStatic(const std::filesystem::path& root, const std::string& path) {
  if (path.empty() || path.front() != '/') return ApiError{403, "path", "paths start with /"};
  if (path.find('\0') != std::string::npos || path.find('\\') != std::string::npos) {
    return ApiError{403, "path", "the path holds a forbidden character"};
  }
  std::string rel = path.substr(1);
  if (rel.empty() || rel.back() == '/') rel += "index.html";
  std::filesystem::path out = root;
  std::size_t start = 0;
  while (start <= rel.size()) {
    const std::size_t end = std::min(rel.find('/', start), rel.size());
    const std::string segment = rel.substr(start, end - start);
    if (segment.empty() || segment.front() == '.') {
      return ApiError{403, "path", "the path must stay inside the web folder (no '..', '.', empty or dot segments)"};
    }
    out /= segment;
    start = end + 1;
  }
  std::error_code ec;
  const auto real = std::filesystem::canonical(out, ec);
  if (ec || !std::filesystem::is_regular_file(real, ec)) return notFound("path", "no file " + path);
  const auto [rootEnd, realIt] = std::mismatch(root.begin(), root.end(), real.begin(), real.end());
  if (rootEnd != root.end()) return ApiError{403, "path", "the path leads out of the web folder"};
  return real;
}

}  // namespace

void registerStaticRoutes(httplib::Server& http, ServerContext& ctx) {
  std::error_code ec;
  const std::filesystem::path root = std::filesystem::canonical(ctx.options.webDir, ec);
  // Everything but the API: an unknown /api/ path is a JSON 404 from the error handler.
  http.Get(R"(/(?!api/).*)", [root](const httplib::Request& req, httplib::Response& res) {
    if (root.empty()) return replyError(res, notFound("path", "the server has no web folder"));
    // The page keeps its view in the query (index.html?trace=...): files ignore the query.
    auto file = resolveStatic(root, req.path);
    if (!file) return replyError(res, file.error());
    std::error_code e;
    const auto size = std::filesystem::file_size(*file, e);
    const auto mtime = std::filesystem::last_write_time(*file, e).time_since_epoch().count();
    const std::string etag = etagOf(file->string() + "|" + std::to_string(size) + "|" + std::to_string(mtime));
    if (notModified(req, res, etag)) return;
    std::ifstream in(*file, std::ios::binary);
    std::ostringstream body;
    body << in.rdbuf();
    res.set_header("ETag", etag);
    // Revalidated on every load, so an edited page is seen at once (a 304 costs nothing).
    res.set_header("Cache-Control", "no-cache");
    res.set_content(body.str(), mimeType(*file));
  });
}

}  // namespace hyposcope::server
