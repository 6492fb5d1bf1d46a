// generator.json read back: the record every dataset keeps of how it was made (kind, name, seed,
// every parameter and, for imports, the source files and their content hashes), and the
// regeneration of a dataset from it alone (`hyposcope gen --config`).
#include <cmath>
#include <system_error>

#include "drive.hpp"
#include "hyposcope/gen/generator.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "base/json_io.hpp"

namespace hyposcope {

namespace {

using nlohmann::json;

// The keys a record may hold besides the inputs: what the generator reports having written.
const std::set<std::string> kFieldKeys = {"format", "version", "kind",     "name", "seed",
                                          "params", "drives",  "problems", "maps", "skipped"};
const std::set<std::string> kMapKeys = {
    "format",   "version", "kind",    "name",          "seed",      "params",       "source",
    "problems", "maps",    "skipped", "skipped_count", "scenarios", "route_length", "cycles"};

class RecordReader {
 public:
  explicit RecordReader(std::string file) : file_(std::move(file)) {}

  [[nodiscard]] Error fail(const std::string& field, const std::string& what) const {
    return jsonio::fieldError(ErrorKind::Invalid, file_, field, what);
  }
  // The member `key` of `obj` (`where` is obj's dotted path), or an error naming it.
  [[nodiscard]] Result<const json*> member(const json& obj, const std::string& where,
                                           const std::string& key) const {
    const auto it = obj.find(key);
    if (it == obj.end()) return fail(dotted(where, key), "missing");
    return &*it;
  }
  [[nodiscard]] Result<std::string> string(const json& obj, const std::string& where,
                                           const std::string& key) const {
    auto v = member(obj, where, key);
    if (!v.ok()) return v.error();
    if (!(*v)->is_string()) return fail(dotted(where, key), "expected a string");
    return (*v)->get<std::string>();
  }
  [[nodiscard]] Result<double> number(const json& obj, const std::string& where,
                                      const std::string& key) const {
    auto v = member(obj, where, key);
    if (!v.ok()) return v.error();
    if (!(*v)->is_number()) return fail(dotted(where, key), "expected a number");
    const double d = (*v)->get<double>();
    if (!std::isfinite(d)) return fail(dotted(where, key), "expected a finite number");
    return d;
  }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] static std::string dotted(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }

 private:
  std::string file_;
};

Result<void> readParams(const RecordReader& r, const json& j, GeneratorParams& params) {
  auto obj = r.member(j, "", "params");
  if (!obj.ok()) return obj.error();
  if (!(*obj)->is_object()) return r.fail("params", "expected an object");
  std::set<std::string> declared;
  for (const auto& spec : generatorParamSpecs()) {
    declared.insert(spec.name);
    // Parameter names hold dots, so they are members of "params", not nested objects.
    const auto it = (*obj)->find(spec.name);
    if (it == (*obj)->end() && spec.omittedWhenZero) {
      spec.set(params, 0.0);  // a record written before the parameter existed, or with it off
      continue;
    }
    if (it == (*obj)->end()) return r.fail("params." + spec.name, "missing");
    if (!it->is_number()) return r.fail("params." + spec.name, "expected a number");
    if (auto s = setGeneratorParam(params, spec.name, it->get<double>()); !s.ok())
      return r.fail("params." + spec.name, s.error().message);
  }
  if (auto k = jsonio::checkKeys(**obj, declared, r.file(), "params"); !k.ok()) return k.error();
  return {};
}

Result<void> readSource(const RecordReader& r, const json& j, GeneratorRecord& record) {
  auto obj = r.member(j, "", "source");
  if (!obj.ok()) return obj.error();
  const json& s = **obj;
  if (!s.is_object()) return r.fail("source", "expected an object");
  if (auto k = jsonio::checkKeys(
          s, {"map", "map_hash", "scen", "scen_hash", "resolution", "clearance", "limit"}, r.file(),
          "source");
      !k.ok()) {
    return k.error();
  }
  auto map = r.string(s, "source", "map");
  if (!map.ok()) return map.error();
  if (map->empty()) return r.fail("source.map", "empty: the record names no map");
  auto mapHash = r.string(s, "source", "map_hash");
  if (!mapHash.ok()) return mapHash.error();
  if (mapHash->rfind("fnv1a64:", 0) != 0)
    return r.fail("source.map_hash", "expected \"fnv1a64:\" and 16 hex digits");
  auto scen = r.string(s, "source", "scen");
  if (!scen.ok()) return scen.error();
  auto scenHash = r.string(s, "source", "scen_hash");
  if (!scenHash.ok()) return scenHash.error();
  if (!scen->empty() && scenHash->rfind("fnv1a64:", 0) != 0)
    return r.fail("source.scen_hash", "expected \"fnv1a64:\" and 16 hex digits");
  auto resolution = r.number(s, "source", "resolution");
  if (!resolution.ok()) return resolution.error();
  if (!(*resolution > 0.0)) return r.fail("source.resolution", "must be > 0");
  auto clearance = r.number(s, "source", "clearance");
  if (!clearance.ok()) return clearance.error();
  if (!(*clearance >= 0.0)) return r.fail("source.clearance", "must be >= 0");
  auto limit = r.member(s, "source", "limit");
  if (!limit.ok()) return limit.error();
  if (!(*limit)->is_number_integer() || (*limit)->get<std::int64_t>() < 0 ||
      (*limit)->get<std::int64_t>() > 1000000000) {
    return r.fail("source.limit", "expected an integer >= 0");
  }
  record.source.map = *map;
  record.source.mapRecordedAs = *map;
  if (!scen->empty()) {
    record.source.scen = *scen;
    record.source.scenRecordedAs = *scen;
  }
  record.source.resolution = *resolution;
  record.source.clearance = *clearance;
  record.source.limit = static_cast<int>((*limit)->get<std::int64_t>());
  record.mapHash = *mapHash;
  record.scenHash = scen->empty() ? std::string() : *scenHash;
  return {};
}

// A source file of an import, at the recorded place or where the caller says it is now.
Result<std::filesystem::path> locate(const RecordReader& r, const std::string& field,
                                     const std::string& recorded,
                                     const std::optional<std::filesystem::path>& given,
                                     const char* flag) {
  const std::filesystem::path path = given ? *given : std::filesystem::path(recorded);
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return path;
  if (given) return r.fail(field, path.string() + ": no such file (given with " + flag + ")");
  std::string where;
  if (path.is_relative()) {
    where = " (relative to the folder gen runs in, here " +
            std::filesystem::current_path(ec).string() + ")";
  }
  return r.fail(field,
                recorded + ": no such file" + where + "; give its place with " + flag + " FILE");
}

}  // namespace

const char* datasetKindName(DatasetKind kind) {
  switch (kind) {
    case DatasetKind::Field:
      return "field";
    case DatasetKind::Map:
      return "map";
  }
  return "?";
}

Result<GeneratorRecord> readGeneratorRecord(const std::filesystem::path& file) {
  auto text = jsonio::readText(file, "generator record (generator.json)");
  if (!text.ok()) return text.error();
  auto parsed = jsonio::parseJson(*text, file.string());
  if (!parsed.ok()) return parsed.error();
  const json& j = *parsed;
  if (auto h =
          jsonio::checkHeader(j, kGeneratorRecordFormat, kGeneratorRecordVersion, file.string());
      !h.ok()) {
    return h.error();
  }
  const RecordReader r(file.string());
  GeneratorRecord record;
  auto kind = r.string(j, "", "kind");
  if (!kind.ok()) return kind.error();
  if (*kind == datasetKindName(DatasetKind::Field)) {
    record.kind = DatasetKind::Field;
  } else if (*kind == datasetKindName(DatasetKind::Map)) {
    record.kind = DatasetKind::Map;
  } else {
    return r.fail("kind", "unknown kind '" + *kind +
                              "' (expected \"field\" for a generated field or \"map\" for a "
                              "dataset made by gen --from-map)");
  }
  if (auto k = jsonio::checkKeys(j, record.kind == DatasetKind::Field ? kFieldKeys : kMapKeys,
                                 file.string(), "");
      !k.ok()) {
    return k.error();
  }
  auto name = r.string(j, "", "name");
  if (!name.ok()) return name.error();
  if (name->empty() || name->find_first_of("/\\") != std::string::npos || *name == "." ||
      *name == "..") {
    return r.fail("name", "'" + *name + "' cannot prefix a problem file name");
  }
  record.params.name = *name;
  auto seed = r.member(j, "", "seed");
  if (!seed.ok()) return seed.error();
  if (!(*seed)->is_number_unsigned() &&
      !((*seed)->is_number_integer() && (*seed)->get<std::int64_t>() >= 0)) {
    return r.fail("seed", "expected an integer >= 0");
  }
  record.params.seed = (*seed)->get<std::uint64_t>();
  if (auto p = readParams(r, j, record.params); !p.ok()) return p.error();
  if (record.kind == DatasetKind::Map) {
    if (auto s = readSource(r, j, record); !s.ok()) return s.error();
  }
  return record;
}

Result<DatasetIndex> regenerateDataset(const GeneratorRecord& record,
                                       const std::filesystem::path& recordFile,
                                       const std::filesystem::path& folder,
                                       const RegenerateOptions& options) {
  const RecordReader r(recordFile.string());
  if (record.kind == DatasetKind::Field) {
    if (options.map || options.scen) {
      return makeError(ErrorKind::Invalid,
                       recordFile.string() +
                           ": a generated field has no source map or scenario file to relocate");
    }
    GenerateOptions generate;
    generate.only = options.only;
    generate.progress = options.progress;
    return generateDataset(record.params, folder, generate);
  }
  if (!options.only.empty()) {
    return makeError(ErrorKind::Invalid, recordFile.string() +
                                             ": writing only some problems works for generated "
                                             "fields, not for datasets made from a map");
  }
  if (options.scen && !record.source.scen) {
    return makeError(ErrorKind::Invalid, recordFile.string() +
                                             ": source.scen: the dataset was made without "
                                             "scenarios, so there is no scenario file to relocate");
  }
  ImportSource source = record.source;
  auto map = locate(r, "source.map", record.source.mapRecordedAs, options.map, "--from-map");
  if (!map.ok()) return map.error();
  source.map = *map;
  auto truth = gen::loadTruthMap(source);
  if (!truth.ok()) return r.fail("source.map", truth.error().message);
  if (const std::string hash = costMapContentHashString(*truth); hash != record.mapHash) {
    return r.fail("source.map_hash", source.map.string() + " holds a map with content hash " +
                                         hash + ", the record says " + record.mapHash +
                                         ": not the map this dataset was made from");
  }
  if (record.source.scen) {
    auto scen = locate(r, "source.scen", record.source.scenRecordedAs, options.scen, "--scen");
    if (!scen.ok()) return scen.error();
    source.scen = *scen;
    auto hash = gen::fileContentHash(*scen);
    if (!hash.ok()) return r.fail("source.scen", hash.error().message);
    if (*hash != record.scenHash) {
      return r.fail("source.scen_hash", scen->string() + " has content hash " + *hash +
                                            ", the record says " + record.scenHash +
                                            ": not the scenario file this dataset was made from");
    }
  }
  auto report = generateFromMap(record.params, source, folder, options.progress);
  if (!report.ok()) return report.error();
  return std::move(report->index);
}

}  // namespace hyposcope
