#include "receiver_app.h"

#include <new>

#include "board.h"
#include "text_format.h"
#include "vlp/demod/kernel_set.h"
#include "vlp/protocol/can_mapping.h"
#include "vlp/protocol/uart_link.h"
#include "vlp/receiver/receiver.h"

// The kernel set this app is built with: the target it links
// (firmware/app/CMakeLists.txt, vlp_add_firmware_app) names it.
#if !defined(VLP_BOARD_KERNEL_SET_HEADER) || !defined(VLP_BOARD_KERNEL_SET)
#error "link a kernel set target (vlp_board_kernels, vlp_portable_kernels): it defines VLP_BOARD_KERNEL_SET"
#endif
#include VLP_BOARD_KERNEL_SET_HEADER

namespace vlp::firmware {
namespace {

AppCounters counters;
AppConfig app_config;

// One link frame counter for every message (gaps show lost frames).
uint16_t next_sequence = 0;

void SendPacket(const uint8_t* frame, size_t n) {
  uint8_t packet[protocol::kMaxUartPacketBytes];
  const size_t m = protocol::EncodeUartPacket(frame, n, packet, sizeof(packet));
  if (m != 0 && board::SendUart(packet, m)) ++counters.frames_sent;
  else ++counters.dropped_frames;
}

void SendCanFrame(const protocol::CanFrame& f) {
  if (!board::SendCan(f)) ++counters.dropped_can_frames;
}

void SendStreamConfig() {
  protocol::StreamConfig s = MakeStreamConfig(app_config);
  s.sequence = next_sequence++;
  uint8_t frame[protocol::kMaxFrameBytes];
  SendPacket(frame, protocol::EncodeStreamConfig(s, frame, sizeof(frame)));
  if (app_config.can != CanMode::kOff && board::HasCan())
    protocol::EncodeCanConfig(s, app_config.can == CanMode::kFd, protocol::kDefaultCanBase, SendCanFrame);
}

void SendWindow(const Measurement& m) {
  if (counters.windows % app_config.config_every == 0) SendStreamConfig();
  ++counters.windows;
  counters.clipped_samples += m.clipped_samples;
  counters.overruns = m.overruns_total;
  const protocol::WindowReport r =
      protocol::MakeWindowReport(m, next_sequence++, counters.dropped_frames);
  uint8_t frame[protocol::kMaxFrameBytes];
  SendPacket(frame, protocol::EncodeWindowReport(r, frame, sizeof(frame)));
  if (app_config.can != CanMode::kOff && board::HasCan())
    protocol::EncodeCanWindow(r, app_config.can == CanMode::kFd, protocol::kDefaultCanBase, SendCanFrame);
  board::EpochPulse();
}

void LogSummary() {
  TextLine line;
  line.Add("vlp-fw: windows=").Add(counters.windows)
      .Add(" frames_sent=").Add(counters.frames_sent)
      .Add(" dropped_frames=").Add(counters.dropped_frames)
      .Add(" overruns=").Add(counters.overruns)
      .Add(" clipped_samples=").Add(counters.clipped_samples)
      .Add(" blocks=").Add(counters.blocks)
      .Add(" samples=").Add(counters.samples)
      .Add(" emitters=").Add(app_config.num_emitters)
      .Add(" drain_cycles=").Add(counters.drain_cycles);
  board::Log(line.c_str());
}

template <class Bank>
void RunLoop(Receiver<Bank>& receiver, AppRing& ring) {
  board::StartAcquisition(ring, app_config);
  for (;;) {
    board::KickWatchdog();
    if (ring.pending() == 0) {
      if (board::AcquisitionFinished() && ring.pending() == 0) return;
      board::WaitForEvent();
      continue;
    }
    const uint64_t t0 = board::CycleCount();
    const uint64_t p0 = board::ProducerCycles();
    const uint32_t blocks = receiver.Drain(ring, SendWindow);
    counters.drain_cycles += (board::CycleCount() - t0) - (board::ProducerCycles() - p0);
    counters.blocks += blocks;
    counters.samples += uint64_t{blocks} * kBlockFrames;
  }
}

using BoardKernelSet = VLP_BOARD_KERNEL_SET;
using IqReceiver = Receiver<demod::IqBankFor<BoardKernelSet>>;
using GoertzelReceiver = Receiver<demod::GoertzelBankFor<BoardKernelSet>>;

// One static buffer for whichever receiver the configuration picks (only
// one ever runs; the IQ bank's tables are most of the RAM).
constexpr size_t kReceiverBytes =
    sizeof(IqReceiver) > sizeof(GoertzelReceiver) ? sizeof(IqReceiver) : sizeof(GoertzelReceiver);
alignas(IqReceiver) alignas(GoertzelReceiver) unsigned char receiver_storage[kReceiverBytes];

template <class T>
T& Construct(const ReceiverConfig& config) {
  static_assert(sizeof(T) <= sizeof(receiver_storage), "receiver_storage holds every receiver");
  return *new (receiver_storage) T(config);
}

}  // namespace

const AppCounters& Counters() { return counters; }

int RunReceiverApp(AppRing& ring) {
  const char* error = nullptr;
  if (!ParseAppConfig(board::ConfigText(), app_config, &error)) {
    board::Log(error);
    return 2;
  }
  const config::ParamsStatus status = config::Validate(app_config);
  if (status != config::ParamsStatus::kOk) {
    TextLine line;
    line.Add("config: ").Add(config::ParamsStatusText(status));
    board::Log(line.c_str());
    return 2;
  }
  const ReceiverConfig rc = MakeReceiverConfig(app_config);
  if (!board::OpenSource(app_config, &error)) {
    board::Log(error);
    return 2;
  }
  if (app_config.method == config::Method::kIq)
    RunLoop(Construct<IqReceiver>(rc), ring);
  else
    RunLoop(Construct<GoertzelReceiver>(rc), ring);
  LogSummary();
  return 0;
}

}  // namespace vlp::firmware
