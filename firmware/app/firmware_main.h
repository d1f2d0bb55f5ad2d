// The firmware's entry after the board's reset code (or the host's main()).
#pragma once

namespace vlp::firmware {

// Brings up the board, runs the receiver app, exits with its status.
[[noreturn]] void FirmwareMain();

}  // namespace vlp::firmware
