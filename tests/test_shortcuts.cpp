// SPDX-License-Identifier: MIT
// The keyboard tables are written once (editor/model/shortcuts.cpp, drawn by Help > Keyboard
// shortcuts): docs/viewer.md's two tables must say the same, row for row.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "model/shortcuts.h"

namespace {

using Row = std::vector<std::string>;

std::string trim(std::string s) {
  const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// The body rows of the markdown table whose header line is `header`.
std::vector<Row> table_after(const std::string& page, const std::string& header) {
  std::vector<Row> rows;
  size_t at = page.find(header + "\n");
  if (at == std::string::npos) return rows;
  std::istringstream lines(page.substr(at));
  std::string line;
  std::getline(lines, line);  // the header
  std::getline(lines, line);  // |---|---|
  while (std::getline(lines, line) && line.size() > 1 && line.front() == '|') {
    Row row;
    std::string cell;
    std::istringstream cells(line.substr(1));
    while (std::getline(cells, cell, '|')) row.push_back(trim(cell));
    rows.push_back(row);
  }
  return rows;
}

std::string viewer_page() {
  std::ifstream in(FX_SOURCE_DIR "/docs/viewer.md");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Shortcuts, ThePanelTableInTheDocsIsTheViewers) {
  const auto rows = table_after(
      viewer_page(), "| key | over the picture | over the Nodes canvas | over the inspector | over the timeline |");
  const auto code = fx::editor::panel_shortcuts();
  ASSERT_EQ(rows.size(), code.size()) << "docs/viewer.md's table and editor/model/shortcuts.cpp differ in rows";
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& c = code[i];
    EXPECT_EQ(rows[i], (Row{std::string(c.key), std::string(c.picture), std::string(c.canvas), std::string(c.inspector),
                            std::string(c.timeline)}))
        << "row " << i + 1;
  }
}

TEST(Shortcuts, TheGlobalTableInTheDocsIsTheViewers) {
  const auto rows = table_after(viewer_page(), "| key | does |");
  const auto code = fx::editor::global_shortcuts();
  ASSERT_EQ(rows.size(), code.size()) << "docs/viewer.md's table and editor/model/shortcuts.cpp differ in rows";
  for (size_t i = 0; i < rows.size(); ++i)
    EXPECT_EQ(rows[i], (Row{std::string(code[i].key), std::string(code[i].does)})) << "row " << i + 1;
}

}  // namespace
