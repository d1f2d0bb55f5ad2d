// vlp_report as a library: reading the inputs (both forms of the fixes CSV),
// its required columns against docs/report.md, the match to the truth against
// `vlp accuracy`'s, and the plots' SVG and PNG.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>

#include "markdown_table.h"
#include "run_files.h"
#include "support/temp_path.h"
#include "vlp/common/error.h"
#include "vlp/locate/accuracy.h"
#include "vlp/report/report.h"

namespace vlp::report {
namespace {

using test_files::CountOf;
using test_files::PngSize;
using test_files::WriteRun;
using test_support::WriteTempFile;

std::string ErrorOf(const std::string& fixes, const std::string& truth, const std::string& impacts) {
  try {
    ReadReportData(fixes, truth, impacts);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ReportStatus, EachFormHasItsKind) {
  EXPECT_EQ(ClassifyStatus("ok"), StatusKind::kOk);
  EXPECT_EQ(ClassifyStatus("excluded:3"), StatusKind::kExcluded);
  EXPECT_EQ(ClassifyStatus("excluded:3+12"), StatusKind::kExcluded);
  EXPECT_EQ(ClassifyStatus("excluded:"), StatusKind::kOther);
  EXPECT_EQ(ClassifyStatus("inconsistent"), StatusKind::kInconsistent);
  EXPECT_EQ(ClassifyStatus("no_fix"), StatusKind::kNoFix);
  EXPECT_EQ(ClassifyStatus("too few emitters (1)"), StatusKind::kOther);
  EXPECT_STREQ(StatusKindName(StatusKind::kNoFix), "no_fix");
}

// docs/report.md's table is RequiredColumns(), and each column is one its writer writes.
TEST(ReportDoc, RequiredColumnsAreThePagesAndTheWriters) {
  const auto table = test_docs::MarkdownTable(VLP_SOURCE_DIR "/docs/report.md", "## Required columns");
  ASSERT_FALSE(table.empty());
  EXPECT_EQ(table[0], (std::vector<std::string>{"input", "column", "used for"}));
  ASSERT_EQ(table.size() - 1, RequiredColumns().size());
  for (size_t i = 0; i < RequiredColumns().size(); ++i) {
    const RequiredColumn& c = RequiredColumns()[i];
    EXPECT_EQ(table[i + 1], (std::vector<std::string>{c.input, c.column, c.use})) << "docs/report.md row " << i + 1;
  }
  std::set<std::string> fixes_header, impacts_header, truth_header;
  for (const auto& c : locate::FixColumns()) fixes_header.insert(c.name);
  for (const auto& c : rows::Columns()) impacts_header.insert(c.name);
  std::ostringstream truth;
  sim::WriteTruthCsv(truth, {});
  std::istringstream names(truth.str());
  for (std::string name; std::getline(names, name, ',');) truth_header.insert(name.back() == '\n' ? name.substr(0, name.size() - 1) : name);
  for (const RequiredColumn& c : RequiredColumns()) {
    const std::string input = c.input;
    const auto& header = input == "fixes" ? fixes_header : input == "truth" ? truth_header : impacts_header;
    EXPECT_TRUE(header.count(c.column)) << input << " has no column '" << c.column << "'";
  }
}

TEST(ReportData, ReadsTodaysFormAndCountsEachStatus) {
  const auto run = WriteRun("today");
  const ReportData d = ReadReportData(run.fixes, run.truth, run.impacts);
  ASSERT_EQ(d.fixes.size(), 12u);
  EXPECT_EQ(d.status_counts[size_t(StatusKind::kOk)], 8u);
  EXPECT_EQ(d.status_counts[size_t(StatusKind::kExcluded)], 1u);
  EXPECT_EQ(d.status_counts[size_t(StatusKind::kInconsistent)], 1u);
  EXPECT_EQ(d.status_counts[size_t(StatusKind::kNoFix)], 0u);
  EXPECT_EQ(d.status_counts[size_t(StatusKind::kOther)], 2u);
  EXPECT_EQ(d.other_statuses.at("too few emitters (1)"), 2u);
  EXPECT_FALSE(d.fixes[5].has_position);  // nan
  EXPECT_TRUE(d.fixes[9].has_position);   // inconsistent, with a position: drawn as flagged
  EXPECT_FALSE(IsGood(d.fixes[9]));
  EXPECT_FALSE(d.fixes[9].has_error);
  EXPECT_EQ(d.truth_positions, 3u);
  // Errors of the good fixes: (w % 4) + 1 mm.
  const std::vector<double> e = SortedErrors(d);
  EXPECT_EQ(e, (std::vector<double>{1, 1, 1, 2, 3, 3, 4, 4, 4}));
  EXPECT_DOUBLE_EQ(Quantile(e, 0.5), 3);
  EXPECT_DOUBLE_EQ(Quantile(e, 1.0), 4);
  ASSERT_EQ(d.snr_by_emitter.size(), 4u);
  EXPECT_EQ(d.snr_by_emitter.at(2).size(), 12u);
  EXPECT_DOUBLE_EQ(d.snr_by_emitter.at(2)[7].snr_db, 25 + 2 + 0.7);
  EXPECT_TRUE(d.snr_by_emitter.at(2)[7].flagged);
  EXPECT_DOUBLE_EQ(d.snr_by_emitter.at(2)[7].t_s, 0.07);
}

TEST(ReportData, ReadsTheIntegrityFormWithEmptyPoseFields) {
  const auto run = WriteRun("integrity", true);
  const ReportData d = ReadReportData(run.fixes, run.truth, "");
  EXPECT_EQ(d.status_counts[size_t(StatusKind::kNoFix)], 2u);
  EXPECT_EQ(d.status_counts[size_t(StatusKind::kOther)], 0u);
  EXPECT_EQ(d.status_counts[size_t(StatusKind::kInconsistent)], 1u);
  EXPECT_FALSE(d.fixes[5].has_position);
  EXPECT_FALSE(d.fixes[10].has_position);
  EXPECT_EQ(SortedErrors(d).size(), 9u);
  EXPECT_TRUE(d.snr_by_emitter.empty());
}

// The report's horizontal errors are `vlp accuracy`'s (same match by window, same skip).
TEST(ReportData, ErrorsAreTheAccuracyCommands) {
  std::string fixes = test_files::FixesCsv(false);
  fixes.replace(fixes.find(",inconsistent\n"), 14, ",ok\n");  // today's writer has no `inconsistent`
  const std::string fixes_path = WriteTempFile("acc_fixes.csv", fixes);
  const std::string truth = WriteTempFile("acc_truth.csv", test_files::TruthCsv());
  for (size_t skip : {0, 1}) {
    const ReportData d = ReadReportData(fixes_path, truth, "", skip);
    const locate::AccuracyReport a = locate::EvaluateFixes(fixes_path, truth, skip);
    const std::vector<double> e = SortedErrors(d);
    double sum = 0;
    for (double v : e) sum += v;
    ASSERT_EQ(e.size(), a.xy_mm.count) << skip;
    EXPECT_NEAR(sum / e.size(), a.xy_mm.mean, 1e-12) << skip;
    EXPECT_DOUBLE_EQ(e.back(), a.xy_mm.max) << skip;
    EXPECT_EQ(d.skipped_positions, skip);
  }
}

TEST(ReportData, EachBadInputIsAnErrorNamingTheFile) {
  const auto run = WriteRun("bad");
  std::string fixes = test_files::FixesCsv(false);
  // An `ok` row without its position.
  std::string no_pos = fixes;
  no_pos.replace(no_pos.find(",3.0000,250.0000,"), 17, ",nan,nan,");  // window 2, excluded:3
  const std::string p1 = WriteTempFile("bad_ok_nan.csv", no_pos);
  EXPECT_EQ(ErrorOf(p1, "", ""), p1 + ": line 4: status 'excluded:3' without a position (x_mm, y_mm empty or nan)")
      << no_pos;
  // A malformed number.
  std::string garbage = fixes;
  garbage.replace(garbage.find("501.0000"), 8, "50x.0000");
  const std::string p2 = WriteTempFile("bad_number.csv", garbage);
  EXPECT_EQ(ErrorOf(p2, "", ""), p2 + ": line 6, column 'x_mm': not a number: '50x.0000'");
  // A missing column.
  const std::string p3 = WriteTempFile("bad_no_status.csv", "window,x_mm,y_mm\n0,1,2\n");
  EXPECT_EQ(ErrorOf(p3, "", ""), p3 + ": missing column 'status'");
  // A window the truth does not have.
  const std::string p4 = WriteTempFile("bad_window.csv", fixes + "99,1.0,1,1,1,0,0,0,4,1,1,1,0,0,ok\n");
  EXPECT_EQ(ErrorOf(p4, run.truth, ""), p4 + ": window 99 is not in " + run.truth);
  // Impacts without SNR (the codec would read it as 0).
  const std::string p5 = WriteTempFile("bad_impacts.csv", "window,t_s,emitter,x_mm,y_mm,flags\n0,0.000000000,1,0.000000,0.000000,0\n");
  EXPECT_EQ(ErrorOf(run.fixes, "", p5), p5 + ": missing column 'snr_db'");
  // Truth without a column it needs.
  const std::string p6 = WriteTempFile("bad_truth.csv", "window,rx_x_mm,rx_y_mm,rx_z_mm\n0,0,0,0\n");
  EXPECT_EQ(ErrorOf(run.fixes, p6, ""), p6 + ": missing column 'rx_yaw_deg'");
  // No data rows.
  const std::string p7 = WriteTempFile("bad_empty.csv", locate::FixesCsvHeader());
  EXPECT_EQ(ErrorOf(p7, "", ""), p7 + ": no data rows");
}

// Each plot's SVG stands alone in the page: no XML declaration, every id
// prefixed with the plot's, every reference to one of its own ids.
TEST(ReportPlots, SvgIdsArePrefixedAndResolveWithinThePlot) {
  const auto run = WriteRun("svg");
  const ReportData d = ReadReportData(run.fixes, run.truth, run.impacts);
  const std::vector<Plot> plots = ReportPlots(d);
  ASSERT_EQ(plots.size(), 5u);
  std::set<std::string> all_ids;
  const std::regex id_re("id=\"([^\"]+)\""), ref_re("(?:href=\"#|url\\(#)([^\")]+)");
  for (const Plot& p : plots) {
    const std::string svg = RenderSvg(p);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u) << p.id;
    EXPECT_EQ(CountOf(svg, "<svg"), 1u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    std::set<std::string> ids;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), id_re); it != std::sregex_iterator(); ++it) {
      const std::string id = (*it)[1];
      EXPECT_EQ(id.rfind(p.id + "-", 0), 0u) << id;
      EXPECT_TRUE(all_ids.insert(id).second) << "id " << id << " twice";
      ids.insert(id);
    }
    EXPECT_FALSE(ids.empty()) << p.id << ": no glyph symbols (no text drawn?)";
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), ref_re); it != std::sregex_iterator(); ++it)
      EXPECT_TRUE(ids.count((*it)[1])) << p.id << ": reference to " << (*it)[1];
  }
}

TEST(ReportPlots, PngIsDecodableAtItsScale) {
  const auto run = WriteRun("png");
  const ReportData d = ReadReportData(run.fixes, "", "");
  const std::vector<Plot> plots = ReportPlots(d);
  ASSERT_EQ(plots.size(), 2u);
  EXPECT_EQ(plots[0].id, "track");
  EXPECT_EQ(plots[1].id, "status");
  for (const Plot& p : plots) {
    unsigned w = 0, h = 0;
    ASSERT_TRUE(PngSize(RenderPng(p, 1.5), &w, &h)) << p.id;
    EXPECT_EQ(w, unsigned(std::lround(p.width * 1.5)));
    EXPECT_EQ(h, unsigned(std::lround(p.height * 1.5)));
  }
}

// Degenerate runs still draw: one window without a position; one fix and its truth.
TEST(ReportPlots, ARunOfOneWindowDraws) {
  const std::string none = WriteTempFile("one_none.csv", "window,x_mm,y_mm,status\n0,,,no_fix\n");
  const ReportData d = ReadReportData(none, "", "");
  for (const Plot& p : ReportPlots(d)) EXPECT_NE(RenderSvg(p).find("</svg>"), std::string::npos) << p.id;
  const std::string one = WriteTempFile("one_fix.csv", "window,x_mm,y_mm,status\n0,1e6,1e6,ok\n");
  const std::string truth = WriteTempFile("one_truth.csv", "window,rx_x_mm,rx_y_mm,rx_z_mm,rx_yaw_deg\n0,1e6,1e6,0,0\n");
  const ReportData d1 = ReadReportData(one, truth, "");
  EXPECT_EQ(SortedErrors(d1), std::vector<double>{0.0});
  for (const Plot& p : ReportPlots(d1)) EXPECT_NE(RenderSvg(p).find("</svg>"), std::string::npos) << p.id;
}

TEST(ReportPlots, WhatIsDrawnFollowsTheInputs) {
  const auto run = WriteRun("which");
  auto ids = [](const ReportData& d) {
    std::vector<std::string> v;
    for (const Plot& p : ReportPlots(d)) v.push_back(p.id);
    return v;
  };
  EXPECT_EQ(ids(ReadReportData(run.fixes, run.truth, run.impacts)),
            (std::vector<std::string>{"track", "error_cdf", "error_map", "snr", "status"}));
  EXPECT_EQ(ids(ReadReportData(run.fixes, run.truth, "")),
            (std::vector<std::string>{"track", "error_cdf", "error_map", "status"}));
  EXPECT_EQ(ids(ReadReportData(run.fixes, "", run.impacts)), (std::vector<std::string>{"track", "snr", "status"}));
}

}  // namespace
}  // namespace vlp::report
