// `vlp board`'s logic against fake lines (no GPIO on CI machines), and the
// libgpiod implementation's error for a chip that does not exist.
#include "vlp/live/board_actions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <string>

#include "vlp/common/error.h"
#include "vlp/live/gpiod_lines.h"

namespace vlp::live {
namespace {

using std::chrono::milliseconds;
using std::chrono::nanoseconds;

class RecordingLine : public OutputLine {
 public:
  void Set(bool asserted) override { values.push_back(asserted); }
  std::vector<bool> values;
};

class ScriptedEdges : public RisingEdgeInput {
 public:
  explicit ScriptedEdges(std::deque<std::optional<nanoseconds>> script) : script_(std::move(script)) {}
  std::optional<nanoseconds> WaitRisingEdge(milliseconds) override {
    ++waits;
    if (script_.empty()) return std::nullopt;
    auto t = script_.front();
    script_.pop_front();
    return t;
  }
  int waits = 0;

 private:
  std::deque<std::optional<nanoseconds>> script_;
};

TEST(Board, ResetAssertsThenReleases) {
  RecordingLine line;
  PulseReset(line, milliseconds(0));
  EXPECT_EQ(line.values, (std::vector<bool>{true, false}));
}

TEST(Board, EpochPeriodFromTimestamps) {
  // 10 ms windows with +-2 us of jitter.
  const std::vector<nanoseconds> t = {nanoseconds(1000000000), nanoseconds(1010002000), nanoseconds(1020000000),
                                      nanoseconds(1029998000), nanoseconds(1040000000)};
  const EpochPeriod p = MeasurePeriod(t);
  EXPECT_EQ(p.intervals, 4u);
  EXPECT_NEAR(p.mean_s, 0.010, 1e-15);
  EXPECT_NEAR(p.min_s, 0.009998, 1e-15);
  EXPECT_NEAR(p.max_s, 0.010002, 1e-15);
  // intervals 10.002, 9.998, 9.998, 10.002 ms: deviations +-2 us, n-1 = 3
  EXPECT_NEAR(p.std_s, std::sqrt(4 * 4e-12 / 3), 1e-15);
  EXPECT_EQ(MeasurePeriod({nanoseconds(5)}).intervals, 0u);
}

TEST(Board, CollectStopsAtCountTimeoutOrStop) {
  ScriptedEdges three({nanoseconds(10), nanoseconds(20), nanoseconds(35), nanoseconds(50)});
  std::vector<size_t> seen;
  const auto a = CollectEpochs(three, 3, milliseconds(1000), nullptr, [&](size_t n, nanoseconds) { seen.push_back(n); });
  EXPECT_EQ(a.timestamps, (std::vector<nanoseconds>{nanoseconds(10), nanoseconds(20), nanoseconds(35)}));
  EXPECT_EQ(seen, (std::vector<size_t>{1, 2, 3}));
  EXPECT_FALSE(a.timed_out);

  // No edge: the timeout (counted in waits, the fake returns at once).
  ScriptedEdges none({});
  const auto b = CollectEpochs(none, 0, milliseconds(250), nullptr, nullptr);
  EXPECT_TRUE(b.timed_out);
  EXPECT_TRUE(b.timestamps.empty());
  EXPECT_EQ(none.waits, 3);  // 100 + 100 + 50 ms slices

  std::atomic<bool> stop{true};
  ScriptedEdges any({nanoseconds(1)});
  const auto c = CollectEpochs(any, 0, milliseconds(250), &stop, nullptr);
  EXPECT_TRUE(c.interrupted);
  EXPECT_EQ(any.waits, 0);
}

TEST(Gpiod, MissingChipIsOneLine) {
  try {
    OpenGpioOutput("vlp-no-such-chip", 3, false);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "vlp-no-such-chip: no such GPIO chip");
  }
  try {
    OpenGpioRisingEdges("/dev/gpiochip99", 0);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/dev/gpiochip99: no such GPIO chip");
  }
  // A file that is not a chip.
  try {
    OpenGpioRisingEdges("/dev/null", 0);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/dev/null: not a GPIO chip");
  }
}

}  // namespace
}  // namespace vlp::live
