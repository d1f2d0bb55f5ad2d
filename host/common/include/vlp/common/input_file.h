// Opening the files a command reads, with errors that say why:
// "PATH: is a directory", "PATH: cannot open: No such file or directory" /
// "...: Permission denied" (the errno text, which std::ifstream loses).
#pragma once

#include <fstream>
#include <istream>
#include <string>

namespace vlp {

// Throws vlp::Error if `path` cannot be opened for reading or is a directory.
// For readers that open the file themselves (toml++).
void CheckInputFile(const std::string& path);

// CheckInputFile(path), then the opened stream.
std::ifstream OpenInputFile(const std::string& path, std::ios::openmode mode = std::ios::in);

// Skips a UTF-8 byte-order mark at the stream's start (spreadsheet programs
// write one before a CSV's header); anything else is left unread.
void SkipUtf8Bom(std::istream& in);

}  // namespace vlp
