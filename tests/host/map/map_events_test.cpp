// host/map: the events' fields against docs/live-map.md, the 95 % ellipse,
// the event text of a window with and without a position, --http's parsing,
// and the server's bounded history (a client that joins late skips what was
// dropped; a client that reads nothing does not hold up TakeFix).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "vlp/common/error.h"
#include "vlp/common/output_table.h"
#include "vlp/live/live_pipeline.h"
#include "vlp/map/map_events.h"
#include "vlp/map/map_server.h"
#include "vlp/rows/impact_row_codec.h"

namespace vlp::map {
namespace {

const double kChi2 = 5.991464547107979;  // chi-square, 2 dof, 0.95

// {heading: rows "name|unit|meaning"} of the page's field tables.
std::map<std::string, std::vector<std::string>> DocTables() {
  std::ifstream in(std::string(VLP_SOURCE_DIR) + "/docs/live-map.md");
  EXPECT_TRUE(in.good());
  std::map<std::string, std::vector<std::string>> tables;
  std::string heading;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("### ", 0) == 0) heading = line.substr(4);
    if (line.rfind("| `", 0) != 0 || heading.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream s(line.substr(1));
    for (std::string cell; std::getline(s, cell, '|');) {
      const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    if (cells.size() < 3) continue;
    tables[heading].push_back(cells[0].substr(1, cells[0].size() - 2) + "|" + cells[1] + "|" + cells[2]);
  }
  return tables;
}

std::vector<std::string> Rows(const std::vector<EventField>& fields) {
  std::vector<std::string> rows;
  for (const EventField& f : fields) rows.push_back(std::string(f.name) + "|" + f.unit + "|" + f.meaning);
  return rows;
}

TEST(MapDocs, FieldTablesAreTheCodes) {
  const auto tables = DocTables();
  const std::pair<const char*, const std::vector<EventField>*> expected[] = {
      {"`site`", &SiteEventFields()},      {"`site` emitters[]", &SiteEmitterFields()},
      {"`fix`", &FixEventFields()},        {"`fix` counts", &FixCountFields()},
      {"`fix` ellipse95", &EllipseFields()}, {"`end`", &EndEventFields()}};
  for (const auto& [heading, fields] : expected) {
    ASSERT_TRUE(tables.count(heading)) << "docs/live-map.md: no table under ### " << heading;
    EXPECT_EQ(tables.at(heading), Rows(*fields)) << heading;
  }
  EXPECT_EQ(tables.size(), std::size(expected));
}

TEST(MapDocs, LimitsAreTheCodes) {
  std::ifstream in(std::string(VLP_SOURCE_DIR) + "/docs/live-map.md");
  std::stringstream page;
  page << in.rdbuf();
  std::string text = page.str();
  for (char& c : text) c = c == '\n' ? ' ' : c;
  const MapOptions options;
  EXPECT_NE(text.find("a history of the last " + std::to_string(options.history) + " fix events"), std::string::npos);
  EXPECT_NE(text.find("At most " + std::to_string(options.max_streams) + " event streams"), std::string::npos);
  EXPECT_NE(text.find("| `--http-bind ADDR` | `" + options.address + "` |"), std::string::npos);
}

TEST(MapEllipse, AxesAndAngleFromTheCovariance) {
  Ellipse e;
  ASSERT_TRUE(Ellipse95(4, 0, 1, &e));
  EXPECT_DOUBLE_EQ(e.major_mm, 2 * std::sqrt(kChi2));
  EXPECT_DOUBLE_EQ(e.minor_mm, std::sqrt(kChi2));
  EXPECT_DOUBLE_EQ(e.angle_deg, 0);
  ASSERT_TRUE(Ellipse95(1, 0, 4, &e));
  EXPECT_DOUBLE_EQ(e.angle_deg, 90);
  ASSERT_TRUE(Ellipse95(2, 1, 2, &e));  // eigenvalues 3 and 1, major axis along (1, 1)
  EXPECT_NEAR(e.major_mm, std::sqrt(3 * kChi2), 1e-12);
  EXPECT_NEAR(e.minor_mm, std::sqrt(kChi2), 1e-12);
  EXPECT_NEAR(e.angle_deg, 45, 1e-12);
  ASSERT_TRUE(Ellipse95(2, -1, 2, &e));
  EXPECT_NEAR(e.angle_deg, -45, 1e-12);
  ASSERT_TRUE(Ellipse95(1, 1, 1, &e));  // singular: a segment
  EXPECT_EQ(e.minor_mm, 0);
  EXPECT_FALSE(Ellipse95(1, 2, 1, &e));  // not positive semi-definite
  EXPECT_FALSE(Ellipse95(-1, 0, 1, &e));
  EXPECT_FALSE(Ellipse95(NAN, 0, 1, &e));
}

locate::WindowFix Located() {
  locate::WindowFix f{7, 0.07, {}, {5}};
  f.fix.ok = true;
  f.verdict = locate::Verdict::kExcluded;
  f.fix.pose = {123.45678, -0.00001, 100, 0.5, 0, 0};
  f.fix.emitters_used = 2;
  f.fix.residual_um = 1.5;
  f.fix.covariance(0, 0) = 4;
  f.fix.covariance(1, 1) = 1;
  f.fix.quality = 80;
  return f;
}

TEST(MapEvents, FixWithAndWithoutAPosition) {
  const live::CaptureStamp stamp;
  const std::string line = "unused\n";
  locate::WindowFix f = Located();
  rows::ImpactRow row;
  row.window = 7;
  row.emitter = 5;
  row.x_nm = 123456;
  row.snr_cb = 4012;
  row.flags = 16;
  const std::vector<rows::ImpactRow> window_rows{row};
  live::LiveStats stats;
  stats.fixes = 6;
  stats.no_fix = 1;
  stats.frames.missing_frames = 2;
  std::string event = FixEventData(3, live::LiveFix{f, stamp, line, &window_rows, &stats});
  EXPECT_NE(event.find("{\"n\":3,\"window\":7,\"t_s\":0.070000,\"ok\":true,\"status\":\"excluded:5\",\"detail\":\"\",\"quality\":80,"
                       "\"x_mm\":123.4568,\"y_mm\":0.0000,"), std::string::npos) << event;
  EXPECT_NE(event.find("\"ellipse95\":{\"major_mm\":4.89549,\"minor_mm\":2.44775,\"angle_deg\":0.000}"),
            std::string::npos) << event;
  EXPECT_NE(event.find("\"excluded\":[5]"), std::string::npos) << event;
  EXPECT_NE(event.find("\"counts\":{\"windows\":7,\"fixes\":6,\"no_fix\":1,\"missing_frames\":2,"), std::string::npos)
      << event;
  // The row as `vlp decode --format jsonl --counters` writes it.
  std::ostringstream jsonl;
  rows::ImpactRowWriter writer(jsonl, rows::Format::kJsonl, rows::kImpactColumns | rows::kLinkColumns);
  writer.Write(row);
  std::string row_json = jsonl.str();
  row_json.pop_back();
  EXPECT_NE(event.find("\"rows\":[" + row_json + "]"), std::string::npos) << event << "\n" << row_json;

  f.fix.ok = false;
  f.verdict = locate::Verdict::kNoFix;
  f.fix.error = "no valid emitter, \"really\"";
  f.detail = f.fix.error;
  f.off_psd.clear();
  event = FixEventData(4, live::LiveFix{f, stamp, line});
  EXPECT_NE(event.find("\"ok\":false,\"status\":\"no_fix\",\"detail\":\"no valid emitter, \\\"really\\\"\","),
            std::string::npos) << event;
  for (const char* field : {"x_mm", "y_mm", "z_mm", "yaw_deg", "sigma_x_mm", "cov_xx_mm2", "ellipse95", "residual_um",
                            "counts"})
    EXPECT_NE(event.find(std::string("\"") + field + "\":null"), std::string::npos) << field << ": " << event;
  EXPECT_NE(event.find("\"rows\":[]"), std::string::npos) << event;
}

TEST(MapEvents, SiteAndEnd) {
  calib::Calibration c;
  c.emitters = {{"2", {0, -1.5, 2950}}, {"a\"b", {600, 600, 2950.25}}};
  c.plane_z_mm = 100;
  EXPECT_EQ(SiteEventData(c),
            "{\"emitters\":[{\"id\":\"2\",\"x_mm\":0.0000,\"y_mm\":-1.5000,\"z_mm\":2950.0000},"
            "{\"id\":\"a\\\"b\",\"x_mm\":600.0000,\"y_mm\":600.0000,\"z_mm\":2950.2500}],\"plane_z_mm\":100.0000,"
            "\"flag_bits\":{\"clipped\":1,\"low_signal\":2,\"overrun\":4,\"invalid\":8,\"off_psd\":16,"
            "\"not_detected\":32,\"interference\":64}}");
  EXPECT_EQ(EndEventData(12), "{\"last_n\":12}");
  EXPECT_EQ(JsonString("a\\b\n"), "\"a\\\\b\\u000a\"");
}

TEST(MapServer, HttpEndpoint) {
  std::string address;
  int port = -1;
  ParseHttpEndpoint("8080", &address, &port);
  EXPECT_EQ(address, "127.0.0.1");
  EXPECT_EQ(port, 8080);
  ParseHttpEndpoint("0.0.0.0:0", &address, &port);
  EXPECT_EQ(address, "0.0.0.0");
  EXPECT_EQ(port, 0);
  ParseHttpEndpoint("[::1]:65535", &address, &port);
  EXPECT_EQ(address, "::1");
  EXPECT_EQ(port, 65535);
  for (const char* bad : {"", ":80", "80x", "-1", "65536", "::1:80", "host:", "1e3"})
    EXPECT_THROW(ParseHttpEndpoint(bad, &address, &port), Error) << bad;
}

// A raw HTTP/1.1 client: the request, then what the server sends until
// `until` appears or it closes. read: false connects and sends only.
int Connect(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  return fd;
}

std::string Get(int port, const std::string& path, const std::string& until, int* fd_out = nullptr) {
  const int fd = Connect(port);
  const std::string request = "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  EXPECT_EQ(write(fd, request.data(), request.size()), static_cast<ssize_t>(request.size()));
  if (fd_out != nullptr) {
    *fd_out = fd;
    return "";
  }
  std::string got;
  char buffer[4096];
  while (got.find(until) == std::string::npos) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n <= 0) break;
    got.append(buffer, static_cast<size_t>(n));
  }
  close(fd);
  return got;
}

TEST(MapServer, BoundedHistoryAndAStalledClient) {
  calib::Calibration c;
  c.emitters = {{"2", {0, 0, 2950}}};
  MapOptions options;
  options.history = 100;
  MapServer server(c, options);
  ASSERT_GT(server.port(), 0);
  int stalled = -1;
  Get(server.port(), "/events", "", &stalled);  // connects, never reads
  const live::CaptureStamp stamp;
  const std::string line = "x\n";
  const locate::WindowFix f = Located();
  // 30000 events of ~700 bytes: far more than the stalled socket holds; TakeFix must not wait for it.
  for (int i = 0; i < 30000; ++i) server.TakeFix(live::LiveFix{f, stamp, line});
  EXPECT_EQ(server.events(), 30000u);
  server.Finish();
  const std::string late = Get(server.port(), "/events", "event: end");
  EXPECT_NE(late.find("event: site\n"), std::string::npos) << late.substr(0, 300);
  EXPECT_EQ(late.find("id: 29900\n"), std::string::npos);
  EXPECT_NE(late.find("id: 29901\nevent: fix\ndata: {\"n\":29901,"), std::string::npos);
  EXPECT_NE(late.find("id: 30000\n"), std::string::npos);
  EXPECT_NE(late.find("event: end\ndata: {\"last_n\":30000}\n\n"), std::string::npos);
  EXPECT_GE(server.skipped_events(), 29900u);  // the late client's, at least
  const std::string missing = Get(server.port(), "/missing", "\r\n\r\n");
  EXPECT_EQ(missing.rfind("HTTP/1.1 404", 0), 0u) << missing;
  close(stalled);
  server.Stop();
}

}  // namespace
}  // namespace vlp::map
