// The live pipeline: frames as they arrive (CAN frames or UART bytes) ->
// the protocol decoder (include/vlp/protocol, decode::FrameTracker) -> per
// window the emitters' impact points -> locate::LocateWindows -> one
// `vlp locate` CSV line per window, flushed at once. Warnings (rejected
// frames, sequence gaps, overruns, dropped frames) go to `warn` as they
// happen; counts are in stats() and WriteSummary().
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "vlp/calib/calibration_file.h"
#include "vlp/live/capture_stamp.h"
#include "vlp/live/epoch_listener.h"
#include "vlp/live/fix_sink.h"
#include "vlp/decode/frame_tracker.h"
#include "vlp/frames/frames_file.h"
#include "vlp/locate/locate.h"
#include "vlp/protocol/can_mapping.h"
#include "vlp/protocol/uart_link.h"

namespace vlp::live {

struct LiveOptions {
  locate::LocateOptions locate;
  uint32_t can_base = protocol::kDefaultCanBase;
  // A serial port joined mid-stream usually starts inside a packet: if the
  // first UART packet does not decode it is dropped as cut (skipped_bytes),
  // not counted as a rejected frame; if it decodes, it is kept.
  bool joined_mid_stream = false;
  // Write at most this many windows (0: no limit); later ones are ignored.
  size_t max_windows = 0;
  // The epoch line (vlp live --sync-chip/--sync-line), drained before each
  // stamp; null: stamps from arrival times.
  EpochListener* epochs = nullptr;
  // Further outputs (MAVLink, the live map), each given every window written.
  std::vector<FixSink*> sinks;
  // --frames: every window's pose (CSV and sinks) is the body's in this
  // output frame (docs/frames.md; its axes: frames->output.axes, ENU or NED);
  // nullopt: the sensor's pose in the site frame (x, y horizontal, z up).
  std::optional<frames::FrameSetup> frames;
};

struct LiveStats {
  decode::DecodeStats frames;      // configs, windows, rejected (by reason), sequence gaps
  size_t malformed_input = 0;      // input that was not a frame (bad candump lines); also in frames.rejected
  size_t fixes = 0;                // windows located (status ok or excluded:ID, as `vlp locate` counts them)
  size_t no_fix = 0;               // windows written without a located fix (inconsistent or no_fix)
  // Each status of the fixes CSV (docs/fixes-csv.md): ok + excluded = fixes, inconsistent + no_fix_status = no_fix.
  size_t ok = 0, excluded = 0, inconsistent = 0, no_fix_status = 0;
  size_t bad_windows = 0;          // windows naming an emitter the stream config does not list, or one twice
  size_t repeated_windows = 0;     // window numbers already located (since the last sequence restart), skipped
  size_t overrun_windows = 0;      // windows with samples lost to ring overruns
  size_t clipped_windows = 0;      // windows with samples at a rail
  size_t flagged_rows = 0;         // emitter rows with flags != 0 (not used for the fix)
  uint32_t dropped_frames = 0;     // frames the firmware could not send (its counter, latest)
  size_t skipped_bytes = 0;        // bytes of a cut first packet (joined_mid_stream)
  uint64_t host_lost_frames = 0;   // frames the host dropped unread (socket receive queue full)
  uint64_t can_frames = 0;         // CAN frames received (with host_lost_frames: what the bus carried)
  std::string first_no_fix;        // "window N: why" of the first window not located (locate::WhyNotLocated)
};

class LivePipeline {
 public:
  LivePipeline(std::string source, const calib::Calibration& calibration, const LiveOptions& options,
               std::ostream& out, std::ostream& warn);

  void Header();
  // arrival_ns: when the input reached the host (CLOCK_REALTIME ns, 0: unknown), for the capture stamp.
  void TakeCanFrame(const protocol::CanFrame& frame, const std::string& where, int64_t arrival_ns = 0);
  void TakeBytes(const uint8_t* data, size_t n, int64_t arrival_ns = 0);
  void TakeMalformed(const std::string& where);
  // The source's count of frames lost unread (FrameSource::lost_frames); warns when it grows.
  void TakeLostFrames(uint64_t total, const std::string& where);
  // End of input, or a stop (where: "at stop"): a window or UART packet
  // still incomplete is a truncated frame, so that what was received is all
  // counted (written, rejected or lost).
  void Finish(const std::string& where = "end of input");
  // The run is over (any StopReason): every sink's Finish(), once.
  void FinishSinks();

  size_t windows_written() const { return stats_.fixes + stats_.no_fix; }
  bool done() const { return options_.max_windows > 0 && windows_written() >= options_.max_windows; }
  LiveStats stats() const;
  // One line: "vlp live: SOURCE: N windows (...), ...".
  void WriteSummary(std::ostream& out) const;

 private:
  void TakeDecoded(const protocol::DecodedFrame& frame, const std::string& where);
  void WriteFix(const protocol::StreamConfig& config, const protocol::WindowReport& window,
                const std::string& where);
  void CheckCounters(const protocol::WindowReport& window, const std::string& where);

  std::string source_;
  const calib::Calibration& calibration_;
  LiveOptions options_;
  std::ostream& out_;
  std::ostream& warn_;
  decode::FrameTracker tracker_;
  protocol::CanAssembler can_;
  protocol::UartDeframer uart_;
  size_t byte_offset_ = 0;
  int64_t arrival_ns_ = 0;  // of the input being decoded
  CaptureStamper stamper_;
  bool first_packet_ = true;
  LiveStats stats_;
  bool have_counters_ = false;
  std::set<std::string> notes_;
  // Windows written since the last sequence restart: a window's fix is given once.
  std::set<uint32_t> windows_seen_;
  size_t restarts_seen_ = 0;
};

}  // namespace vlp::live
