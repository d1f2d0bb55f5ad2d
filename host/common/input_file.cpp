#include "vlp/common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "vlp/common/error.h"

namespace vlp {

void CheckInputFile(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode)) {
    // A FIFO is not opened here: a reader that comes and goes lets a writer's
    // open return, and its writes then fail (EPIPE) until the real open.
    if (::access(path.c_str(), R_OK) != 0) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
    return;
  }
  // O_NONBLOCK: a FIFO that appeared since the stat is not waited for here.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    if (errno == EISDIR) throw Error(path, "is a directory");
    throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  }
  const bool is_dir = ::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode);
  ::close(fd);
  if (is_dir) throw Error(path, "is a directory");
}

std::ifstream OpenInputFile(const std::string& path, std::ios::openmode mode) {
  CheckInputFile(path);
  errno = 0;
  std::ifstream in(path, mode | std::ios::in);
  if (!in) throw Error(path, std::string("cannot open") + (errno != 0 ? std::string(": ") + std::strerror(errno) : ""));
  return in;
}

void SkipUtf8Bom(std::istream& in) {
  static const char kBom[] = "\xEF\xBB\xBF";
  for (int i = 0; i < 3; ++i) {
    if (in.peek() != static_cast<unsigned char>(kBom[i])) {
      // Only a whole BOM is skipped; put back a partial match.
      for (int j = i - 1; j >= 0; --j) in.putback(kBom[j]);
      in.clear(in.rdstate() & ~std::ios::eofbit & ~std::ios::failbit);
      return;
    }
    in.get();
  }
}

}  // namespace vlp
