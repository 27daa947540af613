// Input files: only regular files are read (a device or pipe such as /dev/zero has no end to bound by).
#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "homap/error.h"
#include "homap/io.h"

namespace homap {

std::uintmax_t check_input_file(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw InputError("cannot open " + path + ": " + std::strerror(errno));
  if (S_ISREG(st.st_mode)) return std::uintmax_t(st.st_size);
  const char* kind = S_ISDIR(st.st_mode)    ? "a directory"
                     : S_ISCHR(st.st_mode)  ? "a character device"
                     : S_ISBLK(st.st_mode)  ? "a block device"
                     : S_ISFIFO(st.st_mode) ? "a FIFO (pipe)"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                                            : "not a regular file";
  throw InputError(path + ": is " + std::string(kind) + "; homap reads inputs from regular files only");
}

}  // namespace homap
