#include "vlp/live/live_pipeline.h"

#include <vector>

#include "vlp/common/error.h"
#include "vlp/decode/window_rows.h"
#include "vlp/locate/impacts_file.h"
#include "vlp/locate/locate_file.h"
#include "vlp/locate/locate_flags.h"
#include "vlp/rows/impact_row.h"

namespace vlp::live {

LivePipeline::LivePipeline(std::string source, const calib::Calibration& calibration,
                           const LiveOptions& options, std::ostream& out, std::ostream& warn)
    : source_(std::move(source)),
      calibration_(calibration),
      options_(options),
      out_(out),
      warn_(warn),
      tracker_("vlp live", source_, warn),
      can_(options.can_base) {}

// `vlp locate`'s columns, then the capture stamp (capture_stamp.h).
void LivePipeline::Header() {
  std::string header = locate::FixesCsvHeader();
  header.insert(header.size() - 1, kCaptureStampColumns);
  out_ << header << std::flush;
}

void LivePipeline::TakeCanFrame(const protocol::CanFrame& frame, const std::string& where, int64_t arrival_ns) {
  arrival_ns_ = arrival_ns;
  ++stats_.can_frames;
  can_.Feed(frame, [&](const protocol::DecodedFrame& d) { TakeDecoded(d, where); });
}

void LivePipeline::TakeBytes(const uint8_t* data, size_t n, int64_t arrival_ns) {
  arrival_ns_ = arrival_ns;
  for (size_t i = 0; i < n; ++i, ++byte_offset_) {
    uart_.Feed(&data[i], 1, [&](const protocol::DecodedFrame& d) {
      const bool first = first_packet_;
      first_packet_ = false;
      if (first && options_.joined_mid_stream && d.status != protocol::DecodeStatus::kOk) {
        stats_.skipped_bytes = byte_offset_;
        return;
      }
      TakeDecoded(d, "frame ending at byte " + std::to_string(byte_offset_));
    });
  }
}

void LivePipeline::TakeMalformed(const std::string& where) {
  ++stats_.malformed_input;
  warn_ << "vlp live: " << source_ << ": " << where << ": not a CAN frame\n";
}

void LivePipeline::TakeLostFrames(uint64_t total, const std::string& where) {
  if (total <= stats_.host_lost_frames) return;
  warn_ << "vlp live: " << source_ << ": " << where << ": " << total - stats_.host_lost_frames
        << " frames lost unread (the socket's receive queue was full; raise net.core.rmem_default)\n";
  stats_.host_lost_frames = total;
}

void LivePipeline::Finish(const std::string& where) {
  can_.Finish([&](const protocol::DecodedFrame& d) { TakeDecoded(d, where); });
  if (uart_.pending() > 0) {
    protocol::DecodedFrame d;
    d.status = protocol::DecodeStatus::kTruncated;
    TakeDecoded(d, where + ": " + std::to_string(uart_.pending()) + " bytes after the last delimiter");
  }
}

void LivePipeline::FinishSinks() {
  for (FixSink* sink : options_.sinks) sink->Finish();
}

LiveStats LivePipeline::stats() const {
  LiveStats s = stats_;
  s.frames = tracker_.stats();
  s.frames.rejected += s.malformed_input;  // as `vlp decode` counts them
  return s;
}

void LivePipeline::TakeDecoded(const protocol::DecodedFrame& d, const std::string& where) {
  const size_t missing_before = tracker_.stats().missing_frames;
  const bool usable = tracker_.Take(d, where);
  const size_t gap = tracker_.stats().missing_frames - missing_before;
  if (gap > 0) warn_ << "vlp live: " << source_ << ": " << where << ": sequence gap, " << gap << " frames missing\n";
  if (usable && !done()) WriteFix(tracker_.config(), d.window, where);
}

void LivePipeline::CheckCounters(const protocol::WindowReport& w, const std::string& where) {
  const std::string at = "vlp live: " + source_ + ": " + where + ": window " + std::to_string(w.window_index) + ": ";
  if (w.missing_samples > 0) {
    ++stats_.overrun_windows;
    warn_ << at << w.missing_samples << " samples lost to overrun (" << w.overruns_total
          << " ring blocks lost since start)\n";
  }
  if (w.clipped_samples > 0) ++stats_.clipped_windows;
  if (have_counters_ && w.dropped_frames > stats_.dropped_frames)
    warn_ << at << "the firmware dropped " << w.dropped_frames - stats_.dropped_frames
          << " frames (link full)\n";
  stats_.dropped_frames = w.dropped_frames;
  have_counters_ = true;
  for (size_t k = 0; k < w.num_emitters; ++k)
    if (w.emitter[k].flags != 0) ++stats_.flagged_rows;
}

void LivePipeline::WriteFix(const protocol::StreamConfig& config, const protocol::WindowReport& w,
                            const std::string& where) {
  // The frames' integer rows go to locate as they are (no text in between),
  // the same values `vlp decode | vlp locate` reads back from the CSV.
  const uint64_t first_sample = uint64_t{w.window_index} * config.window_samples;
  locate::ImpactWindow window{w.window_index, rows::WindowStartNs(first_sample, config.sample_rate_hz), {},
                              config.window_samples};
  try {
    window.rows = decode::WindowRows(config, w, source_ + ": " + where);
  } catch (const Error& e) {
    // The firmware does not do this; a link that does is warned about, not fatal.
    ++stats_.bad_windows;
    warn_ << "vlp live: " << e.what() << ", window skipped\n";
    return;
  }
  size_t first = 0;
  if (locate::FindRepeatedRow(window.rows, &first) < window.rows.size()) {
    ++stats_.bad_windows;
    warn_ << "vlp live: " << source_ << ": " << where << ": window " << w.window_index << " reports emitter "
          << window.rows[first].emitter << " twice, window skipped\n";
    return;
  }
  // The tracker drops a frame received twice; a window number reported again
  // in another frame (same sequence epoch) would give a second fix of it.
  if (tracker_.stats().restarts != restarts_seen_) {
    restarts_seen_ = tracker_.stats().restarts;
    windows_seen_.clear();
  }
  if (!windows_seen_.insert(w.window_index).second) {
    ++stats_.repeated_windows;
    warn_ << "vlp live: " << source_ << ": " << where << ": window " << w.window_index
          << " was already located, skipped\n";
    return;
  }
  CheckCounters(w, where);
  std::vector<std::string> notes;
  std::vector<locate::WindowFix> fixes = locate::LocateWindows(calibration_, {window}, options_.locate, &notes);
  if (options_.frames) locate::ApplyOutputFrame(*options_.frames, &fixes.front());
  for (const std::string& n : notes)
    if (notes_.insert(n).second) warn_ << "vlp live: note: " << n << '\n';
  const locate::WindowFix& fix = fixes.front();
  switch (fix.verdict) {
    case locate::Verdict::kOk: ++stats_.ok; break;
    case locate::Verdict::kExcluded: ++stats_.excluded; break;
    case locate::Verdict::kInconsistent: ++stats_.inconsistent; break;
    case locate::Verdict::kNoFix: ++stats_.no_fix_status; break;
  }
  if (fix.located()) {
    ++stats_.fixes;
  } else {
    if (stats_.no_fix == 0) stats_.first_no_fix = "window " + std::to_string(fix.window) + ": " + locate::WhyNotLocated(fix);
    ++stats_.no_fix;
  }
  std::string line = locate::FixCsvLine(fix);
  const int64_t window_ns = static_cast<int64_t>(uint64_t{config.window_samples} * 1000000000u / config.sample_rate_hz);
  const EpochEdges* edges = nullptr;
  if (options_.epochs != nullptr) {
    options_.epochs->Drain();
    edges = &options_.epochs->edges();
  }
  const CaptureStamp stamp = stamper_.Stamp(edges, arrival_ns_, window_ns, fix.window);
  line.insert(line.size() - 1, FormatCaptureStamp(stamp));
  out_ << line << std::flush;
  if (options_.sinks.empty()) return;
  const LiveStats counts = stats();
  for (FixSink* sink : options_.sinks) sink->TakeFix(LiveFix{fix, stamp, line, &window.rows, &counts});
}

void LivePipeline::WriteSummary(std::ostream& out) const {
  const LiveStats s = stats();
  out << "vlp live: " << source_ << ": " << windows_written() << " windows (" << s.fixes << " located, "
      << s.no_fix << " without a fix), statuses: " << s.ok << " ok, " << s.excluded << " excluded, "
      << s.inconsistent << " inconsistent, " << s.no_fix_status << " no_fix; " << s.frames.configs << " stream configs; " << s.frames.rejected
      << " frames rejected";
  std::string reasons;
  for (size_t i = 1; i < s.frames.by_status.size(); ++i) {
    if (s.frames.by_status[i] == 0) continue;
    reasons += (reasons.empty() ? "" : ", ") + std::to_string(s.frames.by_status[i]) + " " +
               protocol::DecodeStatusText(static_cast<protocol::DecodeStatus>(i));
  }
  if (s.malformed_input > 0)
    reasons += (reasons.empty() ? "" : ", ") + std::to_string(s.malformed_input) + " not a frame";
  if (!reasons.empty()) out << " (" << reasons << ")";
  out << ", " << s.frames.missing_frames << " frames missing (sequence gaps), " << s.host_lost_frames
      << " frames lost unread by the host, ";
  if (s.can_frames > 0) out << s.can_frames << " CAN frames received, ";
  out << s.frames.duplicates << " duplicate frames, "
      << s.frames.restarts << " sequence restarts, " << s.frames.before_config
      << " window reports before a stream config, " << s.bad_windows << " windows with unknown or repeated emitters, "
      << s.repeated_windows << " repeated windows, "
      << s.overrun_windows << " windows with overrun, " << s.clipped_windows << " windows with clipping, "
      << s.flagged_rows << " flagged emitter rows, " << s.dropped_frames << " frames dropped by the firmware";
  if (s.skipped_bytes > 0) out << ", " << s.skipped_bytes << " bytes of a cut first packet";
  out << '\n';
}

}  // namespace vlp::live
