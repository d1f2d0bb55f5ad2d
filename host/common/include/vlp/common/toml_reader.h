// The one strict reader of the toolkit's TOML files (receiver.toml,
// scenario.toml, site.toml, calib.toml, raw-capture sidecars).
//
// Parsing is toml++'s (it already rejects duplicate keys and redefined
// tables). On top of it, every accessor checks the value's type before
// converting it (an integer key must hold a TOML integer; a number key may
// hold either and must be finite; ranges are checked on the int64/double, so
// no out-of-range float reaches an integer cast), and Finish() rejects every
// key that no accessor read. Every problem is one vlp::Error line:
//
//   FILE:LINE: [table] key: problem
//
// with LINE the value's line (the table's for a missing key), "[table]" the
// dotted path of the table ("[emitter #2]" for the second [[emitter]];
// omitted at the top level).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

namespace vlp {

class TomlTable;

// A parsed file; owns the document every TomlTable of it points into.
class TomlDocument {
 public:
  // Reads and parses `path` (vlp::Error naming it if unreadable or not TOML).
  static TomlDocument Load(const std::string& path);
  // Parses `text`; `name` stands for the file in messages.
  static TomlDocument Parse(const std::string& text, const std::string& name);

  TomlDocument(TomlDocument&&) noexcept;
  TomlDocument& operator=(TomlDocument&&) noexcept;
  ~TomlDocument();

  TomlTable Root() const;
  const std::string& name() const { return name_; }

  // Every key a reader asked for, present or not, as "table.key" ("key" at
  // the top, "emitter.id" for every [[emitter]]): the file format as the code
  // knows it, which the docs' tests compare with each page's key table.
  const std::set<std::string>& KeysAskedFor() const { return *asked_; }

 private:
  TomlDocument(std::unique_ptr<toml::table> root, std::string name);
  std::unique_ptr<toml::table> root_;
  std::string name_;
  std::shared_ptr<std::set<std::string>> asked_;
};

// One table of a document, read strictly. Cheap to copy; every copy shares
// the record of which keys were read, so Finish() on any of them sees all.
class TomlTable {
 public:
  // Integer keys: the value must be a TOML integer within [lo, hi].
  int64_t Integer(const char* key, int64_t lo = INT64_MIN, int64_t hi = INT64_MAX) const;
  std::optional<int64_t> OptionalInteger(const char* key, int64_t lo = INT64_MIN, int64_t hi = INT64_MAX) const;

  // Number keys: integer or float, finite, within [lo, hi].
  double Number(const char* key, double lo = -1e308, double hi = 1e308) const;
  std::optional<double> OptionalNumber(const char* key, double lo = -1e308, double hi = 1e308) const;

  std::string String(const char* key) const;
  std::optional<std::string> OptionalString(const char* key) const;
  bool Bool(const char* key) const;
  std::optional<bool> OptionalBool(const char* key) const;

  // A string that must be one of `choices` (name, value); the error lists them.
  template <typename E>
  E Choice(const char* key, std::initializer_list<std::pair<const char*, E>> choices) const {
    return ChoiceOf(key, String(key), choices);
  }
  template <typename E>
  std::optional<E> OptionalChoice(const char* key, std::initializer_list<std::pair<const char*, E>> choices) const {
    const auto s = OptionalString(key);
    if (!s) return std::nullopt;
    return ChoiceOf(key, *s, choices);
  }

  // An array of exactly n numbers (finite).
  std::vector<double> Numbers(const char* key, size_t n) const;
  std::optional<std::vector<double>> OptionalNumbers(const char* key, size_t n) const;

  // An array of strings.
  std::optional<std::vector<std::string>> OptionalStrings(const char* key) const;

  // An array of arrays of n numbers each ([[2, 0.01], [3, 0.005]]); empty when absent.
  std::vector<std::vector<double>> NumberRows(const char* key, size_t n) const;

  TomlTable Table(const char* key) const;
  std::optional<TomlTable> OptionalTable(const char* key) const;
  // [[key]] entries; empty when absent.
  std::vector<TomlTable> TableArray(const char* key) const;

  bool Has(const char* key) const;
  bool IsString(const char* key) const;

  // A key renamed: reads `key`, or `old_key` with a deprecation warning on
  // stderr; both present is an error. Returns the name found (or nullptr).
  const char* Renamed(const char* key, const char* old_key) const;

  // Rejects every key of this table that no accessor read.
  void Finish() const;

  // "FILE:LINE: [table] key: problem", LINE the key's (or the table's).
  [[noreturn]] void Fail(const char* key, const std::string& problem) const;
  [[noreturn]] void FailTable(const std::string& problem) const;

  // The line of `key`'s value (or the table's when absent), for messages
  // about combinations of keys.
  int Line(const char* key) const;

 private:
  friend class TomlDocument;
  struct Seen;
  TomlTable(const toml::table& t, std::string path, std::string kind, const std::string* file,
            std::shared_ptr<std::set<std::string>> asked);
  const toml::node* Find(const char* key) const;
  std::string Where(const char* key) const;

  template <typename E>
  E ChoiceOf(const char* key, const std::string& s, std::initializer_list<std::pair<const char*, E>> choices) const {
    std::string all;
    for (const auto& [name, value] : choices) {
      if (s == name) return value;
      all += (all.empty() ? "" : ", ") + std::string(name);
    }
    Fail(key, "'" + s + "' is not one of " + all);
  }

  const toml::table* t_;
  std::string path_;         // "emitter #2", "" at the top
  std::string kind_;         // "emitter" for every [[emitter]]
  const std::string* file_;  // the document's name
  std::shared_ptr<Seen> seen_;
  std::shared_ptr<std::set<std::string>> asked_;
};

}  // namespace vlp
