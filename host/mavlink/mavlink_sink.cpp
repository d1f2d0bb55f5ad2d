#include "vlp/mavlink/mavlink_sink.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "mavlink/common/mavlink.h"  // generated (host/mavlink/CMakeLists.txt)
#include "vlp/common/error.h"

namespace vlp::mavlink {

const uint8_t kComponentId = MAV_COMP_ID_VISUAL_INERTIAL_ODOMETRY;

namespace {

// Only the sink's thread packs and parses, on this channel of the generated helpers.
constexpr uint8_t kChannel = MAVLINK_COMM_0;
// A serial port that takes longer than this for one message is too slow: counted, not waited for.
constexpr int kSerialSendTimeoutMs = 100;

int64_t RealtimeNs() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return int64_t{t.tv_sec} * 1000000000 + t.tv_nsec;
}

}  // namespace

MavlinkSink::MavlinkSink(const SinkOptions& options) : options_(options), link_(OpenLink(options.url)) {
  wake_fd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) throw Error("--mavlink", std::string("eventfd: ") + std::strerror(errno));
  thread_ = std::thread([this] { Run(); });
}

MavlinkSink::~MavlinkSink() {
  Finish();
  close(wake_fd_);
}

void MavlinkSink::TakeFix(const live::LiveFix& fix) {
  PoseMessage m;
  const bool located = MakePoseMessage(fix, RealtimeNs(), &m, options_.pose_axes);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!located) {
      ++counts_.no_fix_windows;
      return;
    }
    if (stop_) return;
    if (queue_.size() >= kQueueCapacity) {
      ++counts_.queue_dropped;
      return;
    }
    queue_.push_back(m);
  }
  const uint64_t one = 1;
  (void)!write(wake_fd_, &one, sizeof(one));
}

void MavlinkSink::Finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  const uint64_t one = 1;
  (void)!write(wake_fd_, &one, sizeof(one));
  if (thread_.joinable()) thread_.join();
}

SinkCounts MavlinkSink::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

void MavlinkSink::WriteSummary(std::ostream& out) const {
  const SinkCounts c = counts();
  const char* name = options_.message == PositionMessage::kOdometry ? "ODOMETRY" : "VISION_POSITION_ESTIMATE";
  out << "vlp live: mavlink " << options_.url.text << ": " << c.positions_sent << " " << name << " sent ("
      << c.no_fix_windows << " windows without a fix not sent";
  if (c.send_time_stamped > 0) out << ", " << c.send_time_stamped << " stamped with the send time (no capture time)";
  out << "), " << c.heartbeats_sent << " HEARTBEAT, " << c.timesync_answered << " TIMESYNC answered; "
      << c.failed_sends << " failed sends";
  if (!c.first_failure.empty()) out << " (first: " << c.first_failure << ")";
  out << ", " << c.queue_dropped << " fixes dropped (link too slow)";
  if (options_.url.kind == LinkUrl::Kind::kUdp) out << ", " << c.before_peer << " messages before any peer sent to us";
  out << '\n';
}

bool MavlinkSink::SendBytes(const uint8_t* data, size_t size) {
  std::string why;
  const bool waiting = link_->waiting_for_peer();
  if (link_->Send(data, size, kSerialSendTimeoutMs, &why)) return true;
  std::lock_guard<std::mutex> lock(mutex_);
  if (waiting) {
    ++counts_.before_peer;
  } else {
    ++counts_.failed_sends;
    if (counts_.first_failure.empty()) counts_.first_failure = why;
  }
  return false;
}

void MavlinkSink::SendHeartbeat() {
  mavlink_message_t msg;
  mavlink_msg_heartbeat_pack_chan(options_.system_id, kComponentId, kChannel, &msg, MAV_TYPE_ONBOARD_CONTROLLER,
                                  MAV_AUTOPILOT_INVALID, 0, 0, MAV_STATE_ACTIVE);
  uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
  if (SendBytes(buffer, mavlink_msg_to_send_buffer(buffer, &msg))) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counts_.heartbeats_sent;
  }
}

void MavlinkSink::SendPending() {
  for (;;) {
    PoseMessage m;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (queue_.empty()) return;
      m = queue_.front();
      queue_.pop_front();
    }
    mavlink_message_t msg;
    if (options_.message == PositionMessage::kOdometry) {
      // No velocity: NaN, its covariance unknown (NaN first element).
      const float nan = std::numeric_limits<float>::quiet_NaN();
      float velocity_covariance[21];
      for (float& v : velocity_covariance) v = nan;
      const uint8_t frame = options_.frame == LocalFrame::kLocalNed ? MAV_FRAME_LOCAL_NED : MAV_FRAME_LOCAL_FRD;
      mavlink_msg_odometry_pack_chan(options_.system_id, kComponentId, kChannel, &msg, m.time_usec, frame,
                                     MAV_FRAME_BODY_FRD, m.x, m.y, m.z, m.q.data(), nan, nan, nan, nan, nan, nan,
                                     m.covariance.data(), velocity_covariance, options_.reset_counter,
                                     MAV_ESTIMATOR_TYPE_VISION, m.quality);
    } else {
      mavlink_msg_vision_position_estimate_pack_chan(options_.system_id, kComponentId, kChannel, &msg, m.time_usec,
                                                     m.x, m.y, m.z, m.roll, m.pitch, m.yaw, m.covariance.data(),
                                                     options_.reset_counter);
    }
    uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
    const bool sent = SendBytes(buffer, mavlink_msg_to_send_buffer(buffer, &msg));
    std::lock_guard<std::mutex> lock(mutex_);
    if (sent) {
      ++counts_.positions_sent;
      if (!m.capture_time) ++counts_.send_time_stamped;
    } else if (stop_ && !link_->waiting_for_peer()) {
      // The run is over and the link is stuck: the rest is dropped, not waited for.
      counts_.queue_dropped += queue_.size();
      queue_.clear();
      return;
    }
  }
}

// TIMESYNC with tc1 == 0 is a request: tc1 = our CLOCK_REALTIME ns, ts1 echoed.
size_t MavlinkSink::HandleInput() {
  uint8_t bytes[2048];
  const size_t n = link_->Receive(bytes, sizeof(bytes));
  for (size_t i = 0; i < n; ++i) {
    mavlink_message_t in;
    mavlink_status_t status;
    if (mavlink_parse_char(kChannel, bytes[i], &in, &status) != MAVLINK_FRAMING_OK) continue;
    if (in.msgid != MAVLINK_MSG_ID_TIMESYNC) continue;
    mavlink_timesync_t request;
    mavlink_msg_timesync_decode(&in, &request);
    if (request.tc1 != 0) continue;  // a response (to someone else's request)
    mavlink_message_t reply;
    mavlink_msg_timesync_pack_chan(options_.system_id, kComponentId, kChannel, &reply, RealtimeNs(), request.ts1);
    uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
    if (SendBytes(buffer, mavlink_msg_to_send_buffer(buffer, &reply))) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++counts_.timesync_answered;
    }
  }
  return n;
}

void MavlinkSink::Run() {
  using Clock = std::chrono::steady_clock;
  Clock::time_point next_heartbeat = Clock::now();
  bool link_open = true;  // false once the serial port hung up (nothing more to read)
  for (;;) {
    const Clock::time_point now = Clock::now();
    if (now >= next_heartbeat) {
      SendHeartbeat();
      next_heartbeat += std::chrono::seconds(1);
      if (next_heartbeat <= now) next_heartbeat = now + std::chrono::seconds(1);  // fell behind: no burst
    }
    SendPending();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stop_ && queue_.empty()) return;
    }
    pollfd p[2] = {{wake_fd_, POLLIN, 0}, {link_open ? link_->fd() : -1, POLLIN, 0}};
    const auto wait = std::chrono::ceil<std::chrono::milliseconds>(next_heartbeat - Clock::now()).count();
    if (poll(p, 2, static_cast<int>(std::max<decltype(wait)>(wait, 0))) <= 0) continue;
    if (p[0].revents & POLLIN) {
      uint64_t ignored;
      (void)!read(wake_fd_, &ignored, sizeof(ignored));
    }
    if (p[1].revents != 0 && HandleInput() == 0 && (p[1].revents & (POLLHUP | POLLNVAL))) link_open = false;
  }
}

}  // namespace vlp::mavlink
