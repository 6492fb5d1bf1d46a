// Where the reader's bytes come from: a file read with pread (no shared file position, so const
// reads are safe from several threads) or a buffer in memory. read() fails, never reads short.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "hyposcope/base/result.hpp"

namespace hyposcope::trace_detail {

class Source {
 public:
  virtual ~Source() = default;
  [[nodiscard]] virtual std::uint64_t size() const = 0;
  // Copies [offset, offset + n) into dst; false when that range is not inside the source.
  [[nodiscard]] virtual bool read(std::uint64_t offset, void* dst, std::size_t n) const = 0;
};

[[nodiscard]] Result<std::unique_ptr<Source>> openFileSource(const std::filesystem::path& path);
[[nodiscard]] std::unique_ptr<Source> memorySource(std::vector<std::uint8_t> bytes);

}  // namespace hyposcope::trace_detail
