// `vlp live` with an output frame (LiveOptions::frames): every CSV line and
// every sink gets the body pose in the output frame, the same transform
// `vlp locate --frames` applies.
#include <gtest/gtest.h>

#include <sstream>

#include "live_test_data.h"
#include "vlp/frames/output_frame.h"
#include "vlp/live/live_pipeline.h"
#include "vlp/live/live_run.h"
#include "vlp/live/uart_file_source.h"
#include "vlp/locate/locate_flags.h"

namespace vlp::live {
namespace {

class Recorder : public FixSink {
 public:
  void TakeFix(const LiveFix& f) override {
    fixes.push_back(f.fix);
    lines += f.csv_line;
  }
  std::vector<locate::WindowFix> fixes;
  std::string lines;
};

struct Outputs {
  std::string out;
  Recorder sink;
};

void RunOnce(const std::string& path, const calib::Calibration& site, LiveOptions options, Outputs* r) {
  options.sinks = {&r->sink};
  UartFileSource source(path);
  std::ostringstream out, warn;
  LivePipeline pipeline(source.name(), site, options, out, warn);
  pipeline.Header();
  RunLive(source, pipeline, RunLimits{});
  r->out = out.str();
}

TEST(LiveFrames, LinesAndSinksCarryTheBodyPoseInTheOutputFrame) {
  const calib::Calibration site = test_support::Site(3);
  const std::string path = test_support::WriteTemp(
      "frames_live.bin", test_support::UartStream(test_support::Config(3), test_support::Windows(site, 5)));
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  options.locate.level = true;
  Outputs plain, moved;
  RunOnce(path, site, options, &plain);

  frames::FrameSetup setup;
  setup.output.axes = frames::Axes::kNed;
  setup.output.origin_site_mm[0] = 500;
  setup.output.yaw_rad = 0.7;
  setup.mount.lever_arm_mm[0] = 120;
  setup.mount.lever_arm_mm[2] = -35;
  setup.mount.yaw_rad = 0.2;
  options.frames = setup;
  RunOnce(path, site, options, &moved);

  ASSERT_EQ(plain.sink.fixes.size(), 5u);
  ASSERT_EQ(moved.sink.fixes.size(), 5u);
  std::string header = plain.out.substr(0, plain.out.find('\n') + 1);
  EXPECT_EQ(moved.out.substr(0, moved.out.find('\n') + 1), header);
  for (size_t i = 0; i < 5; ++i) {
    const locate::Fix& a = plain.sink.fixes[i].fix;
    const locate::Fix& b = moved.sink.fixes[i].fix;
    ASSERT_TRUE(a.ok && b.ok) << i;
    frames::PoseWithCovariance want;
    std::string why;
    ASSERT_TRUE(frames::ToOutputFrame(setup, a.pose, a.covariance, &want, &why)) << why;
    EXPECT_EQ(b.pose.x_mm, want.pose.x_mm);
    EXPECT_EQ(b.pose.y_mm, want.pose.y_mm);
    EXPECT_EQ(b.pose.z_mm, want.pose.z_mm);
    EXPECT_EQ(b.pose.yaw_rad, want.pose.yaw_rad);
    EXPECT_EQ(b.covariance, want.covariance);
    EXPECT_NE(b.pose.x_mm, a.pose.x_mm);
    // The CSV line is the transformed fix's (capture stamp aside).
    const std::string line = locate::FixCsvLine(moved.sink.fixes[i]);
    EXPECT_NE(moved.out.find(line.substr(0, line.size() - 1)), std::string::npos) << line;
  }
  EXPECT_EQ(moved.out.substr(header.size()), moved.sink.lines);
}

}  // namespace
}  // namespace vlp::live
