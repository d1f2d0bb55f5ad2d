// The impact-row codec: exact text forms, write-then-read identity over the
// fields' whole ranges, the reader's errors, and docs/impact-rows.md's
// column table against the codec's column list.
#include "vlp/rows/impact_row_codec.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "markdown_table.h"
#include "vlp/common/error.h"
#include "support/temp_path.h"

namespace vlp::rows {
namespace {

std::string Line(const ImpactRow& row, unsigned sets, Format format = Format::kCsv) {
  std::ostringstream out;
  ImpactRowWriter(out, format, sets).Write(row);
  return out.str();
}

TEST(ImpactRowCodec, ExactDecimalForms) {
  ImpactRow row;
  row.window = 12;
  row.first_sample = 12 * 10000;
  row.t_ns = WindowStartNs(row.first_sample, 1000000);
  row.emitter = 2;
  row.frequency_mhz = 6000001;
  row.x_nm = -1;
  row.y_nm = 2147483647;
  row.amplitude_q8 = 1;
  row.snr_cb = -32768;
  row.flags = 15;
  row.clipped_samples = 7;
  row.overruns_total = 4294967295u;
  EXPECT_EQ(Line(row, kImpactColumns),
            "12,0.120000000,2,6000.001,-0.000001,2147.483647,0.00390625,-327.68,15,120000,7,0,4294967295\n");
  row.channel_amplitude_q8[3] = 4294967295u;
  row.dropped_frames = 3;
  EXPECT_EQ(Line(row, kChannelAmplitudeColumns | kLinkColumns),
            "0.00000000,0.00000000,0.00000000,16777215.99609375,3\n");
  EXPECT_EQ(Line(row, kLinkColumns, Format::kJsonl), "{\"dropped_frames\":3}\n");
  EXPECT_EQ(CsvHeader(kImpactColumns),
            "window,t_s,emitter,frequency_hz,x_mm,y_mm,amplitude,snr_db,flags,first_sample,clipped_samples,"
            "missing_samples,overruns_total");
}

TEST(ImpactRowCodec, WindowStartIsRoundedToTheNanosecond) {
  EXPECT_EQ(WindowStartNs(1000, 1000000), 1000000u);
  EXPECT_EQ(WindowStartNs(1, 3), 333333333u);
  EXPECT_EQ(WindowStartNs(2, 3), 666666667u);
  // Past 2^64 ns in a naive product (first_sample * 1e9): still exact.
  EXPECT_EQ(WindowStartNs(40000000000000ull, 1000000), 40000000000000000ull);
  EXPECT_EQ(WindowStartNs(1, 2.5), 400000000u);  // a non-integral rate (raw sidecar)
}

// Every field over its whole range, written then read: the same row.
TEST(ImpactRowCodec, WriteThenReadIsTheIdentity) {
  std::mt19937_64 random(12);
  std::vector<ImpactRow> rows;
  for (int i = 0; i < 2000; ++i) {
    ImpactRow row;
    for (const Column& c : Columns()) {
      const uint64_t span = static_cast<uint64_t>(c.max) - static_cast<uint64_t>(c.min);
      int64_t v = i == 0 ? c.min : i == 1 ? c.max : static_cast<int64_t>(c.min + random() % (span + (span < UINT64_MAX)));
      c.put(row, v);
    }
    rows.push_back(row);
  }
  std::ostringstream out;
  ImpactRowWriter writer(out, Format::kCsv, kImpactColumns | kChannelAmplitudeColumns | kLinkColumns);
  writer.Header();
  for (const ImpactRow& r : rows) writer.Write(r);
  const std::string path = test_support::WriteTempFile("all.csv", out.str());
  const std::vector<ImpactRow> back = ReadImpactRows(path);
  ASSERT_EQ(back.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i)
    for (const Column& c : Columns()) ASSERT_EQ(c.get(back[i]), c.get(rows[i])) << c.name << " row " << i;
}

TEST(ImpactRowCodec, ReaderTakesColumnsByNameAndShorterDecimals) {
  const std::string path = test_support::WriteTempFile(
      "short.csv", "flags,y_mm,x_mm,emitter,t_s,window,other\n0,-1.5,2,7,0.25,3,text\n");
  const std::vector<ImpactRow> rows = ReadImpactRows(path);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].window, 3u);
  EXPECT_EQ(rows[0].t_ns, 250000000u);
  EXPECT_EQ(rows[0].emitter, 7);
  EXPECT_EQ(rows[0].x_nm, 2000000);
  EXPECT_EQ(rows[0].y_nm, -1500000);
  EXPECT_EQ(rows[0].amplitude_q8, 0u);  // absent: 0
}

TEST(ImpactRowCodec, ReaderRejectsWhatIsNotExact) {
  const std::string head = "window,t_s,emitter,x_mm,y_mm,flags,amplitude\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"0,0,1,0.1234567,0,0,0", "column 'x_mm': more than 6 decimals: '0.1234567'"},
      {"0,0,1,nan,0,0,0", "column 'x_mm': not a decimal number: 'nan'"},
      {"0,0,1,1e3,0,0,0", "column 'x_mm': not a decimal number: '1e3'"},
      {"0,0,1,2147.483648,0,0,0", "column 'x_mm': out of range: '2147.483648'"},
      {"0,0,1,0,0,0,0.001", "column 'amplitude': not a multiple of 1/256: '0.001'"},
      {"0,0,65536,0,0,0,0", "column 'emitter': out of range: '65536'"},
      {"-1,0,1,0,0,0,0", "column 'window': out of range: '-1'"},
      {"0,-0.1,1,0,0,0,0", "column 't_s': out of range: '-0.1'"},
      {"0,0,1.0,0,0,0,0", "column 'emitter': not an integer: '1.0'"},
      {"0,0,1,0,0,,0", "column 'flags': not an integer: ''"},
      {"0,0,1,.5,0,0,0", "column 'x_mm': not a decimal number: '.5'"},
  };
  for (const auto& [line, why] : bad) {
    const std::string path = test_support::WriteTempFile("bad.csv", head + line + "\n");
    try {
      ReadImpactRows(path);
      ADD_FAILURE() << line;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), path + ": line 2, " + why) << line;
    }
  }
  const std::string missing = test_support::WriteTempFile("missing.csv", "window,t_s,emitter,x_mm,flags\n0,0,1,0,0\n");
  EXPECT_THROW(ReadImpactRows(missing), Error);
  const std::string empty = test_support::WriteTempFile("empty.csv", head);
  try {
    ReadImpactRows(empty);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), empty + ": no data rows");
  }
}

const char* SetName(unsigned set) {
  return set == kImpactColumns ? "impact" : set == kChannelAmplitudeColumns ? "channels" : "link";
}

// docs/impact-rows.md's "## Columns" table is the codec's column list.
TEST(ImpactRowDoc, ColumnTableIsTheCodecs) {
  const auto table = test_docs::MarkdownTable(VLP_SOURCE_DIR "/docs/impact-rows.md", "## Columns");
  ASSERT_FALSE(table.empty());
  EXPECT_EQ(table[0], (std::vector<std::string>{"column", "set", "unit", "field", "read", "meaning"}));
  ASSERT_EQ(table.size() - 1, Columns().size());
  for (size_t i = 0; i < Columns().size(); ++i) {
    const Column& c = Columns()[i];
    const std::vector<std::string> want = {c.name, SetName(c.set), c.unit, c.field, c.required_to_read ? "required" : "",
                                           c.meaning};
    // The field cell is `name` (unit): without its backticks.
    std::vector<std::string> got = table[i + 1];
    got[3].erase(std::remove(got[3].begin(), got[3].end(), '`'), got[3].end());
    EXPECT_EQ(got, want) << "docs/impact-rows.md row " << i + 1;
  }
}

}  // namespace
}  // namespace vlp::rows
