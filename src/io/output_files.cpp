// Atomic outputs: a temporary beside the (symlink-resolved) target, renamed onto it when complete, or with an
// OutputBatch, when every file of the batch is complete; devices, FIFOs and /proc links written in place;
// temporaries removed on error and on SIGINT/SIGTERM/SIGHUP.
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "homap/error.h"
#include "homap/io.h"

namespace homap {
namespace {

std::string error_text() { return std::strerror(errno); }

std::string parent_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool under_proc(const std::string& real_dir) { return real_dir == "/proc" || real_dir.rfind("/proc/", 0) == 0; }

// Where an output really goes. Symbolic links are followed by hand so that the temporary file sits next to
// the final target, and so that /dev/stdout (-> /proc/self/fd/1) is recognized as a stream, not a file.
struct Target {
  std::string path;         // the file to replace (atomic) or open (direct)
  bool direct = false;      // device, FIFO, socket or /proc link: written in place, never replaced
  bool exists = false;
  struct stat st {};
};

Target resolve(const std::string& path) {
  if (path.empty()) throw InputError("output path is empty");
  std::string p = path;
  for (int hop = 0; hop < 40; ++hop) {
    const std::string dir = parent_of(p);
    std::unique_ptr<char, decltype(&std::free)> real(realpath(dir.c_str(), nullptr), &std::free);
    if (!real) {
      throw InputError("cannot write " + path + ": directory '" + dir + "' " +
                       (errno == ENOENT ? std::string("does not exist") : error_text()));
    }
    const std::string real_dir = real.get();
    Target t;
    if (under_proc(real_dir)) {
      t.path = path;
      t.direct = true;
      t.exists = stat(path.c_str(), &t.st) == 0;
      return t;
    }
    t.path = (real_dir == "/" ? "" : real_dir) + "/" + base_of(p);
    if (lstat(t.path.c_str(), &t.st) != 0) {
      if (errno != ENOENT) throw InputError("cannot write " + path + ": " + error_text());
      return t;  // a new file (possibly the target of a dangling link)
    }
    if (S_ISLNK(t.st.st_mode)) {
      std::array<char, PATH_MAX> link{};
      const ssize_t n = readlink(t.path.c_str(), link.data(), link.size() - 1);
      if (n < 0) throw InputError("cannot write " + path + ": " + error_text());
      const std::string to(link.data(), size_t(n));
      p = to.front() == '/' ? to : real_dir + "/" + to;
      continue;
    }
    if (S_ISDIR(t.st.st_mode)) throw InputError("cannot write " + path + ": it is a directory");
    t.exists = true;
    t.direct = !S_ISREG(t.st.st_mode);
    return t;
  }
  throw InputError("cannot write " + path + ": too many levels of symbolic links");
}

// ---- temporaries removed on SIGINT / SIGTERM ---------------------------------------------------------------
// A fixed table (no allocation in the handler); unlink() is async-signal-safe.
constexpr int kSlots = 64;
struct Slot {
  std::atomic<bool> used{false}, ready{false};
  char path[PATH_MAX + 32];
};
Slot slots[kSlots];

extern "C" void remove_temporaries_and_reraise(int signal) {
  for (Slot& s : slots)
    if (s.ready.load()) unlink(s.path);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void install_handlers_once() {
  static const bool installed = [] {
    // Only where nobody else handles the signal (e.g. not over Python's SIGINT handler).
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL && !(old.sa_flags & SA_SIGINFO)) {
        struct sigaction act {};
        act.sa_handler = remove_temporaries_and_reraise;
        sigemptyset(&act.sa_mask);
        sigaction(sig, &act, nullptr);
      }
    }
    return true;
  }();
  (void)installed;
}

}  // namespace

// Named, not anonymous: OutputBatch::Impl (external linkage) holds Temporary objects, and a member whose type has
// internal linkage is an ODR hazard that GCC reports (-Wsubobject-linkage) once this file is not the main file,
// as in a unity batch.
namespace output_files_detail {

class Temporary {
 public:
  explicit Temporary(const std::string& target) : path_(target + ".tmp-XXXXXX") {
    install_handlers_once();
    for (int i = 0; i < kSlots && slot_ < 0; ++i) {
      bool expected = false;
      if (slots[i].used.compare_exchange_strong(expected, true)) slot_ = i;
    }
    const int fd = mkstemp(path_.data());
    if (fd < 0) {
      release();
      throw InputError("cannot write " + target + ": cannot create a temporary file next to it: " + error_text());
    }
    close(fd);
    if (slot_ >= 0 && path_.size() < sizeof slots[slot_].path) {
      std::memcpy(slots[slot_].path, path_.c_str(), path_.size() + 1);
      slots[slot_].ready.store(true);
    }
  }
  ~Temporary() {
    if (!committed_) std::remove(path_.c_str());
    release();
  }
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
  const std::string& path() const { return path_; }
  void committed() { committed_ = true; }

 private:
  void release() {
    if (slot_ < 0) return;
    slots[slot_].ready.store(false);
    slots[slot_].used.store(false);
    slot_ = -1;
  }
  std::string path_;
  int slot_ = -1;
  bool committed_ = false;
};

}  // namespace output_files_detail

namespace {

struct Content {
  const std::string& path;
  const std::function<void(std::ostream&)>& write;
  bool binary;
};

void fill(const std::string& file, const std::string& path, const Content& content) {
  std::ofstream os(file, content.binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
  if (!os) throw InputError("cannot write " + path + ": " + error_text());
  const auto failed = [&] {
    return InputError("cannot write " + path + ": write failed (disk full or file too large?)");
  };
  try {
    content.write(os);
  } catch (...) {
    if (!os) throw failed();  // the writer noticed the failed stream first
    throw;
  }
  os.flush();
  if (!os) throw failed();
}

}  // namespace

void check_output_path(const std::string& path, const std::vector<std::string>& inputs) {
  const Target t = resolve(path);
  if (!t.direct && access(parent_of(t.path).c_str(), W_OK | X_OK) != 0)
    throw InputError("cannot write " + path + ": directory '" + parent_of(t.path) + "' is not writable");
  if (!t.exists) return;
  if (t.direct && access(t.path.c_str(), W_OK) != 0) throw InputError("cannot write " + path + ": " + error_text());
  for (const std::string& input : inputs) {
    struct stat st {};
    if (!input.empty() && stat(input.c_str(), &st) == 0 && st.st_dev == t.st.st_dev && st.st_ino == t.st.st_ino &&
        !t.direct)
      throw InputError("output " + path + " is the input file " + input + "; refusing to overwrite an input");
  }
}

struct OutputBatch::Impl {
  struct Pending {
    std::unique_ptr<output_files_detail::Temporary> temporary;
    std::string target, path;
  };
  struct Stream {
    std::string target, path, content;
    bool binary;
  };
  std::vector<Pending> pending;
  std::vector<Stream> streams;
  Impl* outer = nullptr;
};

namespace {
thread_local OutputBatch::Impl* active_batch = nullptr;
}

OutputBatch::OutputBatch() : impl_(std::make_unique<Impl>()) {
  impl_->outer = active_batch;
  active_batch = impl_.get();
}

OutputBatch::~OutputBatch() {
  if (active_batch == impl_.get()) active_batch = impl_->outer;  // the temporaries' destructors remove them
}

void OutputBatch::commit() {
  if (active_batch != impl_.get()) throw std::logic_error("OutputBatch::commit: not the innermost batch");
  active_batch = impl_->outer;
  // Streams and devices first (they cannot be undone; a FIFO blocks until it has a reader), then the renames.
  for (const Impl::Stream& s : impl_->streams)
    fill(s.target, s.path, {s.path, [&](std::ostream& os) { os << s.content; }, s.binary});
  for (Impl::Pending& p : impl_->pending) {
    if (std::rename(p.temporary->path().c_str(), p.target.c_str()) != 0)
      throw InputError("cannot write " + p.path + ": " + error_text());
    p.temporary->committed();
  }
  impl_->pending.clear();
}

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary) {
  const Target t = resolve(path);
  OutputBatch::Impl* batch = active_batch;
  if (batch)
    for (const auto& p : batch->pending)
      if (p.target == t.path) throw InputError("cannot write " + path + " twice (it is also " + p.path + ")");
  if (t.direct) {
    if (!batch) return fill(t.path, path, {path, write, binary});
    std::ostringstream content;
    write(content);
    batch->streams.push_back({t.path, path, content.str(), binary});
    return;
  }
  auto temporary = std::make_unique<output_files_detail::Temporary>(t.path);
  fill(temporary->path(), path, {path, write, binary});
  // mkstemp creates 0600: keep an existing file's mode, else the usual mode of a new file.
  const mode_t mask = umask(0);
  umask(mask);
  chmod(temporary->path().c_str(), t.exists ? (t.st.st_mode & 07777) : (0666 & ~mask));
  if (batch) {
    batch->pending.push_back({std::move(temporary), t.path, path});
    return;
  }
  if (std::rename(temporary->path().c_str(), t.path.c_str()) != 0)
    throw InputError("cannot write " + path + ": " + error_text());
  temporary->committed();
}

}  // namespace homap
