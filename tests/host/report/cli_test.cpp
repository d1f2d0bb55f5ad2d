// `vlp report` through the executable: each bad input or output refused in
// one line with the report left as it was, the plots per inputs, the PNGs,
// and the page loaded by a real browser (Debian's chromium, headless).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include "run_files.h"
#include "support/temp_path.h"
#include "support/vlp_command.h"

namespace vlp::report {
namespace {

using test_files::CountOf;
using test_files::PngSize;
using test_files::RunFiles;
using test_files::WriteRun;
using test_support::ReadFile;
using test_support::RunCommand;
using test_support::RunVlp;
using test_support::TempPath;
using test_support::WriteTempFile;

std::string Args(const RunFiles& r, bool truth, bool impacts) {
  return r.fixes + (truth ? " --truth " + r.truth : "") + (impacts ? " --impacts " + r.impacts : "");
}

// The report's plots, by their figures' ids.
std::vector<std::string> FigureIds(const std::string& html) {
  std::vector<std::string> ids;
  const std::string mark = "<figure class=\"plot\" id=\"";
  for (size_t at = html.find(mark); at != std::string::npos; at = html.find(mark, at + 1)) {
    const size_t b = at + mark.size();
    ids.push_back(html.substr(b, html.find('"', b) - b));
  }
  return ids;
}

TEST(ReportCli, AllInputsGiveFivePlotsInOneSelfContainedPage) {
  const RunFiles r = WriteRun("all");
  const std::string out = TempPath("all.html");
  std::string err;
  ASSERT_EQ(RunVlp("report " + Args(r, true, true) + " --out " + out, &err), 0) << err;
  EXPECT_EQ(err, "");
  const std::string html = ReadFile(out);
  EXPECT_EQ(FigureIds(html), (std::vector<std::string>{"track", "error_cdf", "error_map", "snr", "status"}));
  EXPECT_EQ(CountOf(html, "<svg"), 5u);
  EXPECT_EQ(CountOf(html, "</svg>"), 5u);
  // Nothing to run, nothing to fetch.
  EXPECT_EQ(CountOf(html, "<script"), 0u);
  EXPECT_EQ(CountOf(html, "src="), 0u);
  EXPECT_EQ(CountOf(html, "href=\"http"), 0u);
  EXPECT_EQ(CountOf(html, "<link"), 0u);
  EXPECT_EQ(CountOf(html, "url(http"), 0u);
  // The status counts and the accuracy summary as text.
  EXPECT_NE(html.find("<tr><td>inconsistent</td><td class=\"n\">1</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("<tr><th>max (mm)</th><td class=\"n\">4.000</td></tr>"), std::string::npos);
}

TEST(ReportCli, FewerInputsFewerPlots) {
  const RunFiles r = WriteRun("fewer");
  const std::string out = TempPath("fewer.html");
  std::string err;
  ASSERT_EQ(RunVlp("report " + Args(r, false, true) + " --out " + out, &err), 0) << err;
  EXPECT_EQ(FigureIds(ReadFile(out)), (std::vector<std::string>{"track", "snr", "status"}));
  EXPECT_NE(ReadFile(out).find("give <code>--truth"), std::string::npos);
  ASSERT_EQ(RunVlp("report " + Args(r, true, false) + " --out " + out, &err), 0) << err;
  EXPECT_EQ(FigureIds(ReadFile(out)), (std::vector<std::string>{"track", "error_cdf", "error_map", "status"}));
  ASSERT_EQ(RunVlp("report " + Args(r, false, false) + " --out " + out, &err), 0) << err;
  EXPECT_EQ(FigureIds(ReadFile(out)), (std::vector<std::string>{"track", "status"}));
  EXPECT_EQ(CountOf(ReadFile(out), "<svg"), 2u);
}

TEST(ReportCli, IntegrityFormReads) {
  const RunFiles r = WriteRun("integrity_cli", true);
  const std::string out = TempPath("integrity.html");
  std::string err;
  ASSERT_EQ(RunVlp("report " + Args(r, true, true) + " --out " + out, &err), 0) << err;
  EXPECT_NE(ReadFile(out).find("<tr><td>no_fix</td><td class=\"n\">2</td></tr>"), std::string::npos);
}

TEST(ReportCli, PngDirGetsEachPlotAsADecodablePng) {
  const RunFiles r = WriteRun("png");
  const std::string dir = TempPath("pngs");  // created by the command
  std::string err;
  ASSERT_EQ(RunVlp("report " + Args(r, true, true) + " --out " + TempPath("png.html") + " --png-dir " + dir +
                       " --png-scale 2",
                   &err),
            0)
      << err;
  for (const char* id : {"track", "error_cdf", "error_map", "snr", "status"}) {
    unsigned w = 0, h = 0;
    ASSERT_TRUE(PngSize(ReadFile(dir + "/" + id + ".png"), &w, &h)) << id;
    EXPECT_EQ(w, 1280u) << id;
    EXPECT_EQ(h, std::string(id) == "status" ? 520u : 840u) << id;
  }
}

// Each refusal: exit status 2, one line naming the file and the problem, the
// existing report (and the inputs) as they were.
TEST(ReportCli, EachBadInputOrOutputIsOneLineAndTheOldReportStays) {
  const RunFiles r = WriteRun("errors");
  const std::string out = WriteTempFile("errors.html", "the old report\n");
  const std::string not_a_dir = WriteTempFile("not_a_dir", "x\n");
  std::string fixes = ReadFile(r.fixes);
  const std::string no_status = WriteTempFile("no_status.csv", "window,x_mm,y_mm\n0,1,2\n");
  std::string garbage = fixes;
  garbage.replace(garbage.find("501.0000"), 8, "50x.0000");
  const std::string bad_number = WriteTempFile("bad_number.csv", garbage);
  struct Case {
    std::string args, error;
  };
  const std::vector<Case> cases = {
      {r.fixes + " --truth " + r.truth + " --out " + r.truth, r.truth + ": is also an input of this run"},
      {r.fixes + " --out " + r.fixes, r.fixes + ": is also an input of this run"},
      {r.fixes + " --out " + out + " --png-dir " + not_a_dir, not_a_dir + ": not a directory (--png-dir)"},
      {r.fixes + " --out " + out + " --png-dir " + TempPath("no/such/dir"), TempPath("no/such/dir") + ": cannot create the --png-dir folder: No such file or directory"},
      {no_status + " --out " + out, no_status + ": missing column 'status'"},
      {bad_number + " --out " + out, bad_number + ": line 6, column 'x_mm': not a number: '50x.0000'"},
      {TempPath("missing.csv") + " --out " + out, TempPath("missing.csv") + ": "},
      {r.fixes + " --impacts " + no_status + " --out " + out, no_status + ": missing column 'snr_db'"},
      {r.fixes + " --out /dev/full", "/dev/full: write failed"},
  };
  for (const Case& c : cases) {
    std::string err;
    EXPECT_EQ(RunVlp("report " + c.args, &err), 2) << c.args;
    EXPECT_EQ(err.rfind("vlp: error: " + c.error, 0), 0u) << c.args << "\n" << err;
    EXPECT_EQ(CountOf(err, "\n"), 1u) << err;
    EXPECT_EQ(ReadFile(out), "the old report\n") << c.args;
  }
  EXPECT_EQ(ReadFile(r.fixes), fixes);
  EXPECT_EQ(ReadFile(r.truth), test_files::TruthCsv());
}

// A real browser: chromium renders the page (a screenshot of its size, not
// blank) and its DOM holds the five SVGs as elements, text drawn in them.
TEST(ReportBrowser, ChromiumRendersThePlots) {
  struct stat st;
  ASSERT_EQ(stat(VLP_CHROMIUM, &st), 0) << VLP_CHROMIUM << " missing (tools/install-deps installs chromium)";
  const RunFiles r = WriteRun("browser");
  const std::string out = TempPath("browser.html");
  std::string err;
  ASSERT_EQ(RunVlp("report " + Args(r, true, true) + " --out " + out, &err), 0) << err;
  const std::string chromium = std::string("timeout 120 ") + VLP_CHROMIUM +
                               " --headless=new --no-sandbox --disable-gpu --user-data-dir=" + TempPath("chromium") +
                               " --window-size=1200,2000 ";
  const std::string shot = TempPath("report.png");
  ASSERT_EQ(RunCommand(chromium + "--screenshot=" + shot + " file://" + out, nullptr, &err), 0) << err;
  const std::string png = ReadFile(shot);
  unsigned w = 0, h = 0;
  ASSERT_TRUE(PngSize(png, &w, &h)) << err;
  EXPECT_EQ(w, 1200u);
  EXPECT_EQ(h, 2000u);
  EXPECT_GT(png.size(), 40000u) << "a near-blank screenshot";
  std::string dom;
  ASSERT_EQ(RunCommand(chromium + "--dump-dom file://" + out, &dom, &err), 0) << err;
  EXPECT_EQ(CountOf(dom, "<svg"), 5u) << dom.substr(0, 2000);
  EXPECT_EQ(CountOf(dom, "<figure class=\"plot\""), 5u);
  EXPECT_GT(CountOf(dom, "<use "), 50u) << "no glyphs in the SVGs";
}

}  // namespace
}  // namespace vlp::report
