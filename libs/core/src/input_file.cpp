#include "nmg/core/input_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nmg/core/input_error.h"

namespace nmg {

namespace {

std::string why(int err) { return std::strerror(err); }

struct stat stat_or_throw(const std::string& path, const std::string& field) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    throw InputError(path, field, err == ENOENT ? "does not exist" : "cannot be opened: " + why(err));
  }
  return st;
}

void require_regular(const std::string& path, const std::string& field, const struct stat& st) {
  if (S_ISDIR(st.st_mode)) throw InputError(path, field, "is a folder, not a file");
  if (!S_ISREG(st.st_mode)) throw InputError(path, field, "is not a regular file (a device, pipe or socket)");
}

}  // namespace

void check_input_file(const std::string& path, const std::string& field) {
  require_regular(path, field, stat_or_throw(path, field));
  if (::access(path.c_str(), R_OK) != 0) throw InputError(path, field, "cannot be read: " + why(errno));
}

void check_input_folder(const std::string& path, const std::string& field) {
  if (!S_ISDIR(stat_or_throw(path, field).st_mode)) throw InputError(path, field, "is not a folder");
}

std::string read_input_file(const std::string& path, const std::string& field) {
  require_regular(path, field, stat_or_throw(path, field));
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path, field, "cannot be read: " + why(errno));
  std::string text;
  char buf[65536];
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw InputError(path, field, "cannot be read: " + why(err));
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

}  // namespace nmg
