// Dataset indexes: a folder with index.json listing its problem files. Schema in
// docs/formats.md, "Datasets".
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "hyposcope/problem/problem.hpp"
#include "base/json_io.hpp"

namespace hyposcope {
namespace {

using nlohmann::json;
using namespace jsonio;  // NOLINT(google-build-using-namespace): file-local helpers

constexpr const char* kDatasetFormat = "hyposcope-dataset";
constexpr int kDatasetFormatVersion = 1;

}  // namespace

Result<DatasetIndex> readDatasetIndex(const std::filesystem::path& folderOrIndex) {
  std::error_code ec;
  const bool isDir = std::filesystem::is_directory(folderOrIndex, ec);
  const std::filesystem::path file = isDir ? folderOrIndex / "index.json" : folderOrIndex;
  const std::string source = file.string();
  auto text = readText(file, "dataset index.json");
  if (!text.ok()) return text.error();
  try {
    auto parsed = parseJson(*text, source);
    if (!parsed.ok()) return parsed.error();
    const json& j = *parsed;
    if (auto r = checkHeader(j, kDatasetFormat, kDatasetFormatVersion, source); !r.ok())
      return r.error();
    if (auto r = checkKeys(j, {"format", "version", "name", "problems"}, source, ""); !r.ok())
      return r.error();
    DatasetIndex index;
    // Normalised, so that "d", "./d/" and "d//" give the same root and problem ids.
    index.root = std::filesystem::absolute(file, ec).lexically_normal().parent_path();
    if (ec) return makeError(ErrorKind::Io, source + ": cannot resolve the dataset folder");
    if (const auto n = j.find("name"); n != j.end()) {
      if (!n->is_string())
        return fieldError(ErrorKind::Invalid, source, "name", "expected a string");
      index.name = n->get<std::string>();
    }
    const auto probs = j.find("problems");
    if (probs == j.end() || !probs->is_array()) {
      return fieldError(ErrorKind::Invalid, source, "problems",
                        "expected an array of problem file paths");
    }
    std::set<std::filesystem::path> seen;
    for (std::size_t i = 0; i < probs->size(); ++i) {
      const std::string field = "problems[" + std::to_string(i) + "]";
      if (!(*probs)[i].is_string() || (*probs)[i].get<std::string>().empty()) {
        return fieldError(ErrorKind::Invalid, source, field, "expected a path string");
      }
      std::filesystem::path path = (*probs)[i].get<std::string>();
      if (path.is_relative()) path = index.root / path;
      path = path.lexically_normal();
      if (!seen.insert(path).second)
        return fieldError(ErrorKind::Invalid, source, field, "duplicate problem path");
      index.problems.push_back(path);
    }
    return index;
  } catch (const json::exception& e) {
    return makeError(ErrorKind::Parse, source + ": " + e.what());
  }
}

Result<void> writeDatasetIndex(const DatasetIndex& index) {
  if (index.root.empty())
    return makeError(ErrorKind::Invalid, "dataset index: root folder is empty");
  std::error_code ec;
  std::filesystem::create_directories(index.root, ec);
  if (ec)
    return makeError(ErrorKind::Io,
                     index.root.string() + ": cannot create the dataset folder: " + ec.message());
  const std::filesystem::path root = std::filesystem::absolute(index.root, ec).lexically_normal();
  json problems = json::array();
  for (const auto& p : index.problems) {
    const std::filesystem::path abs = std::filesystem::absolute(p, ec).lexically_normal();
    const std::filesystem::path rel = abs.lexically_relative(root);
    const bool inside = !rel.empty() && *rel.begin() != "..";
    problems.push_back((inside ? rel : abs).generic_string());
  }
  json j = {{"format", kDatasetFormat},
            {"version", kDatasetFormatVersion},
            {"name", index.name},
            {"problems", problems}};
  return writeText(j.dump(2) + "\n", root / "index.json");
}

}  // namespace hyposcope
