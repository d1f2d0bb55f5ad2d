// The VM test's view of a gpio-sim line (tests/kernel), through the sysfs
// attributes gpio-sim gives each line (sim_gpioN/value, sim_gpioN/pull):
//   gpio_sim_probe pulse VALUE_FILE TIMEOUT_MS   time of the first low pulse: "pulse_ms X"
//   gpio_sim_probe edges PULL_FILE PERIOD_US N   N rising edges PERIOD_US apart: "period_s X" (as driven)
//   gpio_sim_probe epochs PULL_FILE CAN_IF LOG PERIOD_US OFFSET_US
//       the firmware's timing: per window of the candump LOG a rising edge
//       (its capture end) every PERIOD_US, its frames OFFSET_US later on
//       CAN_IF; prints "window,end_ns,half_width_ns" per window (CLOCK_REALTIME
//       around the edge's write: the truth for vlp live --sync-line).
// A real clock on the other side of the line: vlp board reset must hold the
// line low for its --pulse-ms, vlp board sync must measure the period driven.
#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <fstream>
#include <vector>

#include "vlp/decode/candump.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

double Now() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

int Fail(const std::string& what) {
  std::fprintf(stderr, "gpio_sim_probe: %s: %s\n", what.c_str(), std::strerror(errno));
  return 2;
}

int Pulse(const char* path, double timeout_s) {
  const int fd = open(path, O_RDONLY);
  if (fd < 0) return Fail(path);
  const double end = Now() + timeout_s;
  double low_at = 0;
  char c = 0;
  while (Now() < end) {
    if (pread(fd, &c, 1, 0) != 1) return Fail(path);
    if (c == '0' && low_at == 0) low_at = Now();
    if (c == '1' && low_at != 0) {
      std::printf("pulse_ms %.3f\n", (Now() - low_at) * 1e3);
      return 0;
    }
  }
  std::fprintf(stderr, "gpio_sim_probe: %s: no low pulse within %.1f s\n", path, timeout_s);
  return 1;
}

int Edges(const char* path, long period_us, int count) {
  const int fd = open(path, O_WRONLY);
  if (fd < 0) return Fail(path);
  double first = 0, last = 0;
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  for (int i = 0; i < count; ++i) {
    if (pwrite(fd, "pull-down", 9, 0) != 9) return Fail(path);
    next.tv_nsec += period_us * 1000;
    while (next.tv_nsec >= 1000000000) {
      next.tv_nsec -= 1000000000;
      ++next.tv_sec;
    }
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
    const double t = Now();
    if (pwrite(fd, "pull-up", 7, 0) != 7) return Fail(path);
    if (i == 0) first = t;
    last = t;
  }
  std::printf("period_s %.6f\n", count > 1 ? (last - first) / (count - 1) : 0.0);
  return 0;
}

int64_t RealtimeNs() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return int64_t{t.tv_sec} * 1000000000 + t.tv_nsec;
}

void AddNs(timespec& t, long ns) {
  t.tv_nsec += ns;
  while (t.tv_nsec >= 1000000000) {
    t.tv_nsec -= 1000000000;
    ++t.tv_sec;
  }
}

int Epochs(const char* pull, const char* interface, const char* log, long period_us, long offset_us) {
  // The log's frames grouped per window: a config or window header after a header starts the next group.
  struct Group {
    std::vector<vlp::protocol::CanFrame> frames;
    bool header = false;
    uint32_t window = 0;
  };
  std::vector<Group> groups(1);
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);) {
    vlp::protocol::CanFrame f;
    if (vlp::decode::ParseCandumpLine(line, f) != vlp::decode::CandumpLine::kFrame) continue;
    const uint32_t off = f.id - 0x100;
    const bool header = off == 0x10 || off == 0x41, config = off == 0x00 || off == 0x40;
    if ((header || config) && groups.back().header) groups.emplace_back();
    if (header) {
      groups.back().header = true;
      const uint8_t* w = off == 0x10 ? f.data : f.data + 4;
      groups.back().window = uint32_t{w[0]} | uint32_t{w[1]} << 8 | uint32_t{w[2]} << 16 | uint32_t{w[3]} << 24;
    }
    groups.back().frames.push_back(f);
  }
  const int fd = open(pull, O_WRONLY);
  if (fd < 0) return Fail(pull);
  const int s = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  const int on = 1;
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(if_nametoindex(interface));
  if (s < 0 || setsockopt(s, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof(on)) != 0 ||
      bind(s, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0)
    return Fail(interface);
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  std::printf("window,end_ns,half_width_ns\n");
  for (const Group& g : groups) {
    if (!g.header) continue;
    AddNs(next, period_us * 1000);
    if (pwrite(fd, "pull-down", 9, 0) != 9) return Fail(pull);
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
    const int64_t before = RealtimeNs();
    if (pwrite(fd, "pull-up", 7, 0) != 7) return Fail(pull);
    const int64_t after = RealtimeNs();
    // The kernel stamps the edge inside the write: the truth is its midpoint, +- half its duration.
    std::printf("%u,%lld,%lld\n", g.window, static_cast<long long>(before + (after - before) / 2),
                static_cast<long long>((after - before) / 2));
    timespec send = next;
    AddNs(send, offset_us * 1000);
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &send, nullptr);
    for (const vlp::protocol::CanFrame& f : g.frames) {
      canfd_frame raw{};
      raw.can_id = f.id;
      raw.len = f.size;
      std::memcpy(raw.data, f.data, f.size);
      const size_t mtu = f.fd ? CANFD_MTU : CAN_MTU;
      if (write(s, &raw, mtu) != static_cast<ssize_t>(mtu)) return Fail(interface);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "pulse") == 0) return Pulse(argv[2], std::atof(argv[3]) / 1e3);
  if (argc == 5 && std::strcmp(argv[1], "edges") == 0) return Edges(argv[2], std::atol(argv[3]), std::atoi(argv[4]));
  if (argc == 7 && std::strcmp(argv[1], "epochs") == 0)
    return Epochs(argv[2], argv[3], argv[4], std::atol(argv[5]), std::atol(argv[6]));
  std::fprintf(stderr, "usage: gpio_sim_probe pulse VALUE_FILE TIMEOUT_MS | edges PULL_FILE PERIOD_US N |\n"
                       "       epochs PULL_FILE CAN_IF LOG PERIOD_US OFFSET_US\n");
  return 2;
}
