// The key table of a file-format page in docs/ (| Table | Key | ... | Example
// | ... |), for tests that check the page against the code: a file built
// from the examples must read, and the keys the reader asks for must be the
// keys the page lists.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace vlp::test_support {

struct DocKey {
  std::string table;    // "" for top-level keys, "psd", "emitter" (for [[emitter]])
  bool array_of_tables;  // [[table]]
  std::string key;
  std::string example;  // a TOML value
};

// The rows of the page's key table (fails the test if it has none).
std::vector<DocKey> ReadDocKeyTable(const std::string& markdown_path);

// A TOML document with every key at its example value, one table per table
// (one entry of each [[table]]).
std::string TomlFromDocKeys(const std::vector<DocKey>& keys);

// "table.key" / "key", as vlp::TomlDocument::KeysAskedFor() names them,
// tables included.
std::set<std::string> DocKeyNames(const std::vector<DocKey>& keys);

}  // namespace vlp::test_support
