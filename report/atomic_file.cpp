#include "report/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace depbench::report {

namespace {

// The temporary beside `path` that is renamed onto it once complete.
std::string TemporaryName(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

int CreateTemporary(const std::string& tmp) {
  return ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
}

// Writes all of `data` to `fd` (retrying interrupted writes); false with the message in
// *failure.
bool WriteAll(int fd, std::string_view data, const std::string& tmp, std::string* failure) {
  const char* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      *failure = "cannot write " + tmp + ": " + std::strerror(errno);
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

// Closes the complete temporary and renames it onto `path`; on failure the temporary is
// removed and `path` is untouched.
bool Publish(int fd, const std::string& tmp, const std::string& path, std::string* error) {
  // fsync so that after a crash the renamed file has its contents, not zeros.
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    if (error) *error = "cannot flush " + tmp + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return false;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    if (error) *error = "cannot rename " + tmp + " to " + path + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return false;
  }
  return true;
}

}  // namespace

bool WriteFileAtomic(const std::string& path, std::string_view contents, std::string* error) {
  const std::string tmp = TemporaryName(path);
  const int fd = CreateTemporary(tmp);
  if (fd < 0) {
    if (error) *error = "cannot create " + tmp + ": " + std::strerror(errno);
    return false;
  }
  std::string failure;
  if (!WriteAll(fd, contents, tmp, &failure)) {
    if (error) *error = failure;
    ::close(fd);
    ::unlink(tmp.c_str());
    return false;
  }
  return Publish(fd, tmp, path, error);
}

AtomicFileWriter::AtomicFileWriter(std::string path)
    : path_(std::move(path)), tmp_(TemporaryName(path_)) {
  fd_ = CreateTemporary(tmp_);
  if (fd_ < 0) failure_ = "cannot create " + tmp_ + ": " + std::strerror(errno);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(tmp_.c_str());
  }
}

bool AtomicFileWriter::Flush(std::string* error) {
  if (failure_.empty()) WriteAll(fd_, buffer_, tmp_, &failure_);
  buffer_.clear();
  if (!failure_.empty() && error) *error = failure_;
  return failure_.empty();
}

bool AtomicFileWriter::Append(std::string_view data, std::string* error) {
  if (!failure_.empty()) {
    if (error) *error = failure_;
    return false;
  }
  buffer_.append(data);
  constexpr std::size_t kPiece = 1u << 20;
  return buffer_.size() < kPiece || Flush(error);
}

bool AtomicFileWriter::Commit(std::string* error) {
  if (!Flush(error)) return false;
  const int fd = fd_;
  fd_ = -1;
  return Publish(fd, tmp_, path_, error);
}

bool ReadFile(const std::string& path, std::string* contents, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = "cannot open " + path + ": " + std::strerror(errno);
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  *contents = ss.str();
  return true;
}

}  // namespace depbench::report
