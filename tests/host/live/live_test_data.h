// Test input for `vlp live`: a 2- or 3-emitter site, window reports whose
// impact points are the projections of known poses (the core's nm
// integers), encoded with include/vlp/protocol as UART bytes or candump logs,
// and the reference: `vlp decode` of the same bytes, then `vlp locate`.
#pragma once

#include <string>
#include <vector>

#include "vlp/calib/calibration_file.h"
#include "vlp/geometry/receiver_model.h"
#include "vlp/locate/locate.h"
#include "vlp/protocol/can_mapping.h"
#include "vlp/protocol/messages.h"
#include "support/temp_path.h"

namespace vlp::test_support {

calib::Calibration Site(int emitters);
protocol::StreamConfig Config(int emitters);
std::vector<geometry::Pose<double>> Truth(int windows);
// Window reports of the truth poses, sequence numbers 1.. (config is 0).
std::vector<protocol::WindowReport> Windows(const calib::Calibration& site, int windows);

// One UART packet (COBS + 0x00) of a frame.
std::string UartPacket(const protocol::StreamConfig& config);
std::string UartPacket(const protocol::WindowReport& window);
// The window's frame with one bit flipped before COBS: a CRC mismatch.
std::string UartPacketWithBadCrc(const protocol::WindowReport& window);
std::string UartStream(const protocol::StreamConfig& config, const std::vector<protocol::WindowReport>& windows);
std::string CandumpLine(const protocol::CanFrame& frame);
std::string CandumpLog(const protocol::StreamConfig& config, const std::vector<protocol::WindowReport>& windows,
                       bool fd);

// Scratch files private to this test process (TempPath, WriteTempFile: support/temp_path.h).
inline std::string WriteTemp(const std::string& name, const std::string& content) { return WriteTempFile(name, content); }

// `vlp live`'s output without its capture-stamp columns (the last four):
// what `vlp locate` prints for the same windows.
std::string StripCaptureStamp(const std::string& live_csv);

// `vlp decode` (or `vlp decode --candump`) of the file, then `vlp locate`'s
// library calls on that CSV: the fixes CSV text.
std::string DecodeThenLocate(const std::string& stream_path, bool candump, const calib::Calibration& site,
                             const locate::LocateOptions& options);

}  // namespace vlp::test_support
