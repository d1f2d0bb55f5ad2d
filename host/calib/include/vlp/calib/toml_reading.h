// Strict reading of the toolkit's TOML files: every key is known, every
// required key present, every value of the right type. Errors are one line:
// "FILE: [section] key: problem".
#pragma once

#include <toml++/toml.h>

#include <initializer_list>
#include <string>

namespace vlp::calib {

toml::table ParseTomlFile(const std::string& path);

// Throws if `table` has a key not in `allowed`.
void RejectUnknownKeys(const toml::table& table, const std::string& path, const std::string& section,
                       std::initializer_list<const char*> allowed);

double RequireNumber(const toml::table& table, const std::string& path, const std::string& section,
                     const char* key);
double NumberOr(const toml::table& table, const std::string& path, const std::string& section,
                const char* key, double fallback);
bool BoolOr(const toml::table& table, const std::string& path, const std::string& section,
            const char* key, bool fallback);
std::string RequireIdText(const toml::table& table, const std::string& path, const std::string& section,
                          const char* key);
const toml::table& RequireTable(const toml::table& table, const std::string& path, const char* key);

}  // namespace vlp::calib
