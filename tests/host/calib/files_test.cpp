#include <gtest/gtest.h>

#include <fstream>

#include "vlp/calib/calibration_file.h"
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
    "[psd]\nlength_x_mm = 9.0\nlength_y_mm = 9.0\n"
    "[lens]\nf_nominal_mm = 8.0\n"
    "[misalignment]\nbound_deg = 2.0\n"
    "[calibration]\nimpact_sigma_mm = 0.02\nrobust_loss = \"huber\"\n"
    "[[emitter]]\nid = 2\nx_mm = 0.0\ny_mm = 0.0\nz_mm = 2900.0\ntolerance_mm = 20.0\n";

const char* kCalibWithoutPsd =
    "[receiver]\nf_mm = 8.0\ncx_mm = 0.0\ncy_mm = 0.0\nk1_per_mm2 = 0.0\nalpha_deg = 0.0\nbeta_deg = 0.0\n"
    "gamma_deg = 0.0\nplane_z_mm = 100.0\n";
const char* kCalibEmitter = "[[emitter]]\nid = 2\nx_mm = 0.0\ny_mm = 0.0\nz_mm = 2900.0\n";

TEST(CalibrationFile, PsdLengthRoundTripsAndAnOldFileStillReads) {
  const std::string path = Temp("psd_calib.toml");
  Write(path, std::string(kCalibWithoutPsd) + kCalibEmitter);  // written before the keys existed
  Calibration c = ReadCalibration(path);
  EXPECT_FALSE(c.HasPsdLength());
  WriteCalibration(path, c);  // and written back without them
  EXPECT_FALSE(ReadCalibration(path).HasPsdLength());
  c.psd_length_x_mm = 9.0;
  c.psd_length_y_mm = 4.5;
  WriteCalibration(path, c);
  const Calibration back = ReadCalibration(path);
  EXPECT_EQ(back.psd_length_x_mm, 9.0);
  EXPECT_EQ(back.psd_length_y_mm, 4.5);
}

TEST(CalibrationFile, WallsAndBeamAnglesRoundTrip) {
  const std::string path = Temp("walls_calib.toml");
  Write(path, std::string(kCalibWithoutPsd) + kCalibEmitter);
  Calibration c = ReadCalibration(path);
  EXPECT_TRUE(c.walls.empty());
  EXPECT_EQ(c.emitters.at(0).half_power_angle_deg, 60.0);  // the default
  c.emitters[0].half_power_angle_deg = 22.5;
  optics::WallPanel w;
  w.corner_mm = {350, -650, 2300};
  w.reflectance = 0.4;
  w.reflectance_sigma = 0.15;
  w.patches_u = 10;
  c.walls = {w, w};
  c.walls[1].corner_mm[0] = -350;
  WriteCalibration(path, c);
  const Calibration back = ReadCalibration(path);
  EXPECT_EQ(back.emitters.at(0).half_power_angle_deg, 22.5);
  ASSERT_EQ(back.walls.size(), 2u);
  EXPECT_EQ(back.walls[0].corner_mm, w.corner_mm);
  EXPECT_EQ(back.walls[1].corner_mm[0], -350.0);
  EXPECT_EQ(back.walls[0].reflectance_sigma, 0.15);
  EXPECT_EQ(back.walls[0].patches_u, 10);
}

TEST(CalibrationFile, PsdLengthIsBothOrNeitherAndPositive) {
  const std::string path = Temp("psd_bad_calib.toml");
  const auto error_of = [&](const std::string& keys) -> std::string {
    Write(path, std::string(kCalibWithoutPsd) + keys + kCalibEmitter);
    try {
      ReadCalibration(path);
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error_of("psd_length_x_mm = 9.0\n").find(":10: [receiver] psd_length_x_mm: psd_length_x_mm and "
                                                     "psd_length_y_mm go together"),
            std::string::npos)
      << error_of("psd_length_x_mm = 9.0\n");
  EXPECT_NE(error_of("psd_length_x_mm = 9.0\npsd_length_y_mm = -1.0\n").find("psd_length_y_mm: must be > 0"),
            std::string::npos);
  EXPECT_EQ(error_of("psd_length_x_mm = 9.0\npsd_length_y_mm = 9.0\n"), "no error");
}

TEST(CalibrationFile, CovarianceRoundTripsAndBadTablesAreRefused) {
  const std::string path = Temp("covariance_calib.toml");
  Write(path, std::string(kCalibWithoutPsd) + kCalibEmitter);
  Calibration c = ReadCalibration(path);
  EXPECT_TRUE(c.covariance_parameters.empty());  // no table: the calibration is taken as exact
  c.covariance_parameters = {"f_mm", "emitter.2.x_mm", "emitters.z_mm"};
  c.covariance = {4e-4, 1e-3, 0, 1e-3, 25.0, -0.5, 0, -0.5, 64.0};
  WriteCalibration(path, c);
  const Calibration back = ReadCalibration(path);
  EXPECT_EQ(back.covariance_parameters, c.covariance_parameters);
  EXPECT_EQ(back.covariance, c.covariance);  // 17 digits: the same doubles

  const auto error_of = [&](const std::string& table) -> std::string {
    Write(path, std::string(kCalibWithoutPsd) + kCalibEmitter + table);
    try {
      ReadCalibration(path);
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string head = "[covariance]\nparameters = [\"f_mm\", \"emitter.2.y_mm\"]\n";
  EXPECT_EQ(error_of(head + "matrix = [[1.0, 0.1], [0.1, 2.0]]\n"), "no error");
  EXPECT_NE(error_of(head + "matrix = [[1.0, 0.1], [0.2, 2.0]]\n").find("[covariance] matrix: not symmetric"),
            std::string::npos);
  EXPECT_NE(error_of(head + "matrix = [[1.0, 0.1]]\n").find("matrix: 1 rows for 2 parameters"), std::string::npos);
  EXPECT_NE(error_of(head + "matrix = [[-1.0, 0.1], [0.1, 2.0]]\n").find("diagonal entry 1 is negative"),
            std::string::npos);
  EXPECT_NE(error_of("[covariance]\nparameters = [\"emitter.9.x_mm\"]\nmatrix = [[1.0]]\n")
                .find("'emitter.9.x_mm' is not a calibrated parameter of this file"),
            std::string::npos);
  EXPECT_NE(error_of("[covariance]\nparameters = [\"f_mm\", \"f_mm\"]\nmatrix = [[1.0, 0.0], [0.0, 1.0]]\n")
                .find("'f_mm' appears twice"),
            std::string::npos);
}

TEST(SiteFile, ReadsAndDefaults) {
  Write(Temp("site.toml"), kSite);
  const Site s = ReadSite(Temp("site.toml"));
  ASSERT_EQ(s.emitters.size(), 1u);
  EXPECT_EQ(s.emitters[0].id, "2");
  EXPECT_DOUBLE_EQ(s.f_max_mm, 8.8);
  EXPECT_EQ(s.robust_loss, "huber");
  EXPECT_EQ(s.emitters[0].half_power_angle_deg, 60.0);
  EXPECT_TRUE(s.walls.empty());
}

TEST(SiteFile, UnknownAndMissingKeysNameFileAndKey) {
  const std::string path = Temp("bad_site.toml");
  Write(path, std::string(kSite) + "colour = 3\n");  // lands in the last [[emitter]]
  try {
    ReadSite(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ":17: [emitter #1] colour: unknown key");
  }
  Write(path, "[psd]\nlength_x_mm = 9.0\n");
  try {
    ReadSite(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ":1: [psd] length_y_mm: missing");
  }
}

TEST(SiteFile, TheOldPsdKeyNamesStillRead) {
  std::string old = kSite;
  old.replace(old.find("length_x_mm"), 11, "size_x_mm");
  old.replace(old.find("length_y_mm"), 11, "size_y_mm");
  Write(Temp("old_site.toml"), old);
  testing::internal::CaptureStderr();
  const Site s = ReadSite(Temp("old_site.toml"));
  const std::string warning = testing::internal::GetCapturedStderr();
  EXPECT_EQ(s.psd_size_x_mm, 9.0);
  EXPECT_EQ(s.psd_size_y_mm, 9.0);
  EXPECT_NE(warning.find("size_x_mm: renamed length_x_mm"), std::string::npos) << warning;
}

TEST(SiteFile, AFloatWhereAnIntegerBelongsIsRefused) {
  Write(Temp("float_site.toml"), std::string(kSite).replace(std::string(kSite).find("[calibration]\n"), 14,
                                                             "[calibration]\nstarts = 1e300\n"));
  try {
    ReadSite(Temp("float_site.toml"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("[calibration] starts: must be an integer, not a float"), std::string::npos)
        << e.what();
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
        "0,0,2,50000,1.0,2.0,1,60,0\n0,0,4,70000,3.0,3.0,1,60,0\n"
        "1,0.1,2,50000,2.0,4.0,1,60,0\n1,0.1,4,70000,9.0,9.0,1,60,1\n"
        "2,0.2,2,50000,0.5,0.5,1,60,0\n2,0.2,4,70000,0,0,1,60,10\n");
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
