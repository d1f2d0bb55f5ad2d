// The cells of the markdown tables under one "## " heading of a docs/ page
// (header row first, the |---| line left out; a cell's surrounding
// backticks removed), for tests that hold a page's table against the code.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace vlp::test_docs {

inline std::vector<std::vector<std::string>> MarkdownTable(const std::string& path, const std::string& heading) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) inside = line == heading;
    if (!inside || line.rfind("| ", 0) != 0 || line.rfind("|---", 0) == 0) continue;
    std::vector<std::string> cells;
    std::istringstream l(line.substr(1));
    for (std::string cell; std::getline(l, cell, '|');) {
      const size_t b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
      cell = b == std::string::npos ? "" : cell.substr(b, e - b + 1);
      if (cell.size() >= 2 && cell.front() == '`' && cell.find('`', 1) == cell.size() - 1)
        cell = cell.substr(1, cell.size() - 2);
      cells.push_back(cell);
    }
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace vlp::test_docs
