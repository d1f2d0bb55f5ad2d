#include "vlp/calib/toml_reading.h"

#include <cmath>
#include <fstream>

#include "vlp/common/error.h"

namespace vlp::calib {
namespace {

std::string Where(const std::string& section, const std::string& key) {
  return (section.empty() ? std::string() : "[" + section + "] ") + key;
}

}  // namespace

toml::table ParseTomlFile(const std::string& path) {
  if (!std::ifstream(path)) throw Error(path, "cannot open file");
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw Error(path, "line " + std::to_string(where.line) + ": " + std::string(e.description()));
  }
}

void RejectUnknownKeys(const toml::table& table, const std::string& path, const std::string& section,
                       std::initializer_list<const char*> allowed) {
  for (const auto& [key, value] : table) {
    bool known = false;
    for (const char* a : allowed) known = known || key.str() == a;
    if (!known) throw Error(path, "unknown key " + Where(section, std::string(key.str())));
  }
}

double RequireNumber(const toml::table& table, const std::string& path, const std::string& section,
                     const char* key) {
  const toml::node* node = table.get(key);
  if (node == nullptr) throw Error(path, "missing key " + Where(section, key));
  const auto value = node->value<double>();
  if (!value) throw Error(path, Where(section, key) + ": expected a number");
  if (!std::isfinite(*value)) throw Error(path, Where(section, key) + ": value is not finite");
  return *value;
}

double NumberOr(const toml::table& table, const std::string& path, const std::string& section,
                const char* key, double fallback) {
  return table.contains(key) ? RequireNumber(table, path, section, key) : fallback;
}

bool BoolOr(const toml::table& table, const std::string& path, const std::string& section, const char* key,
            bool fallback) {
  const toml::node* node = table.get(key);
  if (node == nullptr) return fallback;
  const auto value = node->value<bool>();
  if (!value) throw Error(path, Where(section, key) + ": expected true or false");
  return *value;
}

std::string RequireIdText(const toml::table& table, const std::string& path, const std::string& section,
                          const char* key) {
  const toml::node* node = table.get(key);
  if (node == nullptr) throw Error(path, "missing key " + Where(section, key));
  if (const auto s = node->value_exact<std::string>()) return *s;
  if (const auto i = node->value_exact<int64_t>()) return std::to_string(*i);
  throw Error(path, Where(section, key) + ": expected an integer or a string");
}

const toml::table& RequireTable(const toml::table& table, const std::string& path, const char* key) {
  const toml::node* node = table.get(key);
  if (node == nullptr) throw Error(path, std::string("missing table [") + key + "]");
  const toml::table* t = node->as_table();
  if (t == nullptr) throw Error(path, std::string("[") + key + "] must be a table");
  return *t;
}

}  // namespace vlp::calib
