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

bool ParseHexId(const std::string& s, uint32_t& id) {
  if (s.empty() || s.size() > 8) return false;
  id = 0;
  for (char c : s) {
    const int d = HexDigit(c);
    if (d < 0) return false;
    id = id * 16 + static_cast<uint32_t>(d);
  }
  return true;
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

}  // namespace

CandumpLine ParseCandumpLine(const std::string& line, protocol::CanFrame& frame) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  if (words.empty() || words[0][0] == '#') return CandumpLine::kSkip;
  frame = protocol::CanFrame{};
  size_t i = 0;
  if (words[0][0] == '(') ++i;  // timestamp
  if (i + 1 >= words.size()) return CandumpLine::kMalformed;
  const std::string& w = words[i + 1];
  const size_t hash = w.find('#');
  if (hash != std::string::npos) {  // log format ID#DATA / ID##FDATA / ID#R
    if (!ParseHexId(w.substr(0, hash), frame.id)) return CandumpLine::kMalformed;
    std::string data = w.substr(hash + 1);
    if (!data.empty() && (data[0] == 'R' || data[0] == 'r')) return CandumpLine::kSkip;
    if (!data.empty() && data[0] == '#') {
      if (data.size() < 2 || HexDigit(data[1]) < 0) return CandumpLine::kMalformed;
      frame.fd = true;
      data = data.substr(2);
    }
    if (!ParseHexBytes(data, frame, frame.fd ? 64 : 8)) return CandumpLine::kMalformed;
    return CandumpLine::kFrame;
  }
  // Listing format: iface ID [n] bytes...
  if (i + 2 >= words.size() || !ParseHexId(w, frame.id)) return CandumpLine::kMalformed;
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
  return CandumpLine::kFrame;
}

}  // namespace vlp::decode
