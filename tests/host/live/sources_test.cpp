// The live sources on this machine: SocketCAN errors (and a real vcan
// round trip where a vcan interface exists), a serial port (a
// pseudo-terminal is a real tty: termios raw mode, poll, read).
#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <pty.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <sstream>

#include "live_test_data.h"
#include "vlp/common/error.h"
#include "vlp/live/live_run.h"
#include "vlp/live/serial_source.h"
#include "vlp/live/socket_can_source.h"

namespace vlp::live {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SocketCanSource, MissingInterfaceIsOneLine) {
  EXPECT_EQ(ErrorOf([] { SocketCanSource s("vlpnocan7"); }), "vlpnocan7: no such CAN interface");
  EXPECT_EQ(ErrorOf([] { SocketCanSource s("a-name-longer-than-ifnamsiz"); }),
            "a-name-longer-than-ifnamsiz: no such CAN interface");
}

TEST(SocketCanSource, LoopbackIsNotACanInterface) {
  const std::string e = ErrorOf([] { SocketCanSource s("lo"); });
  // Without SocketCAN in the kernel the socket itself fails first.
  if (e.find("SocketCAN is not available") != std::string::npos) GTEST_SKIP() << e;
  EXPECT_EQ(e, "lo: not a CAN interface");
}

// A real send/receive through a vcan interface, if one exists and is up
// (VLP_TEST_VCAN, default vcan0). Creating one needs root and the vcan
// module: ip link add vcan0 type vcan && ip link set vcan0 up.
TEST(SocketCanSource, VcanRoundTripThroughThePipeline) {
  const char* env = std::getenv("VLP_TEST_VCAN");
  const std::string name = env != nullptr ? env : "vcan0";
  if (if_nametoindex(name.c_str()) == 0)
    GTEST_SKIP() << "no " << name << " interface (ip link add " << name << " type vcan; needs root and the vcan module)";
  std::unique_ptr<SocketCanSource> source;
  try {
    source = std::make_unique<SocketCanSource>(name);
  } catch (const Error& e) {
    GTEST_SKIP() << e.what();
  }
  const int tx = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  ASSERT_GE(tx, 0);
  const int on = 1;
  ASSERT_EQ(setsockopt(tx, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof(on)), 0);
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(if_nametoindex(name.c_str()));
  ASSERT_EQ(bind(tx, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
  const calib::Calibration site = test_support::Site(2);
  const auto windows = test_support::Windows(site, 3);
  std::string log;  // what was sent, as a candump log for the reference
  auto send = [&](const protocol::CanFrame& f) {
    canfd_frame raw{};
    raw.can_id = f.id;
    raw.len = f.size;
    std::memcpy(raw.data, f.data, f.size);
    const size_t mtu = f.fd ? CANFD_MTU : CAN_MTU;
    ASSERT_EQ(write(tx, &raw, mtu), static_cast<ssize_t>(mtu));
    log += test_support::CandumpLine(f);
  };
  protocol::EncodeCanConfig(test_support::Config(2), true, protocol::kDefaultCanBase, send);  // FD
  for (size_t i = 0; i < windows.size(); ++i)
    protocol::EncodeCanWindow(windows[i], i % 2 == 1, protocol::kDefaultCanBase, send);  // classic and FD mixed
  close(tx);
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  options.max_windows = windows.size();
  std::ostringstream out, warn;
  LivePipeline pipeline(name, site, options, out, warn);
  pipeline.Header();
  RunLimits limits;
  limits.duration_s = 5.0;  // a safety net, not a timing assertion
  RunLive(*source, pipeline, limits);
  const std::string path = test_support::WriteTemp("vcan.log", log);
  EXPECT_EQ(test_support::StripCaptureStamp(out.str()), test_support::DecodeThenLocate(path, true, site, options.locate)) << warn.str();
}

TEST(SerialSource, ErrorsNameTheDevice) {
  EXPECT_EQ(ErrorOf([] { SerialSource s("/dev/vlp-no-such-tty", 921600); }),
            "/dev/vlp-no-such-tty: no such serial device");
  const std::string file = test_support::WriteTemp("not-a-tty", "x");
  EXPECT_EQ(ErrorOf([&] { SerialSource s(file, 921600); }), file + ": not a serial port");
  const std::string e = ErrorOf([] { SerialSource s("/dev/null", 12345); });
  EXPECT_EQ(e.rfind("/dev/null: unsupported baud rate 12345 (one of 9600 ", 0), 0u) << e;
}

TEST(SerialSource, PseudoTerminalStreamThroughThePipeline) {
  int master = -1, slave = -1;
  char slave_name[256];
  if (openpty(&master, &slave, slave_name, nullptr, nullptr) != 0) GTEST_SKIP() << "no pseudo-terminals here";
  close(slave);  // SerialSource opens it by name, like /dev/ttyACM0
  const calib::Calibration site = test_support::Site(2);
  const auto windows = test_support::Windows(site, 4);
  SerialSource source(slave_name, 921600);  // raw mode before any byte arrives
  // Joined mid-stream: the first packet is cut; CR/LF and 0x11/0x13 bytes
  // must pass untouched (raw mode).
  std::string bytes = test_support::UartPacket(test_support::Config(2)).substr(3) + test_support::UartStream(test_support::Config(2), windows);
  ASSERT_EQ(write(master, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  options.joined_mid_stream = source.joins_mid_stream();
  options.max_windows = windows.size();
  std::ostringstream out, warn;
  LivePipeline pipeline(source.name(), site, options, out, warn);
  pipeline.Header();
  RunLimits limits;
  limits.duration_s = 10.0;  // a safety net, not a timing assertion
  RunLive(source, pipeline, limits);
  close(master);
  const std::string path = test_support::WriteTemp("pty.bin", test_support::UartStream(test_support::Config(2), windows));
  EXPECT_EQ(test_support::StripCaptureStamp(out.str()), test_support::DecodeThenLocate(path, false, site, options.locate)) << warn.str();
  EXPECT_EQ(pipeline.stats().frames.rejected, 0u) << warn.str();
}

}  // namespace
}  // namespace vlp::live
