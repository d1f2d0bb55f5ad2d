#include "support/doc_key_table.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace vlp::test_support {
namespace {

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  for (auto& c : cells) {
    c.erase(0, c.find_first_not_of(' '));
    c.erase(c.find_last_not_of(' ') + 1);
  }
  return cells;
}

std::string Unquote(const std::string& s) {
  if (s.size() >= 2 && s.front() == '`' && s.back() == '`') return s.substr(1, s.size() - 2);
  return s;
}

}  // namespace

std::vector<DocKey> ReadDocKeyTable(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::vector<DocKey> keys;
  std::string line;
  int table_col = -1, key_col = -1, example_col = -1;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) continue;
    const auto cells = Cells(line);
    if (table_col < 0) {
      for (size_t i = 0; i < cells.size(); ++i) {
        if (cells[i] == "Table") table_col = static_cast<int>(i);
        if (cells[i] == "Key") key_col = static_cast<int>(i);
        if (cells[i] == "Example") example_col = static_cast<int>(i);
      }
      continue;
    }
    if (cells.empty() || cells[0].rfind("---", 0) == 0) continue;
    DocKey k;
    std::string table = Unquote(cells.at(table_col));
    k.array_of_tables = table.rfind("[[", 0) == 0;
    if (table == "(top)") table.clear();
    else table = table.substr(k.array_of_tables ? 2 : 1, table.size() - (k.array_of_tables ? 4 : 2));
    k.table = table;
    k.key = Unquote(cells.at(key_col));
    k.example = Unquote(cells.at(example_col));
    keys.push_back(k);
  }
  EXPECT_FALSE(keys.empty()) << path << " has no | Table | Key | ... | Example | table";
  return keys;
}

std::string TomlFromDocKeys(const std::vector<DocKey>& keys) {
  std::ostringstream out;
  for (const auto& k : keys)
    if (k.table.empty()) out << k.key << " = " << k.example << "\n";
  std::vector<std::string> tables;
  for (const auto& k : keys) {
    if (k.table.empty()) continue;
    bool seen = false;
    for (const auto& t : tables) seen |= t == k.table;
    if (!seen) tables.push_back(k.table);
  }
  for (const auto& t : tables) {
    bool array = false;
    for (const auto& k : keys) array |= k.table == t && k.array_of_tables;
    out << "\n" << (array ? "[[" : "[") << t << (array ? "]]" : "]") << "\n";
    for (const auto& k : keys)
      if (k.table == t) out << k.key << " = " << k.example << "\n";
  }
  return out.str();
}

std::set<std::string> DocKeyNames(const std::vector<DocKey>& keys) {
  std::set<std::string> names;
  for (const auto& k : keys) {
    if (k.table.empty()) {
      names.insert(k.key);
    } else {
      // Each enclosing table is a key of its parent ("a.b" for [a.b]).
      std::string prefix;
      for (size_t dot = 0; dot != std::string::npos;) {
        dot = k.table.find('.', prefix.size() + (prefix.empty() ? 0 : 1));
        prefix = k.table.substr(0, dot);
        names.insert(prefix);
      }
      names.insert(k.table + "." + k.key);
    }
  }
  return names;
}

}  // namespace vlp::test_support
