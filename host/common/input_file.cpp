#include "vlp/common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "vlp/common/error.h"

namespace vlp {

void CheckInputFile(const std::string& path) {
  // O_NONBLOCK: a FIFO's open does not wait for a writer here.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    if (errno == EISDIR) throw Error(path, "is a directory");
    throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  }
  struct stat st;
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
