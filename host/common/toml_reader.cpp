#include "vlp/common/toml_reader.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "vlp/common/error.h"
#include "vlp/common/input_file.h"
#include "vlp/common/number_format.h"

namespace vlp {

struct TomlTable::Seen {
  std::set<std::string> keys;
};

namespace {

std::string Range(int64_t lo, int64_t hi) {
  if (lo == INT64_MIN) return "at most " + std::to_string(hi);
  if (hi == INT64_MAX) return "at least " + std::to_string(lo);
  return "in " + std::to_string(lo) + ".." + std::to_string(hi);
}

std::string Range(double lo, double hi) {
  if (lo <= -1e308) return "at most " + NumberForMessage(hi);
  if (hi >= 1e308) return "at least " + NumberForMessage(lo);
  return "in " + NumberForMessage(lo) + ".." + NumberForMessage(hi);
}

}  // namespace

TomlDocument::TomlDocument(std::unique_ptr<toml::table> root, std::string name)
    : root_(std::move(root)), name_(std::move(name)), asked_(std::make_shared<std::set<std::string>>()) {}
TomlDocument::TomlDocument(TomlDocument&&) noexcept = default;
TomlDocument& TomlDocument::operator=(TomlDocument&&) noexcept = default;
TomlDocument::~TomlDocument() = default;

TomlDocument TomlDocument::Parse(const std::string& text, const std::string& name) {
  try {
    return TomlDocument(std::make_unique<toml::table>(toml::parse(text, name)), name);
  } catch (const toml::parse_error& e) {
    throw Error(name + ":" + std::to_string(e.source().begin.line) + ": not valid TOML: " +
                std::string(e.description()));
  }
}

TomlDocument TomlDocument::Load(const std::string& path) {
  std::ifstream in = OpenInputFile(path);
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path, "read error");
  return Parse(text.str(), path);
}

TomlTable TomlDocument::Root() const { return TomlTable(*root_, "", "", &name_, asked_); }

TomlTable::TomlTable(const toml::table& t, std::string path, std::string kind, const std::string* file,
                     std::shared_ptr<std::set<std::string>> asked)
    : t_(&t),
      path_(std::move(path)),
      kind_(std::move(kind)),
      file_(file),
      seen_(std::make_shared<Seen>()),
      asked_(std::move(asked)) {}

const toml::node* TomlTable::Find(const char* key) const {
  seen_->keys.insert(key);
  asked_->insert(kind_.empty() ? std::string(key) : kind_ + "." + key);
  return t_->get(key);
}

bool TomlTable::Has(const char* key) const { return t_->contains(key); }

bool TomlTable::IsString(const char* key) const {
  const toml::node* n = t_->get(key);
  return n && n->is_string();
}

int TomlTable::Line(const char* key) const {
  const toml::node* n = t_->get(key);
  const auto& src = n ? n->source() : t_->source();
  return static_cast<int>(src.begin.line);
}

std::string TomlTable::Where(const char* key) const {
  std::string s = *file_ + ":" + std::to_string(Line(key)) + ": ";
  if (!path_.empty()) s += "[" + path_ + "] ";
  return s;
}

void TomlTable::Fail(const char* key, const std::string& problem) const {
  throw Error(Where(key) + key + ": " + problem);
}

void TomlTable::FailTable(const std::string& problem) const {
  std::string s = *file_ + ":" + std::to_string(t_->source().begin.line) + ": ";
  if (!path_.empty()) s += "[" + path_ + "] ";
  throw Error(s + problem);
}

std::optional<int64_t> TomlTable::OptionalInteger(const char* key, int64_t lo, int64_t hi) const {
  const toml::node* n = Find(key);
  if (!n) return std::nullopt;
  if (!n->is_integer()) Fail(key, n->is_floating_point() ? "must be an integer, not a float" : "must be an integer");
  const int64_t v = n->as_integer()->get();
  if (v < lo || v > hi) Fail(key, std::to_string(v) + " must be " + Range(lo, hi));
  return v;
}

int64_t TomlTable::Integer(const char* key, int64_t lo, int64_t hi) const {
  const auto v = OptionalInteger(key, lo, hi);
  if (!v) Fail(key, "missing");
  return *v;
}

std::optional<double> TomlTable::OptionalNumber(const char* key, double lo, double hi) const {
  const toml::node* n = Find(key);
  if (!n) return std::nullopt;
  if (!n->is_number()) Fail(key, "must be a number");
  const double v = n->is_integer() ? static_cast<double>(n->as_integer()->get()) : n->as_floating_point()->get();
  if (!std::isfinite(v)) Fail(key, "must be finite");
  if (v < lo || v > hi) Fail(key, NumberForMessage(v) + " must be " + Range(lo, hi));
  return v;
}

double TomlTable::Number(const char* key, double lo, double hi) const {
  const auto v = OptionalNumber(key, lo, hi);
  if (!v) Fail(key, "missing");
  return *v;
}

std::optional<std::string> TomlTable::OptionalString(const char* key) const {
  const toml::node* n = Find(key);
  if (!n) return std::nullopt;
  if (!n->is_string()) Fail(key, "must be a string");
  return n->as_string()->get();
}

std::string TomlTable::String(const char* key) const {
  auto v = OptionalString(key);
  if (!v) Fail(key, "missing");
  return *v;
}

std::optional<bool> TomlTable::OptionalBool(const char* key) const {
  const toml::node* n = Find(key);
  if (!n) return std::nullopt;
  if (!n->is_boolean()) Fail(key, "must be true or false");
  return n->as_boolean()->get();
}

bool TomlTable::Bool(const char* key) const {
  const auto v = OptionalBool(key);
  if (!v) Fail(key, "missing");
  return *v;
}

std::optional<std::vector<double>> TomlTable::OptionalNumbers(const char* key, size_t n) const {
  const toml::node* node = Find(key);
  if (!node) return std::nullopt;
  const toml::array* a = node->as_array();
  const std::string want = "must be an array of " + std::to_string(n) + " numbers";
  if (!a || a->size() != n) Fail(key, want);
  std::vector<double> out;
  for (const toml::node& e : *a) {
    if (!e.is_number()) Fail(key, want);
    const double v = e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get();
    if (!std::isfinite(v)) Fail(key, "must be finite");
    out.push_back(v);
  }
  return out;
}

std::vector<double> TomlTable::Numbers(const char* key, size_t n) const {
  auto v = OptionalNumbers(key, n);
  if (!v) Fail(key, "missing");
  return *v;
}

std::optional<std::vector<std::string>> TomlTable::OptionalStrings(const char* key) const {
  const toml::node* node = Find(key);
  if (!node) return std::nullopt;
  const toml::array* a = node->as_array();
  if (!a) Fail(key, "must be an array of strings");
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    if (!e.is_string()) Fail(key, "must be an array of strings");
    out.push_back(e.as_string()->get());
  }
  return out;
}

std::vector<std::vector<double>> TomlTable::NumberRows(const char* key, size_t n) const {
  std::vector<std::vector<double>> out;
  const toml::node* node = Find(key);
  if (!node) return out;
  const toml::array* a = node->as_array();
  const std::string want = "must be an array of arrays of " + std::to_string(n) + " numbers";
  if (!a) Fail(key, want);
  for (const toml::node& row : *a) {
    const toml::array* r = row.as_array();
    if (!r || r->size() != n) Fail(key, want);
    std::vector<double> values;
    for (const toml::node& e : *r) {
      if (!e.is_number()) Fail(key, want);
      const double v = e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get();
      if (!std::isfinite(v)) Fail(key, "must be finite");
      values.push_back(v);
    }
    out.push_back(values);
  }
  return out;
}

std::optional<TomlTable> TomlTable::OptionalTable(const char* key) const {
  const toml::node* n = Find(key);
  if (!n) return std::nullopt;
  if (!n->is_table()) Fail(key, "must be a table ([" + std::string(key) + "])");
  return TomlTable(*n->as_table(), path_.empty() ? key : path_ + "." + key,
                   kind_.empty() ? key : kind_ + "." + key, file_, asked_);
}

TomlTable TomlTable::Table(const char* key) const {
  auto t = OptionalTable(key);
  if (!t) FailTable("missing table [" + (path_.empty() ? std::string(key) : path_ + "." + key) + "]");
  return *t;
}

std::vector<TomlTable> TomlTable::TableArray(const char* key) const {
  std::vector<TomlTable> out;
  const toml::node* n = Find(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) Fail(key, "must be an array of tables ([[" + std::string(key) + "]])");
  const std::string base = path_.empty() ? key : path_ + "." + key;
  const std::string kind = kind_.empty() ? key : kind_ + "." + key;
  for (size_t i = 0; i < a->size(); ++i)
    out.push_back(TomlTable(*(*a)[i].as_table(), base + " #" + std::to_string(i + 1), kind, file_, asked_));
  return out;
}

const char* TomlTable::Renamed(const char* key, const char* old_key) const {
  const bool has_new = Has(key);
  const bool has_old = Has(old_key);
  if (has_new && has_old) Fail(old_key, std::string("renamed ") + key + "; give only " + key);
  if (has_old) {
    std::cerr << "vlp: warning: " << Where(old_key) << old_key << ": renamed " << key
              << "; the old name is still read but will be refused in a later version\n";
    return old_key;
  }
  return has_new ? key : nullptr;
}

void TomlTable::Finish() const {
  for (const auto& [k, v] : *t_) {
    const std::string key(k.str());
    if (!seen_->keys.count(key)) {
      std::string s = *file_ + ":" + std::to_string(v.source().begin.line) + ": ";
      if (!path_.empty()) s += "[" + path_ + "] ";
      throw Error(s + key + ": unknown key");
    }
  }
}

}  // namespace vlp
