// What the fuzz targets share: a private scratch folder per process (readers that take a path get
// the input as a file there) and the source tree's data.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace hyposcope::fuzz {

// Removed at exit; never destroyed before that (the exit handler still needs it).
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path* dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base != nullptr ? base : "/tmp") + "/hyposcope-fuzz-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) std::abort();
    auto* made = new std::filesystem::path(pattern);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratchDir(), ec);
    });
    return made;
  }();
  return *dir;
}

inline std::filesystem::path writeScratch(const std::string& name, std::string_view bytes) {
  const std::filesystem::path file = scratchDir() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) std::abort();
  return file;
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

inline std::filesystem::path sourceDir() { return HYPOSCOPE_SOURCE_DIR; }

}  // namespace hyposcope::fuzz
