#include "io/os_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace shearcell {

std::string os_reason(int e) { return std::strerror(e); }

OutFile::OutFile(const std::string& path, Mode mode) : path_(path) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (mode == kTruncate ? O_TRUNC : 0);
  do fd_ = ::open(path.c_str(), flags, 0644);
  while (fd_ < 0 && errno == EINTR);
  if (fd_ < 0) fail("cannot create", errno);
  if (mode == kKeep) {
    const off_t end = ::lseek(fd_, 0, SEEK_END);
    if (end < 0) fail("cannot seek in", errno);
    size_ = static_cast<std::uint64_t>(end);
  }
}

OutFile::~OutFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutFile::fail(const char* what, int err) const {
  throw IoError(std::string(what) + " " + path_ + ": " + os_reason(err));
}

void OutFile::write_at(const void* data, std::size_t n, std::uint64_t offset) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const std::size_t chunk = std::min<std::size_t>(n, std::size_t(1) << 30);
    const ssize_t k = ::pwrite(fd_, p, chunk, static_cast<off_t>(offset));
    if (k < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", errno);
    }
    if (k == 0) fail("cannot write", ENOSPC);
    p += k;
    n -= static_cast<std::size_t>(k);
    offset += static_cast<std::uint64_t>(k);
    size_ = std::max(size_, offset);
  }
}

void OutFile::write(const void* data, std::size_t n) { write_at(data, n, size_); }

void OutFile::sync() {
  if (::fsync(fd_) != 0) fail("cannot flush", errno);
}

void OutFile::close() {
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0 && errno != EINTR) fail("cannot close", errno);
}

int open_for_reading(const std::string& path) {
  int fd;
  do fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  while (fd < 0 && errno == EINTR);
  if (fd >= 0) {
    // back to blocking reads (a regular file ignores the flag; anything else is refused by the caller)
    const int fl = ::fcntl(fd, F_GETFL);
    if (fl >= 0) ::fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
  }
  return fd;
}

std::string regular_file_problem(const std::string& path) {
  const int fd = open_for_reading(path);
  if (fd < 0) return os_reason(errno);
  struct stat st;
  const int rc = ::fstat(fd, &st);
  const int err = errno;
  ::close(fd);
  if (rc != 0) return os_reason(err);
  if (S_ISREG(st.st_mode)) return "";
  return S_ISDIR(st.st_mode) ? "is a directory" : "not a regular file";
}

bool read_file(const std::string& path, std::string& out, std::string& why, std::uint64_t max_bytes) {
  out.clear();
  const int fd = open_for_reading(path);
  if (fd < 0) {
    why = os_reason(errno);
    return false;
  }
  struct stat st;
  if (::fstat(fd, &st) != 0) {
    why = os_reason(errno);
    ::close(fd);
    return false;
  }
  if (!S_ISREG(st.st_mode)) {
    why = S_ISDIR(st.st_mode) ? "is a directory" : "not a regular file";
    ::close(fd);
    return false;
  }
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    why = "larger than " + std::to_string(max_bytes) + " bytes";
    ::close(fd);
    return false;
  }
  out.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  for (;;) {
    if (got == out.size()) out.resize(got + 4096);  // the file may have grown since fstat
    const ssize_t k = ::read(fd, &out[got], out.size() - got);
    if (k < 0) {
      if (errno == EINTR) continue;
      why = os_reason(errno);
      ::close(fd);
      return false;
    }
    if (k == 0) break;
    got += static_cast<std::size_t>(k);
    if (got > max_bytes) {
      why = "larger than " + std::to_string(max_bytes) + " bytes";
      ::close(fd);
      return false;
    }
  }
  out.resize(got);
  ::close(fd);
  return true;
}

void rename_durable(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0)
    throw IoError("cannot rename " + from + " to " + to + ": " + os_reason(errno));
  const auto slash = to.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : to.substr(0, slash);
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot open directory " + dir + " to flush the rename to " + to + ": " + os_reason(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // Some filesystems cannot fsync a directory (EINVAL); the rename itself has succeeded.
  if (rc != 0 && err != EINVAL && err != EROFS)
    throw IoError("cannot flush directory " + dir + " after renaming to " + to + ": " + os_reason(err));
}

void truncate_file(const std::string& path, std::uint64_t n) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot open " + path + ": " + os_reason(errno));
  if (::ftruncate(fd, static_cast<off_t>(n)) != 0 || ::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    throw IoError("cannot truncate " + path + ": " + os_reason(err));
  }
  if (::close(fd) != 0) throw IoError("cannot close " + path + ": " + os_reason(errno));
}

void remove_quietly(const std::string& path) { ::unlink(path.c_str()); }

}  // namespace shearcell
