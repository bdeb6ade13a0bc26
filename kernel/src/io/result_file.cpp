#include "io/result_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

#include "io/os_file.hpp"

namespace shearcell {

namespace {

constexpr const char* kHeaderLine = "shearcell-result 1\n";

// Streams a file's bytes [from, from + n) through a SHA-256; "" or the reason.
std::string hash_range(int fd, std::uint64_t from, std::uint64_t n, Sha256::Digest& out) {
  Sha256 h;
  std::vector<char> buf(static_cast<std::size_t>(std::min<std::uint64_t>(n, 1 << 20)));
  std::uint64_t at = from;
  while (n > 0) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(n, buf.size()));
    const ssize_t k = ::pread(fd, buf.data(), want, static_cast<off_t>(at));
    if (k < 0) {
      if (errno == EINTR) continue;
      return "cannot read: " + os_reason(errno);
    }
    if (k == 0) return "truncated while reading";
    h.update(buf.data(), static_cast<std::size_t>(k));
    at += static_cast<std::uint64_t>(k);
    n -= static_cast<std::uint64_t>(k);
  }
  out = h.finish();
  return "";
}

}  // namespace

std::string result_userblock(const Sha256::Digest& d, std::uint64_t bytes) {
  std::string s = std::string(kHeaderLine) + "sha256 " + Sha256::hex(d) + "\nbytes " + std::to_string(bytes) + "\n";
  s.resize(kUserblockSize, '\0');
  return s;
}

void write_sealed_result(const std::string& path, const std::string& image) {
  const std::string tmp = path + ".partial";
  try {
    const std::string ub = result_userblock(Sha256::of(image.data(), image.size()), image.size());
    OutFile f(tmp, OutFile::kTruncate);
    f.write(ub.data(), ub.size());
    f.write(image.data(), image.size());
    f.sync();
    f.close();
    const std::string why = check_result(tmp);
    if (!why.empty()) throw IoError("wrote " + tmp + " but it reads back damaged: " + why);
    rename_durable(tmp, path);
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
}

std::string check_result(const std::string& path) {
  const int fd = open_for_reading(path);
  if (fd < 0) return "cannot open: " + os_reason(errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st;
  if (::fstat(fd, &st) != 0) return "cannot stat: " + os_reason(errno);
  if (!S_ISREG(st.st_mode)) return S_ISDIR(st.st_mode) ? "is a directory" : "not a regular file";
  const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  if (size < kUserblockSize)
    return "truncated: " + std::to_string(size) + " bytes, shorter than the 512-byte checksum header";
  char ub[kUserblockSize];
  std::size_t got = 0;
  while (got < kUserblockSize) {
    const ssize_t k = ::pread(fd, ub + got, kUserblockSize - got, static_cast<off_t>(got));
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return "cannot read the checksum header";
    got += static_cast<std::size_t>(k);
  }
  const std::string head(ub, kUserblockSize);
  const std::string no_header = "no valid shearcell checksum header in its first 512 bytes (damaged, or not a shearcell result)";
  if (head.compare(0, std::strlen(kHeaderLine), kHeaderLine) != 0) return no_header;
  // Parse the digest and the length, then demand that the header is exactly what
  // result_userblock() makes of them (so no byte of it goes unchecked).
  const std::size_t hex_at = std::strlen(kHeaderLine) + 7;
  if (head.compare(std::strlen(kHeaderLine), 7, "sha256 ") != 0) return no_header;
  Sha256::Digest stated{};
  for (int k = 0; k < 32; ++k) {
    int v = 0;
    for (int h = 0; h < 2; ++h) {
      const char c = head[hex_at + 2 * k + h];
      const int x = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
      if (x < 0) return no_header;
      v = 16 * v + x;
    }
    stated[k] = static_cast<std::uint8_t>(v);
  }
  const std::size_t bytes_at = hex_at + 64 + 1 + 6;
  if (head.compare(hex_at + 64, 7, "\nbytes ") != 0) return no_header;
  std::uint64_t bytes = 0;
  std::size_t p = bytes_at;
  for (; p < kUserblockSize && head[p] >= '0' && head[p] <= '9' && p < bytes_at + 19; ++p) bytes = 10 * bytes + (head[p] - '0');
  if (p == bytes_at || head != result_userblock(stated, bytes)) return no_header;
  if (size != kUserblockSize + bytes)
    return std::string(size < kUserblockSize + bytes ? "truncated" : "extended") + ": " + std::to_string(size - kUserblockSize) +
           " bytes after the header, which states " + std::to_string(bytes);
  Sha256::Digest actual;
  const std::string why = hash_range(fd, kUserblockSize, bytes, actual);
  if (!why.empty()) return why;
  if (actual != stated)
    return "checksum mismatch: the SHA-256 of its bytes after the header is " + Sha256::hex(actual) +
           ", the header states " + Sha256::hex(stated);
  return "";
}

}  // namespace shearcell
