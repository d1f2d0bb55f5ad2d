// Impact rows (host/rows: `vlp replay`/`vlp decode` output, or `vlp live`'s
// rows in memory) grouped by window, as locate takes them. flags != 0 marks
// a row not to be trusted.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vlp/rows/impact_row.h"

namespace vlp::locate {

struct ImpactWindow {
  uint32_t window;
  uint64_t t_ns;                      // window start
  std::vector<rows::ImpactRow> rows;  // all rows of the window, valid or not
  // Samples per window (the receiver's window_samples), for the impact-noise
  // model; 0: not known (the rows carry no first_sample).
  uint32_t window_samples = 0;
};

// Groups rows by window number, in order of first appearance; window_samples
// from the first row with window > 0 whose first_sample is a multiple of it.
std::vector<ImpactWindow> GroupByWindow(const std::vector<rows::ImpactRow>& rows);

// Index of the first row whose (window, emitter) an earlier row already has,
// and that earlier row's index in *first; rows.size() if there is none. A
// repeated row would count its emitter twice in the fix.
size_t FindRepeatedRow(const std::vector<rows::ImpactRow>& rows, size_t* first);

// An impact CSV (rows::ReadImpactRows) grouped by window; a repeated
// (window, emitter) row is an error naming the file and both lines.
std::vector<ImpactWindow> ReadImpactWindows(const std::string& path);

}  // namespace vlp::locate
