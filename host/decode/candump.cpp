#include "vlp/decode/candump.h"

#include <cctype>
#include <sstream>
#include <vector>

namespace vlp::decode {
namespace {

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

enum class IdKind { kStandard, kExtended, kBad };

// can-utils' rule (lib.c parse_canframe, candump's output): 3 hex digits are
// an 11-bit id, 8 are a 29-bit extended id.
IdKind ParseHexId(const std::string& s, uint32_t& id) {
  if (s.size() != 3 && s.size() != 8) return IdKind::kBad;
  id = 0;
  for (char c : s) {
    const int d = HexDigit(c);
    if (d < 0) return IdKind::kBad;
    id = id * 16 + static_cast<uint32_t>(d);
  }
  if (s.size() == 3) return id <= 0x7FF ? IdKind::kStandard : IdKind::kBad;
  return id <= 0x1FFFFFFF ? IdKind::kExtended : IdKind::kBad;
}

bool ParseHexBytes(const std::string& s, protocol::CanFrame& f, size_t max) {
  std::string digits;
  for (char c : s)
    if (c != '.') digits += c;  // candump may separate bytes with '.'
  if (digits.size() % 2 != 0 || digits.size() / 2 > max) return false;
  f.size = static_cast<uint8_t>(digits.size() / 2);
  for (size_t i = 0; i < f.size; ++i) {
    const int hi = HexDigit(digits[2 * i]), lo = HexDigit(digits[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    f.data[i] = static_cast<uint8_t>(hi * 16 + lo);
  }
  return true;
}

// "(1700000000.000100)" -> ns, exactly (no double on the way).
int64_t TimestampNs(const std::string& w) {
  const size_t dot = w.find('.');
  if (w.size() < 3 || w.back() != ')' || dot == std::string::npos) return 0;
  int64_t seconds = 0, fraction = 0, scale = 1000000000;
  for (size_t i = 1; i < dot; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(w[i])) || seconds > 9000000000) return 0;
    seconds = seconds * 10 + (w[i] - '0');
  }
  for (size_t i = dot + 1; i + 1 < w.size() && scale > 1; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(w[i]))) return 0;
    scale /= 10;
    fraction += (w[i] - '0') * scale;
  }
  return seconds * 1000000000 + fraction;
}

}  // namespace

CandumpLine ParseCandumpLine(const std::string& line, protocol::CanFrame& frame, int64_t* time_ns) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  if (words.empty() || words[0][0] == '#') return CandumpLine::kSkip;
  frame = protocol::CanFrame{};
  size_t i = 0;
  if (time_ns != nullptr) *time_ns = 0;
  if (words[0][0] == '(') {  // timestamp
    if (time_ns != nullptr) *time_ns = TimestampNs(words[0]);
    ++i;
  }
  if (i + 1 >= words.size()) return CandumpLine::kMalformed;
  const std::string& w = words[i + 1];
  const size_t hash = w.find('#');
  if (hash != std::string::npos) {  // log format ID#DATA / ID##FDATA / ID#R
    const IdKind id = ParseHexId(w.substr(0, hash), frame.id);
    if (id == IdKind::kBad) return CandumpLine::kMalformed;
    std::string data = w.substr(hash + 1);
    if (!data.empty() && (data[0] == 'R' || data[0] == 'r')) return CandumpLine::kSkip;
    if (!data.empty() && data[0] == '#') {
      if (data.size() < 2 || HexDigit(data[1]) < 0) return CandumpLine::kMalformed;
      frame.fd = true;
      data = data.substr(2);
    }
    if (!ParseHexBytes(data, frame, frame.fd ? 64 : 8)) return CandumpLine::kMalformed;
    return id == IdKind::kExtended ? CandumpLine::kSkip : CandumpLine::kFrame;
  }
  // Listing format: iface ID [n] bytes...
  if (i + 2 >= words.size()) return CandumpLine::kMalformed;
  const IdKind id = ParseHexId(w, frame.id);
  if (id == IdKind::kBad) return CandumpLine::kMalformed;
  const std::string& len = words[i + 2];
  if (len.size() < 3 || len.front() != '[' || len.back() != ']') return CandumpLine::kMalformed;
  const std::string n_text = len.substr(1, len.size() - 2);
  for (char c : n_text)
    if (!std::isdigit(static_cast<unsigned char>(c))) return CandumpLine::kMalformed;
  const size_t n = std::stoul(n_text);
  if (n > 64 || words.size() != i + 3 + n) return CandumpLine::kMalformed;
  frame.fd = n > 8;
  std::string data;
  for (size_t b = 0; b < n; ++b) {
    if (words[i + 3 + b].size() != 2) return CandumpLine::kMalformed;
    data += words[i + 3 + b];
  }
  if (!ParseHexBytes(data, frame, 64)) return CandumpLine::kMalformed;
  return id == IdKind::kExtended ? CandumpLine::kSkip : CandumpLine::kFrame;
}

}  // namespace vlp::decode
