#include "vlp/optics/wall_panel_toml.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "vlp/common/error.h"

namespace vlp::optics {
namespace {

WallPanel Read(const std::string& text, WallKeys keys) {
  const TomlDocument doc = TomlDocument::Parse("[[wall]]\n" + text, "site.toml");
  return ReadWallPanel(doc.Root().TableArray("wall").at(0), keys);
}

std::string ErrorOf(const std::string& text, WallKeys keys) {
  try {
    Read(text, keys);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kPanel = "corner_mm = [350.0, -650.0, 2300.0]\nedge_u_mm = [400.0, 0.0, 0.0]\nedge_v_mm = [0.0, 0.0, 650.0]\n";

TEST(WallPanelToml, WritesWhatItReads) {
  WallPanel w;
  w.corner_mm = {350.25, -650, 2300};
  w.edge_u_mm = {400, 1e-3, 0};
  w.edge_v_mm = {0, 0.1, 650};
  w.reflectance = 0.35;
  w.reflectance_sigma = 0.125;
  w.patches_u = 7;
  w.patches_v = 11;
  std::ostringstream out;
  WriteWallPanel(out, w, WallKeys::kAsKnown);
  const WallPanel r = Read(out.str(), WallKeys::kAsKnown);
  EXPECT_EQ(r.corner_mm, w.corner_mm);
  EXPECT_EQ(r.edge_u_mm, w.edge_u_mm);
  EXPECT_EQ(r.edge_v_mm, w.edge_v_mm);
  EXPECT_EQ(r.reflectance, w.reflectance);
  EXPECT_EQ(r.reflectance_sigma, w.reflectance_sigma);
  EXPECT_EQ(r.patches_u, 7);
  EXPECT_EQ(r.patches_v, 11);
  std::ostringstream truth;
  WriteWallPanel(truth, w, WallKeys::kTruth);
  EXPECT_EQ(truth.str().find("reflectance_sigma"), std::string::npos);
  EXPECT_EQ(Read(truth.str(), WallKeys::kTruth).reflectance_sigma, 0.0);
}

TEST(WallPanelToml, BadPanelsAreOneLineErrorsNamingTheKey) {
  EXPECT_EQ(Read(kPanel, WallKeys::kTruth).reflectance, 0.5);  // the default
  const std::string flat = "corner_mm = [0, 0, 0]\nedge_u_mm = [1, 0, 0]\nedge_v_mm = [2, 0, 0]\n";
  EXPECT_NE(ErrorOf(flat, WallKeys::kTruth).find("edge_v_mm"), std::string::npos);
  EXPECT_NE(ErrorOf(flat, WallKeys::kTruth).find("no area"), std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kPanel) + "reflectance = 1.5\n", WallKeys::kTruth).find("reflectance"), std::string::npos);
  // The truth has no uncertainty: the simulator refuses the key.
  EXPECT_NE(ErrorOf(std::string(kPanel) + "reflectance_sigma = 0.1\n", WallKeys::kTruth).find("reflectance_sigma"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kPanel) + "reflectance_sigma = -0.1\n", WallKeys::kAsKnown).find("reflectance_sigma"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kPanel) + "patches_u = 0\n", WallKeys::kAsKnown).find("patches_u"), std::string::npos);
  EXPECT_NE(ErrorOf("corner_mm = [0, 0]\nedge_u_mm = [1, 0, 0]\nedge_v_mm = [0, 0, 1]\n", WallKeys::kAsKnown).find("corner_mm"),
            std::string::npos);
  const std::string error = ErrorOf(flat, WallKeys::kTruth);
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_NE(error.find("site.toml"), std::string::npos) << error;
}

}  // namespace
}  // namespace vlp::optics
