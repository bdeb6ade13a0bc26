#include "io/output_path.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "io/config.hpp"
#include "io/os_file.hpp"

namespace shearcell {

namespace {

std::string kind_of(const struct stat& st) {
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

bool same_file(const struct stat& a, const std::string& path) {
  struct stat b;
  return ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

}  // namespace

void check_output_path(const std::string& out, const std::vector<std::string>& inputs, const std::string& option,
                       const std::vector<std::string>& companions) {
  auto fail = [&](const std::string& why) { throw ConfigError(option + ": " + out + ": " + why); };
  if (out.empty()) fail("empty path");
  if (out.back() == '/') fail("names a directory (ends in '/'); give a file name");
  std::vector<std::string> written = {out};
  for (const std::string& c : companions) written.push_back(out + c);
  for (const std::string& w : written) {
    struct stat st;
    if (::stat(w.c_str(), &st) != 0) continue;
    if (!S_ISREG(st.st_mode))
      fail((w == out ? "is " : "its companion " + w + " is ") + kind_of(st) + ": refusing to replace it");
    for (const std::string& in : inputs)
      if (same_file(st, in))
        fail((w == out ? "is " : "its companion " + w + " is ") + "the input " + in + ": refusing to overwrite it");
  }
  const auto slash = out.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : out.substr(0, slash);
  struct stat st;
  if (::stat(dir.c_str(), &st) != 0) fail("its directory " + dir + " cannot be used: " + os_reason(errno));
  if (!S_ISDIR(st.st_mode)) fail(dir + " is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) fail("its directory " + dir + " is not writable: " + os_reason(errno));
}

}  // namespace shearcell
