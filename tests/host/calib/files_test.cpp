#include <gtest/gtest.h>

#include <fstream>

#include "vlp/calib/obs_from_replay.h"
#include "vlp/calib/observations_file.h"
#include "vlp/calib/site_file.h"
#include "vlp/common/error.h"
#include "support/temp_path.h"

namespace vlp::calib {
namespace {

std::string Temp(const std::string& name) { return test_support::TempPath(name); }
void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

const char* kSite =
    "[psd]\nsize_x_mm = 9.0\nsize_y_mm = 9.0\n"
    "[lens]\nf_nominal_mm = 8.0\n"
    "[misalignment]\nbound_deg = 2.0\n"
    "[calibration]\nimpact_sigma_mm = 0.02\nrobust_loss = \"huber\"\n"
    "[[emitter]]\nid = 2\nx_mm = 0.0\ny_mm = 0.0\nz_mm = 2900.0\ntolerance_mm = 20.0\n";

TEST(SiteFile, ReadsAndDefaults) {
  Write(Temp("site.toml"), kSite);
  const Site s = ReadSite(Temp("site.toml"));
  ASSERT_EQ(s.emitters.size(), 1u);
  EXPECT_EQ(s.emitters[0].id, "2");
  EXPECT_DOUBLE_EQ(s.f_max_mm, 8.8);
  EXPECT_EQ(s.robust_loss, "huber");
}

TEST(SiteFile, UnknownAndMissingKeysNameFileAndKey) {
  const std::string path = Temp("bad_site.toml");
  Write(path, std::string(kSite) + "colour = 3\n");  // lands in the last [[emitter]]
  try {
    ReadSite(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": unknown key [emitter] colour");
  }
  Write(path, "[psd]\nsize_x_mm = 9.0\n");
  try {
    ReadSite(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": missing key [psd] size_y_mm");
  }
}

TEST(ObservationsFile, RoundTripsAndRejectsNan) {
  std::vector<CalibrationPosition> positions = {
      {"a", 1, 2, 100, -90, 5, 1, 2, {{"2", 0.5, -0.25}, {"4", -1.5, 2.0}}},
      {"b", 3, 4, 100, -90, 5, 1, 2, {{"2", 0.1, 0.2}}}};
  WriteObservations(Temp("obs.csv"), positions);
  const auto back = ReadObservations(Temp("obs.csv"));
  ASSERT_EQ(back.size(), 2u);
  ASSERT_EQ(back[0].impacts.size(), 2u);
  EXPECT_DOUBLE_EQ(back[0].impacts[1].y_mm, 2.0);
  Write(Temp("nan.csv"),
        "position,emitter,rx_x_mm,rx_y_mm,rx_z_mm,rx_yaw_deg,sigma_xy_mm,sigma_z_mm,sigma_yaw_deg,x_mm,y_mm\n"
        "a,2,1,2,100,-90,5,1,2,nan,0.1\n");
  EXPECT_THROW(ReadObservations(Temp("nan.csv")), Error);
}

TEST(ObsFromReplay, GroupsWindowsByTruePoseAndAveragesValidRows) {
  Write(Temp("truth.csv"),
        "window,t_s,emitter,true_x_mm,true_y_mm,incidence_deg,irradiance_deg,rx_x_mm,rx_y_mm,rx_z_mm,rx_yaw_deg,"
        "rx_roll_deg,rx_pitch_deg\n"
        "0,0,2,0,0,0,0,10,20,100,-90,0,0\n0,0,4,0,0,0,0,10,20,100,-90,0,0\n"
        "1,0.1,2,0,0,0,0,10,20,100,-90,0,0\n1,0.1,4,0,0,0,0,10,20,100,-90,0,0\n"
        "2,0.2,2,0,0,0,0,500,20,100,-90,0,0\n2,0.2,4,0,0,0,0,500,20,100,-90,0,0\n");
  Write(Temp("replay.csv"),
        "window,t_s,emitter,frequency_hz,x_mm,y_mm,amplitude,snr_db,flags\n"
        "0,0,2,5e4,1.0,2.0,1,60,0\n0,0,4,7e4,3.0,3.0,1,60,0\n"
        "1,0.1,2,5e4,2.0,4.0,1,60,0\n1,0.1,4,7e4,9.0,9.0,1,60,1\n"
        "2,0.2,2,5e4,0.5,0.5,1,60,0\n2,0.2,4,7e4,nan,nan,1,60,2\n");
  ObsFromReplayOptions options;
  options.sigma_xy_mm = 1.0;
  const auto positions = ObservationsFromReplay(Temp("replay.csv"), Temp("truth.csv"), options);
  ASSERT_EQ(positions.size(), 2u);
  EXPECT_DOUBLE_EQ(positions[0].x_mm, 10.0);
  ASSERT_EQ(positions[0].impacts.size(), 2u);
  EXPECT_DOUBLE_EQ(positions[0].impacts[0].x_mm, 1.5);  // emitter 2: mean of windows 0 and 1
  EXPECT_DOUBLE_EQ(positions[0].impacts[1].x_mm, 3.0);  // emitter 4: the flagged window is ignored
  ASSERT_EQ(positions[1].impacts.size(), 1u);
  EXPECT_DOUBLE_EQ(positions[1].sigma_xy_mm, 1.0);
}

}  // namespace
}  // namespace vlp::calib
