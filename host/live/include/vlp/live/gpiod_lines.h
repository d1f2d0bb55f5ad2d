// OutputLine and RisingEdgeInput on a GPIO chip through libgpiod 1.6.
#pragma once

#include <memory>
#include <string>

#include "vlp/live/gpio_lines.h"

namespace vlp::live {

// chip: a name ("gpiochip0"), a path ("/dev/gpiochip0"), a label or a number.
// Errors throw vlp::Error(chip, ...): "no such GPIO chip", "permission
// denied ...", "line N: no such line (the chip has M)", "line N: busy ...".
std::unique_ptr<OutputLine> OpenGpioOutput(const std::string& chip, unsigned line, bool active_low);
std::unique_ptr<RisingEdgeInput> OpenGpioRisingEdges(const std::string& chip, unsigned line);

}  // namespace vlp::live
