#include "vlp/live/gpiod_lines.h"

#include <gpiod.h>

#include <cerrno>
#include <cstring>

#include "vlp/common/error.h"

namespace vlp::live {
namespace {

constexpr const char* kConsumer = "vlp board";

// One requested line and its chip, released and closed together.
class GpiodLine {
 public:
  GpiodLine(const std::string& chip, unsigned offset) : name_(chip), offset_(offset) {
    errno = 0;
    chip_ = gpiod_chip_open_lookup(chip.c_str());
    if (chip_ == nullptr) {
      if (errno == EACCES || errno == EPERM)
        throw Error(chip, "permission denied (add yourself to the gpio group, or run as root)");
      if (errno == ENOTTY || errno == ENODEV || errno == EINVAL) throw Error(chip, "not a GPIO chip");
      throw Error(chip, "no such GPIO chip");
    }
    const unsigned count = gpiod_chip_num_lines(chip_);
    if (offset >= count) {
      gpiod_chip_close(chip_);
      throw Error(chip, "line " + std::to_string(offset) + ": no such line (the chip has " +
                            std::to_string(count) + ")");
    }
    line_ = gpiod_chip_get_line(chip_, offset);
    if (line_ == nullptr) {
      const std::string why = std::strerror(errno);
      gpiod_chip_close(chip_);
      throw Error(chip, "line " + std::to_string(offset) + ": " + why);
    }
  }
  ~GpiodLine() {
    if (requested_) gpiod_line_release(line_);
    gpiod_chip_close(chip_);
  }
  GpiodLine(const GpiodLine&) = delete;
  GpiodLine& operator=(const GpiodLine&) = delete;

  // result: of a gpiod_line_request_*() call.
  void CheckRequest(int result) {
    if (result == 0) {
      requested_ = true;
      return;
    }
    const std::string at = "line " + std::to_string(offset_) + ": ";
    if (errno == EBUSY) {
      const char* user = gpiod_line_consumer(line_);
      throw Error(name_, at + "busy (in use by " + (user != nullptr ? user : "another program") + ")");
    }
    throw Error(name_, at + "cannot request it: " + std::strerror(errno));
  }

  gpiod_line* line() const { return line_; }
  std::string where() const { return name_ + " line " + std::to_string(offset_); }

 private:
  std::string name_;
  unsigned offset_;
  gpiod_chip* chip_ = nullptr;
  gpiod_line* line_ = nullptr;
  bool requested_ = false;
};

class GpiodOutput : public OutputLine {
 public:
  GpiodOutput(const std::string& chip, unsigned offset, bool active_low) : line_(chip, offset) {
    const int flags = active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
    line_.CheckRequest(gpiod_line_request_output_flags(line_.line(), kConsumer, flags, 0));
  }
  void Set(bool asserted) override {
    if (gpiod_line_set_value(line_.line(), asserted ? 1 : 0) != 0)
      throw Error(line_.where(), std::string("cannot set the line: ") + std::strerror(errno));
  }

 private:
  GpiodLine line_;
};

class GpiodRisingEdges : public RisingEdgeInput {
 public:
  GpiodRisingEdges(const std::string& chip, unsigned offset) : line_(chip, offset) {
    line_.CheckRequest(gpiod_line_request_rising_edge_events(line_.line(), kConsumer));
  }
  std::optional<std::chrono::nanoseconds> WaitRisingEdge(std::chrono::milliseconds timeout) override {
    const timespec wait{static_cast<time_t>(timeout.count() / 1000), static_cast<long>(timeout.count() % 1000) * 1000000L};
    const int ready = gpiod_line_event_wait(line_.line(), &wait);
    if (ready < 0 && errno == EINTR) return std::nullopt;
    if (ready < 0) throw Error(line_.where(), std::string("waiting for an edge: ") + std::strerror(errno));
    if (ready == 0) return std::nullopt;
    gpiod_line_event event{};
    if (gpiod_line_event_read(line_.line(), &event) != 0)
      throw Error(line_.where(), std::string("reading the edge: ") + std::strerror(errno));
    return std::chrono::seconds(event.ts.tv_sec) + std::chrono::nanoseconds(event.ts.tv_nsec);
  }

 private:
  GpiodLine line_;
};

}  // namespace

std::unique_ptr<OutputLine> OpenGpioOutput(const std::string& chip, unsigned line, bool active_low) {
  return std::make_unique<GpiodOutput>(chip, line, active_low);
}

std::unique_ptr<RisingEdgeInput> OpenGpioRisingEdges(const std::string& chip, unsigned line) {
  return std::make_unique<GpiodRisingEdges>(chip, line);
}

}  // namespace vlp::live
