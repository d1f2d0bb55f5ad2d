// docs/receiver-toml.md's key tables against the code: every documented key
// (with its example) is read, and every key the writers write is documented.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "vlp/config/config_words.h"
#include "vlp/config/receiver_toml.h"

namespace vlp::config {
namespace {

std::string Strip(std::string s) {
  std::string out;
  for (char c : s)
    if (c != '`') out += c;
  const size_t a = out.find_first_not_of(' ');
  const size_t b = out.find_last_not_of(' ');
  return a == std::string::npos ? "" : out.substr(a, b - a + 1);
}

// The rows (cells, backticks removed) of the table after the marker line.
std::vector<std::vector<std::string>> TableAfter(const std::string& marker) {
  std::ifstream in(std::string(VLP_DOCS_DIR) + "/receiver-toml.md");
  EXPECT_TRUE(in) << "docs/receiver-toml.md";
  std::string line;
  while (std::getline(in, line) && line.rfind(marker, 0) != 0) {
  }
  std::vector<std::vector<std::string>> rows;
  int n = 0;
  while (std::getline(in, line) && !line.empty() && line[0] == '|') {
    if (n++ < 2) continue;  // header and separator
    std::vector<std::string> cells;
    std::stringstream s(line.substr(1));
    std::string cell;
    while (std::getline(s, cell, '|')) cells.push_back(Strip(cell));
    rows.push_back(cells);
  }
  EXPECT_FALSE(rows.empty()) << marker;
  return rows;
}

// Every setting away from its default, every table written: cdma.
ReceiverParams Full() {
  ReceiverParams p;
  p.method = Method::kCdma;
  p.kasami_bits = 10;
  p.min_snr_cb = 1250;
  p.min_amplitude_q8 = 640;
  p.detection_pfa_fe15 = 100000000000;  // 1e-4
  p.interference_test = false;
  p.adc_bits = 12;
  p.emitter[p.num_emitters++] = {1, 50000125, 1};
  return p;
}

// "[table] key" of every key = value line of a TOML text ("[[emitter]] id").
std::set<std::string> KeysOf(const std::string& toml) {
  std::set<std::string> keys;
  std::stringstream s(toml);
  std::string line, table;
  while (std::getline(s, line)) {
    if (line.empty()) continue;
    if (line[0] == '[') {
      table = line + " ";
      continue;
    }
    keys.insert(table + line.substr(0, line.find(" =")));
  }
  return keys;
}

TEST(ReceiverTomlDoc, KeyTableMatchesTheReaderAndTheWriter) {
  std::map<std::string, std::vector<std::string>> by_table;  // "" / "[psd]" -> "key = example"
  std::set<std::string> documented;
  for (const auto& row : TableAfter("<!-- receiver.toml keys")) {
    ASSERT_GE(row.size(), 2u);
    documented.insert(row[0]);
    const size_t space = row[0].find(' ');
    const std::string table = space == std::string::npos ? "" : row[0].substr(0, space);
    const std::string key = space == std::string::npos ? row[0] : row[0].substr(space + 1);
    by_table[table].push_back(key + " = " + row[1]);
  }
  // One file of every documented key with its example: the reader takes it
  // (an undocumented-in-code key would be "unknown key") and Validate too.
  std::string toml;
  for (const auto& [table, lines] : by_table) {
    if (!table.empty()) toml += table + "\n";
    for (const auto& l : lines) toml += l + "\n";
  }
  const ReceiverToml read = ParseReceiverToml(toml, "docs example");
  EXPECT_NO_THROW(CheckParams(read.params, "docs example")) << toml;
  // Every key the writer writes is in the table, and nothing more.
  EXPECT_EQ(KeysOf(ReceiverTomlText(Full())), documented);
}

TEST(ReceiverTomlDoc, WordTableMatchesTheParserAndTheWriter) {
  std::set<std::string> documented;
  for (const auto& row : TableAfter("<!-- config words")) {
    ASSERT_GE(row.size(), 2u);
    documented.insert(row[0]);
    ReceiverParams p;
    EXPECT_NO_THROW(ParseReceiverWordsText(row[1], "docs example")) << row[1];
    EXPECT_EQ(row[1].rfind(row[0] + "=", 0), 0u) << row[1];
  }
  std::set<std::string> written = {"psd_mm"};  // the one alias (both sides)
  const std::string words = ReceiverWordsText(Full());
  const char* at = words.c_str();
  Word w;
  while (NextWord(at, w)) written.insert(std::string(w.key, w.key_len));
  EXPECT_EQ(written, documented);
}

}  // namespace
}  // namespace vlp::config
