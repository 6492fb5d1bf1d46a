#include "recent_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>

namespace hyposcope::viewer {

std::filesystem::path RecentFiles::defaultStore() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x != nullptr && *x != '\0') {
    return std::filesystem::path(x) / "hyposcope" / "recent.txt";
  }
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') {
    return std::filesystem::path(h) / ".config" / "hyposcope" / "recent.txt";
  }
  return {};
}

void RecentFiles::load() {
  items_.clear();
  if (store_.empty()) return;
  std::ifstream in(store_);
  std::string line;
  while (items_.size() < kMax && std::getline(in, line)) {
    if (!line.empty() && std::find(items_.begin(), items_.end(), line) == items_.end()) items_.push_back(line);
  }
}

bool RecentFiles::save() const {
  if (store_.empty()) return false;
  std::error_code ec;
  std::filesystem::create_directories(store_.parent_path(), ec);
  std::ofstream out(store_, std::ios::trunc);
  for (const auto& s : items_) out << s << "\n";
  return static_cast<bool>(out);
}

void RecentFiles::add(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::path abs = std::filesystem::absolute(path, ec);
  const std::string s = (ec ? path : abs.lexically_normal()).string();
  items_.erase(std::remove(items_.begin(), items_.end(), s), items_.end());
  items_.insert(items_.begin(), s);
  if (items_.size() > kMax) items_.resize(kMax);
  (void)save();
}

}  // namespace hyposcope::viewer
