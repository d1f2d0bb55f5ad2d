// Impact rows from the fixed-point receiver's two outputs: a Measurement
// (`vlp replay` iq/goertzel runs the receiver on the host) and a window
// report frame (`vlp decode`/`vlp live` read the firmware's). Both fill the
// same fields from the same integers, so both paths print the same bytes.
#pragma once

#include <cstddef>
#include <cstdint>

#include "vlp/protocol/messages.h"
#include "vlp/receiver/measurement.h"
#include "vlp/rows/impact_row.h"

namespace vlp::rows {

// Emitter k of the window; the frequency is the configured one (mHz).
ImpactRow RowOfMeasurement(const Measurement& m, size_t k, uint32_t frequency_mhz, double sample_rate_hz);

// Emitter k of a window report under its stream config.
ImpactRow RowOfReport(const protocol::StreamConfig& config, const protocol::WindowReport& report, size_t k,
                      uint32_t frequency_mhz);

}  // namespace vlp::rows
