// frames.toml: a good file read, every bad value or missing key one line
// `FILE:LINE: [table] key: problem`, and docs/frames.md's key table against
// the reader.
#include "vlp/frames/frames_file.h"

#include <gtest/gtest.h>

#include <string>

#include "support/doc_key_table.h"
#include "vlp/common/error.h"
#include "vlp/common/toml_reader.h"
#include "vlp/geometry/angle_units.h"

namespace vlp::frames {
namespace {

constexpr double kDeg = geometry::kRadiansPerDegree;

const char* kGood = R"([output]
axes = "ned"
origin_site_mm = [1000, 2000.5, -3]
yaw_deg = 90

[mount]
lever_arm_mm = [120, 0, 45]
rotation_deg = [10, 2, -3]
)";

FrameSetup Read(const std::string& text) { return ReadFrames(TomlDocument::Parse(text, "frames.toml")); }

std::string ErrorOf(const std::string& text) {
  try {
    Read(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// kGood with `from` replaced by `to`.
std::string Bad(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(FramesFile, ReadsEveryKey) {
  const FrameSetup f = Read(std::string(kGood) + "\n[geodetic]\nlat_deg = 47.5\nlon_deg = -8.25\nalt_m = 408\n");
  EXPECT_EQ(f.output.axes, Axes::kNed);
  EXPECT_EQ(f.output.origin_site_mm[0], 1000);
  EXPECT_EQ(f.output.origin_site_mm[1], 2000.5);
  EXPECT_EQ(f.output.origin_site_mm[2], -3);
  EXPECT_DOUBLE_EQ(f.output.yaw_rad, 90 * kDeg);
  EXPECT_EQ(f.mount.lever_arm_mm[0], 120);
  EXPECT_EQ(f.mount.lever_arm_mm[2], 45);
  EXPECT_DOUBLE_EQ(f.mount.yaw_rad, 10 * kDeg);
  EXPECT_DOUBLE_EQ(f.mount.roll_rad, 2 * kDeg);
  EXPECT_DOUBLE_EQ(f.mount.pitch_rad, -3 * kDeg);
  ASSERT_TRUE(f.geodetic.has_value());
  EXPECT_EQ(f.geodetic->lat_deg, 47.5);
  EXPECT_EQ(f.geodetic->lon_deg, -8.25);
  EXPECT_EQ(f.geodetic->alt_m, 408);
  EXPECT_FALSE(Read(kGood).geodetic.has_value());
  EXPECT_EQ(Read(Bad("\"ned\"", "\"enu\"")).output.axes, Axes::kEnu);
  EXPECT_STREQ(AxesName(Axes::kNed), "ned");
  EXPECT_STREQ(AxesName(Axes::kEnu), "enu");
}

TEST(FramesFile, BadValuesAndMissingKeysAreOneLineErrors) {
  EXPECT_EQ(ErrorOf(Bad("\"ned\"", "\"up\"")), "frames.toml:2: [output] axes: 'up' is not one of enu, ned");
  EXPECT_EQ(ErrorOf(Bad("\"ned\"", "1")).rfind("frames.toml:2: [output] axes: ", 0), 0u);
  EXPECT_EQ(ErrorOf(Bad("[1000, 2000.5, -3]", "[1000, 2000.5]")).rfind("frames.toml:3: [output] origin_site_mm: ", 0), 0u);
  EXPECT_EQ(ErrorOf(Bad("yaw_deg = 90", "yaw_deg = 400")).rfind("frames.toml:4: [output] yaw_deg: ", 0), 0u);
  EXPECT_EQ(ErrorOf(Bad("yaw_deg = 90", "yaw_deg = nan")).rfind("frames.toml:4: [output] yaw_deg: ", 0), 0u);
  EXPECT_EQ(ErrorOf(Bad("yaw_deg = 90\n", "")).rfind("frames.toml:1: [output] yaw_deg: ", 0), 0u);
  EXPECT_EQ(ErrorOf(Bad("[10, 2, -3]", "[10, 2, 361]")),
            "frames.toml:8: [mount] rotation_deg: every angle must be within ±360 deg");
  EXPECT_EQ(ErrorOf(Bad("rotation_deg = [10, 2, -3]\n", "")).rfind("frames.toml:6: [mount] rotation_deg: ", 0), 0u);
  EXPECT_EQ(ErrorOf(Bad("lever_arm_mm", "lever_arm")).rfind("frames.toml:", 0), 0u);
  EXPECT_EQ(ErrorOf(Bad("[mount]", "[mounting]")).rfind("frames.toml:", 0), 0u);
  EXPECT_EQ(ErrorOf(std::string(kGood) + "[geodetic]\nlat_deg = 91\nlon_deg = 0\nalt_m = 0\n")
                .rfind("frames.toml:10: [geodetic] lat_deg: ", 0), 0u);
  EXPECT_EQ(ErrorOf(std::string(kGood) + "[geodetic]\nlat_deg = 45\n").rfind("frames.toml:9: [geodetic] lon_deg: ", 0),
            0u);
  EXPECT_EQ(ErrorOf(std::string(kGood) + "extra = 1\n").rfind("frames.toml:", 0), 0u);
  for (const std::string& e : {ErrorOf(Bad("\"ned\"", "\"up\"")), ErrorOf(Bad("lever_arm_mm", "lever_arm")),
                               ErrorOf(Bad("[mount]", "[mounting]")), ErrorOf("")}) {
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    EXPECT_NE(e, "(no error)");
  }
}

TEST(FramesFile, AMissingFileNamesIt) {
  try {
    ReadFrames("/nonexistent/frames.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/frames.toml"), std::string::npos) << e.what();
  }
}

TEST(FormatDocs, FramesTomlListsExactlyTheKeysTheReaderKnows) {
  const auto keys = test_support::ReadDocKeyTable(VLP_SOURCE_DIR "/docs/frames.md");
  const TomlDocument doc = TomlDocument::Parse(test_support::TomlFromDocKeys(keys), "frames.md examples");
  const FrameSetup f = ReadFrames(doc);
  EXPECT_TRUE(f.geodetic.has_value());
  EXPECT_EQ(doc.KeysAskedFor(), test_support::DocKeyNames(keys));
}

}  // namespace
}  // namespace vlp::frames
