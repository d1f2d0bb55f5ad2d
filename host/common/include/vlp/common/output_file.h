// Where a command writes its results, so that no run loses data:
//  - an output that is also an input of the run (same inode, through a
//    symlink or a hard link too) or a directory is refused when the output is
//    opened, before any work;
//  - a regular file is written to a temp file in its directory, fsync'ed and
//    renamed over the target by Commit(); a run that throws before Commit()
//    leaves the old file as it was (the temp file is removed);
//  - a symlink's target is written, the link kept;
//  - stdout ("" or "-") and special files (a FIFO, /dev/null, a character
//    device) are written through, never replaced by a regular file (a
//    command writes its stdout either through an OutputFile or with printf,
//    not both: the two are buffered apart);
//  - every failed write, flush, fsync, close or rename is a vlp::Error
//    "PATH: write failed: <errno text>".
#pragma once

#include <cstdarg>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace vlp {

class OutputFile {
 public:
  // `inputs`: the paths this run reads (missing ones are ignored).
  explicit OutputFile(const std::string& path, const std::vector<std::string>& inputs = {});
  ~OutputFile();  // without Commit(): the temp file removed, the target untouched
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Writes that fail throw vlp::Error naming the path (the stream has badbit
  // in its exceptions() so the error passes through operator<<).
  std::ostream& stream();
  // printf into stream().
  void Printf(const char* format, ...) __attribute__((format(printf, 2, 3)));
  // Flushes and makes the output final (fsync + rename for a regular file);
  // idempotent.
  void Commit();

  // The path as given, or "stdout".
  const std::string& name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Flushes C and C++ stdout and throws vlp::Error("stdout", "write failed:
// ...") if anything written to it failed (e.g. `vlp locate ... > /dev/full`).
// Every command calls it once at the end.
void FlushStdout();

// Writes `text` to `path` through an OutputFile (atomic replace).
void WriteTextFile(const std::string& path, const std::string& text, const std::vector<std::string>& inputs = {});

// Creates the output folder `dir` of a run that writes several files (and its
// parents), before any work. Refused, naming it: a path that is not a folder,
// one that cannot be created, and a folder that holds one of `inputs` (the
// same file by std::filesystem::equivalent: the reference folder itself, or a
// symlink or hard link to an input), whose outputs could replace it.
void CreateOutputDir(const std::string& dir, const std::vector<std::string>& inputs);

}  // namespace vlp
