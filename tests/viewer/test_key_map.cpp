// The viewer's key map is docs/shortcuts.md, the table the web inspector answers too: every key
// the document lists has an action here, and every shortcut here is in the document.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "key_map.hpp"

namespace hyposcope::viewer {
namespace {

// The backticked keys of each table row of docs/shortcuts.md: every one in the first column, and
// single-character ones in the second ("`0` shows every panel").
std::set<std::string> documentedKeys() {
  std::ifstream in(std::string(HYPOSCOPE_SOURCE_DIR) + "/docs/shortcuts.md");
  std::set<std::string> keys;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::size_t split = line.find(" |", 2);
    for (int column = 0; column < 2; ++column) {
      const std::string cell = column == 0 ? line.substr(2, split - 2) : line.substr(split + 2);
      for (std::size_t a = cell.find('`'); a != std::string::npos; a = cell.find('`', a)) {
        const std::size_t b = cell.find('`', a + 1);
        if (b == std::string::npos) break;
        const std::string key = cell.substr(a + 1, b - a - 1);
        if (column == 0 || key.size() == 1) keys.insert(key);
        a = b + 1;
      }
    }
  }
  return keys;
}

TEST(KeyMap, MatchesTheSharedDocument) {
  const auto doc = documentedKeys();
  ASSERT_GE(doc.size(), 30u) << "docs/shortcuts.md not read";
  std::set<std::string> ours;
  for (const auto& s : shortcuts()) ours.insert(std::string(s.keys));
  for (const auto& k : doc) EXPECT_TRUE(ours.count(k)) << "documented key '" << k << "' has no action in the viewer";
  for (const auto& k : ours) EXPECT_TRUE(doc.count(k)) << "viewer key '" << k << "' is not in docs/shortcuts.md";
}

TEST(KeyMap, EveryChordHasOneAction) {
  for (const auto& a : shortcuts()) {
    int same = 0;
    for (const auto& b : shortcuts()) same += a.chord == b.chord;
    EXPECT_EQ(same, 1) << a.keys;
    EXPECT_EQ(actionFor(a.chord), a.action) << a.keys;
  }
  EXPECT_EQ(actionFor({Key::R, true}), Action::PreviousRevision);
  EXPECT_EQ(actionFor({Key::R, false}), Action::NextRevision);
  EXPECT_FALSE(actionFor({Key::G, true}));  // Shift+G is not G
}

}  // namespace
}  // namespace hyposcope::viewer
