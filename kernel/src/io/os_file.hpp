// Checked file I/O on the POSIX calls: every write, fsync, close and rename is checked, and
// an error names the file and the OS reason ("No space left on device"). Results and
// checkpoints are written through this, never through iostreams (which forget errno).
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace shearcell {

// Writing a file failed (disk full, permissions, ...): the message names the file and the
// reason. Exit code 5.
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A file that was to be read fails its checks (missing, truncated, checksum, format).
// Exit code 4.
struct DamagedFile : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OutFile {
 public:
  enum Mode { kTruncate, kKeep };  // kKeep: an existing file's bytes stay (write_at to place new ones)
  OutFile(const std::string& path, Mode mode);
  ~OutFile();  // closes quietly if close() was not called (an error path)
  OutFile(const OutFile&) = delete;
  OutFile& operator=(const OutFile&) = delete;

  void write(const void* data, std::size_t n);                    // all n bytes, or IoError
  void write_at(const void* data, std::size_t n, std::uint64_t offset);
  void sync();   // fsync: the data is on the device
  void close();  // checked close
  std::uint64_t size() const { return size_; }  // the file's length after the writes so far
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const char* what, int err) const;
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

// The OS reason for errno e, e.g. "No space left on device".
std::string os_reason(int e);

// open(2) for reading that cannot block: a FIFO without a writer, or a device, opens at once
// (O_NONBLOCK, then cleared) so that the caller's fstat can refuse it. -1 with errno set.
int open_for_reading(const std::string& path);

// "" when path is a regular file that can be opened for reading; else the reason ("is a
// directory", "not a regular file", the OS reason). Never blocks.
std::string regular_file_problem(const std::string& path);

// Reads a whole regular file into out. Returns false with why set (the OS reason, "is a
// directory", "larger than N bytes") when it cannot.
bool read_file(const std::string& path, std::string& out, std::string& why, std::uint64_t max_bytes);

// rename(from, to), then fsync of the directory so the new name survives a crash; IoError
// naming both on failure.
void rename_durable(const std::string& from, const std::string& to);

// Truncates (or extends) an existing file to n bytes and fsyncs it; IoError on failure.
void truncate_file(const std::string& path, std::uint64_t n);

void remove_quietly(const std::string& path);

}  // namespace shearcell
