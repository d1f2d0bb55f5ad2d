// docs/site-toml.md and docs/calib-toml.md against the code that reads them.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <sstream>

#include "support/doc_key_table.h"
#include "vlp/calib/calibration_file.h"
#include "vlp/calib/site_file.h"
#include "vlp/common/toml_reader.h"

namespace vlp::calib {
namespace {

using test_support::DocKeyNames;
using test_support::ReadDocKeyTable;
using test_support::TomlFromDocKeys;

TEST(FormatDocs, SiteTomlListsExactlyTheKeysTheReaderKnows) {
  const auto keys = ReadDocKeyTable(VLP_SOURCE_DIR "/docs/site-toml.md");
  const TomlDocument doc = TomlDocument::Parse(TomlFromDocKeys(keys), "site-toml.md examples");
  const Site site = ReadSite(doc);
  EXPECT_EQ(site.emitters.size(), 1u);
  EXPECT_EQ(doc.KeysAskedFor(), DocKeyNames(keys));
}

TEST(FormatDocs, CalibTomlListsExactlyTheKeysTheReaderKnowsAndTheWriterWrites) {
  const auto keys = ReadDocKeyTable(VLP_SOURCE_DIR "/docs/calib-toml.md");
  const TomlDocument doc = TomlDocument::Parse(TomlFromDocKeys(keys), "calib-toml.md examples");
  const Calibration c = ReadCalibration(doc);
  EXPECT_EQ(doc.KeysAskedFor(), DocKeyNames(keys));

  std::ostringstream written;
  WriteCalibration(written, c);
  const toml::table t = toml::parse(written.str());
  std::set<std::string> names;
  for (const auto& [table, node] : t) {
    names.insert(std::string(table.str()));
    const auto visit = [&](const toml::table& sub) {
      for (const auto& [key, value] : sub) names.insert(std::string(table.str()) + "." + std::string(key.str()));
    };
    if (const auto* sub = node.as_table()) visit(*sub);
    if (const auto* array = node.as_array())
      for (const auto& entry : *array)
        if (const auto* sub = entry.as_table()) visit(*sub);
  }
  EXPECT_EQ(names, DocKeyNames(keys)) << written.str();
}

}  // namespace
}  // namespace vlp::calib
