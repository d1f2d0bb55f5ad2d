#include <gtest/gtest.h>

#include "vlp/common/data_dir.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "proximity_error.h"
#include "reproduction.h"
#include "vlp/common/error.h"
#include "support/temp_path.h"

namespace vlp::reproduce::optical_boundaries {
namespace {

constexpr double kRoom = 5000;

// Algorithm 1 done the slow way: every radius, every point, every LED.
std::vector<double> DirectCurve(const std::vector<Led>& leds, int points, double step, double max_radius,
                                uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, kRoom);
  std::vector<std::pair<double, double>> p;
  for (int i = 0; i < points; ++i) {
    const double x = u(rng), y = u(rng);
    p.push_back({x, y});
  }
  std::vector<double> out;
  for (double br = step; br <= max_radius + 1e-9; br += step) {
    double total = 0;
    for (const auto& [x, y] : p) {
      double sx = 0, sy = 0;
      int k = 0;
      for (const Led& l : leds) {
        if (std::hypot(l.x_mm - x, l.y_mm - y) <= br) {
          sx += l.x_mm;
          sy += l.y_mm;
          ++k;
        }
      }
      const double ex = k ? sx / k : kRoom / 2, ey = k ? sy / k : kRoom / 2;
      total += std::hypot(ex - x, ey - y);
    }
    out.push_back(total / points);
  }
  return out;
}

TEST(ProximityError, DifferenceArrayEqualsTheDirectAlgorithm) {
  for (const auto& [nx, ny] : {std::pair{2, 1}, {4, 2}, {3, 5}}) {
    const auto leds = GridLayout(nx, ny, kRoom, kRoom);
    const ErrorCurve c = ProximityError(leds, kRoom, kRoom, 300, 125, 5000, 9);
    const std::vector<double> direct = DirectCurve(leds, 300, 125, 5000, 9);
    ASSERT_EQ(c.mean_error_mm.size(), direct.size());
    for (size_t b = 0; b < direct.size(); ++b) EXPECT_NEAR(c.mean_error_mm[b], direct[b], 1e-9) << nx << "x" << ny << " " << b;
  }
}

TEST(ProximityError, OneLedIsTheMeanDistanceFromTheCentre) {
  const ErrorCurve c = ProximityError(GridLayout(1, 1, kRoom, kRoom), kRoom, kRoom, 40000, 100, 5000, 4);
  const double closed_form = kRoom * (std::sqrt(2.0) + std::log(1 + std::sqrt(2.0))) / 6;  // 1913.0 mm
  EXPECT_NEAR(c.min_error_mm, closed_form, 0.01 * closed_form);
  // Covered or not, the estimate is the centre: the curve is flat.
  EXPECT_NEAR(c.mean_error_mm.front(), c.mean_error_mm.back(), 1e-9);
}

TEST(ProximityError, MoreLedsAndAnOptimalRadiusAsInFigureSeven) {
  const ErrorCurve two = ProximityError(GridLayout(2, 1, kRoom, kRoom), kRoom, kRoom, 20000, 10, 5000, 5);
  const ErrorCurve eight = ProximityError(GridLayout(4, 2, kRoom, kRoom), kRoom, kRoom, 20000, 10, 5000, 5);
  EXPECT_NEAR(two.min_error_mm, 1460.5, 0.02 * 1460.5);   // the paper's Section 5.2
  EXPECT_NEAR(eight.min_error_mm, 626.44, 0.02 * 626.44);
  // Too small a radius leaves points uncovered, too large one overlaps everything.
  EXPECT_GT(eight.mean_error_mm.front(), eight.min_error_mm * 1.5);
  EXPECT_GT(eight.mean_error_mm.back(), eight.min_error_mm * 1.5);
  EXPECT_GT(eight.best_radius_mm, 500);
  EXPECT_LT(eight.best_radius_mm, 3000);
}

TEST(Seed002, SmokeRunWritesTheTablesAndComparesWithThePaper) {
  ReproductionOptions o;
  o.out_dir = test_support::TempPath("seed002");
  o.reference_dir = vlp::DataPath("reference");
  o.points = 3000;
  o.radius_step_mm = 25;
  RunReproduction(o);
  std::ifstream headline(o.out_dir + "/seed002_headline.csv");
  std::stringstream text;
  text << headline.rdbuf();
  EXPECT_NE(text.str().find("receiver_noise_variance,1.04e-12,1.04095e-12,1.0009,reproduced (Table 4 with eqs. 6-10)\n"), std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("mlem_min_error_8_leds,626.44,"), std::string::npos);
  EXPECT_NE(text.str().find("apt_tilt4_ta_4bit,0.52,nan,nan,not reproduced"), std::string::npos);
  std::ifstream mlem(o.out_dir + "/seed002_section52_mlem.csv");
  std::string line;
  int rows = -1;
  while (std::getline(mlem, line)) ++rows;
  EXPECT_EQ(rows, 9);
  EXPECT_TRUE(std::ifstream(o.out_dir + "/summary.md").good());
  o.reference_dir = "/nonexistent";
  EXPECT_THROW(RunReproduction(o), vlp::Error);
}

}  // namespace
}  // namespace vlp::reproduce::optical_boundaries
