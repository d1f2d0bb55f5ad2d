#include "vlp/common/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <streambuf>

#include "vlp/common/error.h"

namespace vlp {
namespace {

std::string ErrnoText(int e) { return std::strerror(e); }

// An ostream buffer over a file descriptor that keeps errno: a failed
// write(2) throws "NAME: write failed: <errno text>" (std::ofstream only
// sets failbit and loses why).
class FdBuf : public std::streambuf {
 public:
  FdBuf(int fd, std::string name) : fd_(fd), name_(std::move(name)) { setp(buf_, buf_ + sizeof buf_); }

  void Flush() {
    const char* p = pbase();
    size_t left = static_cast<size_t>(pptr() - pbase());
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int e = n < 0 ? errno : EIO;
        setp(buf_, buf_ + sizeof buf_);  // drop what cannot be written
        throw Error(name_, "write failed: " + ErrnoText(e));
      }
      p += n;
      left -= static_cast<size_t>(n);
    }
    setp(buf_, buf_ + sizeof buf_);
  }

 protected:
  int_type overflow(int_type c) override {
    Flush();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override {
    Flush();
    return 0;
  }
  // For writers that patch a header at the end (WavWriter).
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override {
    Flush();
    const int whence = dir == std::ios_base::beg ? SEEK_SET : dir == std::ios_base::cur ? SEEK_CUR : SEEK_END;
    const off_t r = ::lseek(fd_, static_cast<off_t>(off), whence);
    if (r < 0) throw Error(name_, "cannot seek: " + ErrnoText(errno));
    return pos_type(static_cast<off_type>(r));
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode which) override {
    return seekoff(static_cast<off_type>(pos), std::ios_base::beg, which);
  }

 private:
  int fd_;
  std::string name_;
  char buf_[1 << 16];
};

// Follows symlinks (dangling ones too) to the file they name.
std::filesystem::path ResolveSymlinks(const std::string& path) {
  std::filesystem::path p(path);
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st;
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::error_code ec;
    const std::filesystem::path target = std::filesystem::read_symlink(p, ec);
    if (ec) throw Error(path, "cannot read symlink: " + ec.message());
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  throw Error(path, ErrnoText(ELOOP));
}

mode_t NewFileMode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

struct OutputFile::Impl {
  std::string name;
  bool to_stdout = false;
  std::filesystem::path target;
  std::string temp;  // a regular file's temp file until Commit() renames it
  int fd = -1;
  std::unique_ptr<FdBuf> buf;
  std::unique_ptr<std::ostream> out;
  bool committed = false;
};

OutputFile::OutputFile(const std::string& path, const std::vector<std::string>& inputs) : impl_(new Impl) {
  Impl& m = *impl_;
  if (path.empty() || path == "-") {
    // Our own buffer on fd 1 rather than std::cout: the first failed write
    // throws with its errno (C stdio's error flag keeps no errno).
    m.name = "stdout";
    m.to_stdout = true;
    std::fflush(stdout);  // whatever was printed before comes first
    m.buf = std::make_unique<FdBuf>(STDOUT_FILENO, m.name);
    m.out = std::make_unique<std::ostream>(m.buf.get());
    m.out->exceptions(std::ios_base::badbit);
    return;
  }
  m.name = path;
  m.target = ResolveSymlinks(path);
  struct stat st;
  const bool exists = ::stat(m.target.c_str(), &st) == 0;
  if (!exists && errno != ENOENT) throw Error(path, "cannot open for writing: " + ErrnoText(errno));
  if (exists && S_ISDIR(st.st_mode)) throw Error(path, "is a directory");
  if (exists) {
    for (const std::string& input : inputs) {
      struct stat in;
      if (::stat(input.c_str(), &in) == 0 && in.st_dev == st.st_dev && in.st_ino == st.st_ino)
        throw Error(path, "is also an input of this run (" + input + "); write the output elsewhere");
    }
    if (::access(m.target.c_str(), W_OK) != 0) throw Error(path, "cannot open for writing: " + ErrnoText(errno));
  }
  if (exists && !S_ISREG(st.st_mode)) {
    // A FIFO, a terminal, /dev/null: written through, never replaced.
    m.fd = ::open(m.target.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (m.fd < 0) throw Error(path, "cannot open for writing: " + ErrnoText(errno));
  } else {
    const std::filesystem::path dir = m.target.has_parent_path() ? m.target.parent_path() : ".";
    std::string temp = (dir / ("." + m.target.filename().string() + ".XXXXXX")).string();
    m.fd = ::mkostemp(temp.data(), O_CLOEXEC);
    if (m.fd < 0) throw Error(path, "cannot create: " + ErrnoText(errno));
    m.temp = temp;
    // The replaced file's permissions, or those a plain create would give.
    if (::fchmod(m.fd, exists ? (st.st_mode & 07777) : NewFileMode()) != 0)
      throw Error(path, "cannot set permissions: " + ErrnoText(errno));
  }
  m.buf = std::make_unique<FdBuf>(m.fd, path);
  m.out = std::make_unique<std::ostream>(m.buf.get());
  m.out->exceptions(std::ios_base::badbit);
}

OutputFile::~OutputFile() {
  // A stream written through keeps what was written before the error, as it would unbuffered.
  if (!impl_->committed && impl_->buf && impl_->temp.empty()) {
    try {
      impl_->buf->Flush();
    } catch (const Error&) {
    }
  }
  if (impl_->fd >= 0) ::close(impl_->fd);
  if (!impl_->temp.empty()) ::unlink(impl_->temp.c_str());
}

std::ostream& OutputFile::stream() { return *impl_->out; }

const std::string& OutputFile::name() const { return impl_->name; }

void OutputFile::Printf(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::string text(n > 0 ? static_cast<size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(text.data(), text.size() + 1, format, args);
  va_end(args);
  stream() << text;
}

void OutputFile::Commit() {
  Impl& m = *impl_;
  if (m.committed) return;
  m.out->flush();
  m.buf->Flush();
  if (m.to_stdout) {
    FlushStdout();
    m.committed = true;
    return;
  }
  // fsync before the rename: a crash leaves the old file or the whole new one.
  if (!m.temp.empty() && ::fsync(m.fd) != 0) throw Error(m.name, "write failed: " + ErrnoText(errno));
  const int fd = m.fd;
  m.fd = -1;
  if (::close(fd) != 0) throw Error(m.name, "write failed: " + ErrnoText(errno));
  if (!m.temp.empty()) {
    if (::rename(m.temp.c_str(), m.target.c_str()) != 0) throw Error(m.name, "cannot replace: " + ErrnoText(errno));
    m.temp.clear();
    const std::filesystem::path dir = m.target.has_parent_path() ? m.target.parent_path() : ".";
    const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir_fd >= 0) {
      const bool synced = ::fsync(dir_fd) == 0 || errno == EINVAL;  // EINVAL: the fs cannot sync a directory
      const int e = errno;
      ::close(dir_fd);
      if (!synced) throw Error(m.name, "write failed: " + ErrnoText(e));
    }
  }
  m.committed = true;
}

void FlushStdout() {
  // std::cout writes through C's stdout (sync_with_stdio), so its flush is
  // fflush(stdout): errno is that of the first failure.
  errno = 0;
  std::cout.flush();
  const bool flush_failed = std::fflush(stdout) != 0;
  const int e = errno;
  if (flush_failed || std::ferror(stdout) || !std::cout)
    throw Error("stdout", "write failed" + (e != 0 ? ": " + ErrnoText(e) : std::string()));
}

void WriteTextFile(const std::string& path, const std::string& text, const std::vector<std::string>& inputs) {
  OutputFile out(path, inputs);
  out.stream() << text;
  out.Commit();
}

void CreateOutputDir(const std::string& dir, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);  // through a symlink
  if (fs::exists(status) && !fs::is_directory(status)) throw Error(dir, "is not a directory");
  if (!fs::exists(status)) {
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir, "cannot create directory: " + ec.message());
    return;  // a new folder holds nothing
  }
  fs::directory_iterator entries(dir, ec);
  if (ec) throw Error(dir, "cannot list: " + ec.message());
  for (const fs::directory_entry& entry : entries) {
    for (const std::string& input : inputs) {
      std::error_code same_ec;  // a missing input or a dangling link is no input
      if (!fs::equivalent(entry.path(), input, same_ec)) continue;
      const std::string also = entry.path().string() == input ? "" : ", the same file as " + input;
      throw Error(dir, "holds an input of this run (" + entry.path().string() + also + "); write the outputs elsewhere");
    }
  }
}

}  // namespace vlp
