// The metadata block of a trace file: a JSON document the caller provides. traceMetadata() builds
// the standard one from a problem (docs/trace_format.md, "Metadata"); front ends read "problem.name",
// "mode" and "maps" from it and must tolerate missing keys (the block is caller-defined).
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/problem/problem.hpp"

namespace hyposcope {

inline constexpr int kTraceMetadataVersion = 1;

// 64-bit FNV-1a over a map's geometry (width and height as u32, resolution and origin x, y, yaw as
// f64 bit patterns, all little-endian) followed by its cells in row-major order.
[[nodiscard]] std::uint64_t costMapContentHash(const CostMap& map);
// "fnv1a64:0123456789abcdef"
[[nodiscard]] std::string costMapContentHashString(const CostMap& map);

// {"format": "hyposcope-trace-metadata", "version": 1, "build": {...}, "problem": {"name", "start",
//  "goal"}, "maps": [{"path", "hash", "width", "height", "resolution", "origin"}], "vehicle": {...},
//  "lattice": {...}, "planner": {...}, "mode": "gegrh"}
[[nodiscard]] nlohmann::json traceMetadata(const Problem& problem);

}  // namespace hyposcope
