// The one codec of impact rows: Columns() lists every column once (name, set,
// text form, unit, meaning); the CSV header, the CSV and JSON-lines writers
// and the CSV reader are all built from it, and docs/impact-rows.md is
// checked against it (tests/host/rows).
//
// Text forms are exact: an integer field printed with a fixed number of
// decimals (nm as mm with 6, ns as s with 9, mHz as Hz with 3, cB as dB with
// 2, Q8 as LSB with 8, since 1/256 = 0.00390625), and read back to the same
// integer without floating point.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "vlp/rows/impact_row.h"

namespace vlp::rows {

// Column sets, OR-ed: which columns a writer prints.
enum ColumnSet : unsigned {
  kImpactColumns = 1u << 0,            // what replay (iq, goertzel) and decode both know: the default
  kChannelAmplitudeColumns = 1u << 1,  // replay only (`vlp replay --channel-amplitudes`)
  kLinkColumns = 1u << 2,              // decode/live only (`vlp decode --counters`)
};

// How an integer field is written as text.
enum class TextForm {
  kInteger,  // as it is
  kDecimal,  // value / 10^decimals, exactly `decimals` digits after the point
  kQ8,       // value / 256, 8 digits after the point (exact)
};

struct Column {
  const char* name;
  unsigned set;           // one ColumnSet bit
  TextForm form;
  int decimals;           // kDecimal only
  const char* unit;       // of the printed value
  const char* field;      // the ImpactRow field and its unit
  const char* meaning;
  bool required_to_read;  // ReadImpactRows fails without it (locate needs it)
  int64_t min, max;       // the field's range
  int64_t (*get)(const ImpactRow&);
  void (*put)(ImpactRow&, int64_t);
};

// Every column, in output order.
const std::vector<Column>& Columns();

// "window,t_s,..." for the columns of `sets`, no newline.
std::string CsvHeader(unsigned sets);
// One field's text.
std::string FormatField(const Column& column, const ImpactRow& row);

enum class Format { kCsv, kJsonl };

// Writes rows as CSV (header first) or JSON lines (one object per row, the
// column names as keys, the CSV texts as numbers).
class ImpactRowWriter {
 public:
  ImpactRowWriter(std::ostream& out, Format format, unsigned sets);
  void Header();  // CSV: the header line; JSONL: nothing
  void Write(const ImpactRow& row);

 private:
  std::ostream& out_;
  Format format_;
  std::vector<const Column*> columns_;
};

// Reads an impact CSV (header first; columns by name, in any order; columns
// not in Columns() are ignored; codec columns absent are 0). Throws vlp::Error
// "PATH: line N, column 'C': problem" for a field that is not its column's
// exact text form or out of the field's range (a negative window is out of
// its uint32 range), and "PATH: no data rows". line_numbers, if given, gets
// each row's line in the file (for the caller's own messages).
std::vector<ImpactRow> ReadImpactRows(const std::string& path, std::vector<size_t>* line_numbers = nullptr);

// The exact parse of one field's text (for the reader and the tests): false
// with `why` set if the text is not the column's form or out of range.
bool ParseField(const Column& column, const std::string& text, int64_t* value, std::string* why);

}  // namespace vlp::rows
