// Recently opened files, newest first, kept in a small text file (one path a line) under the
// user's configuration folder ($XDG_CONFIG_HOME or ~/.config, hyposcope/recent.txt).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hyposcope::viewer {

class RecentFiles {
 public:
  static constexpr std::size_t kMax = 10;
  explicit RecentFiles(std::filesystem::path store) : store_(std::move(store)) {}
  // The default store; empty when no home or configuration folder is known.
  [[nodiscard]] static std::filesystem::path defaultStore();

  void load();        // a missing or unreadable store gives an empty list
  bool save() const;  // false when the store cannot be written (the list stays in memory)
  // Moves `path` (made absolute) to the front, dropping the oldest beyond kMax; saves.
  void add(const std::filesystem::path& path);
  [[nodiscard]] const std::vector<std::string>& items() const { return items_; }

 private:
  std::filesystem::path store_;
  std::vector<std::string> items_;
};

}  // namespace hyposcope::viewer
