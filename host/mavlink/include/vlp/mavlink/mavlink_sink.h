// `vlp live --mavlink URL`: every located window to an autopilot as ODOMETRY
// (#331) or VISION_POSITION_ESTIMATE (#102), HEARTBEAT at 1 Hz, TIMESYNC
// requests answered (docs/mavlink.md). MAVLink 2, unsigned, common dialect.
//
// The pipeline's thread only converts the fix and queues it; the sink's own
// thread owns the link: it sends the queue, the heartbeats and the TIMESYNC
// replies, and reads what comes back. A full queue (a link slower than the
// fixes) drops the message and counts it; a failed send is counted; neither
// blocks the pipeline. A window without a position sends nothing.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>

#include "vlp/live/fix_sink.h"
#include "vlp/mavlink/link.h"
#include "vlp/mavlink/link_url.h"
#include "vlp/mavlink/pose_message.h"

namespace vlp::mavlink {

enum class PositionMessage { kOdometry, kVisionPositionEstimate };
enum class LocalFrame { kLocalFrd, kLocalNed };  // ODOMETRY frame_id

struct SinkOptions {
  LinkUrl url;
  PositionMessage message = PositionMessage::kOdometry;
  LocalFrame frame = LocalFrame::kLocalFrd;
  uint8_t system_id = 1;
  frames::Axes pose_axes = frames::Axes::kEnu;  // of the poses vlp live hands over (--frames)
  // ODOMETRY / VISION_POSITION_ESTIMATE reset_counter: ResetCounterOf the
  // run's calibration and frames, so that a run with another site frame or
  // calibration tells the autopilot its positions jumped.
  uint8_t reset_counter = 0;
};

// Our component id (MAV_COMP_ID_VISUAL_INERTIAL_ODOMETRY) and HEARTBEAT type.
extern const uint8_t kComponentId;

struct SinkCounts {
  uint64_t positions_sent = 0;     // ODOMETRY or VISION_POSITION_ESTIMATE
  uint64_t no_fix_windows = 0;     // windows without a position: nothing sent
  uint64_t send_time_stamped = 0;  // sent with the send time (the window had no capture stamp)
  uint64_t heartbeats_sent = 0;
  uint64_t timesync_answered = 0;
  uint64_t failed_sends = 0;       // send errors or a link too slow (serial)
  uint64_t queue_dropped = 0;      // fixes dropped: the link did not keep up
  uint64_t before_peer = 0;        // udp: messages due before anyone sent to us (not sent)
  std::string first_failure;       // why the first failed send failed
};

class MavlinkSink : public live::FixSink {
 public:
  // Opens the link (throws vlp::Error("--mavlink", ...)), sends the first heartbeat.
  explicit MavlinkSink(const SinkOptions& options);
  ~MavlinkSink() override;
  MavlinkSink(const MavlinkSink&) = delete;
  MavlinkSink& operator=(const MavlinkSink&) = delete;

  void TakeFix(const live::LiveFix& fix) override;
  // Sends what is queued (a send that fails now drops the rest, counted: a stuck link is not
  // waited for), then stops the thread (heartbeats end). Idempotent.
  void Finish() override;

  SinkCounts counts() const;
  // One line: "vlp live: mavlink URL: N ODOMETRY sent, ...".
  void WriteSummary(std::ostream& out) const;

  static constexpr size_t kQueueCapacity = 64;

 private:
  void Run();
  void SendPending();
  void SendHeartbeat();
  size_t HandleInput();  // bytes read
  bool SendBytes(const uint8_t* data, size_t size);

  SinkOptions options_;
  std::unique_ptr<Link> link_;
  int wake_fd_ = -1;  // eventfd: a fix queued, or stop
  mutable std::mutex mutex_;
  std::deque<PoseMessage> queue_;
  bool stop_ = false;
  SinkCounts counts_;  // under mutex_
  std::thread thread_;
};

}  // namespace vlp::mavlink
