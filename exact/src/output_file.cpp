#include "exactgrasp/exact/output_file.hpp"

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <pthread.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace exactgrasp {
namespace {

constexpr std::size_t kBuffer = std::size_t{1} << 16;

// The process's umask, read once at start-up (before any thread runs): umask() can only be read
// by setting it.
const mode_t g_umask = [] {
  const mode_t m = ::umask(022);
  ::umask(m);
  return m;
}();

// ---- temporaries to remove on SIGINT/SIGTERM: fixed storage, async-signal-safe to read ----
constexpr int kSlots = 64;
constexpr std::size_t kSlotPath = 4096;
char g_slot_path[kSlots][kSlotPath];
std::atomic<int> g_slot_state[kSlots];  // 0 free, 1 being filled, 2 holds a live temporary

int register_temporary(const std::string& path) {
  if (path.size() >= kSlotPath) return -1;
  for (int k = 0; k < kSlots; ++k) {
    int expected = 0;
    if (!g_slot_state[k].compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_slot_path[k], path.c_str(), path.size() + 1);
    g_slot_state[k].store(2);
    return k;
  }
  return -1;  // full: this temporary survives a signal (as under SIGKILL)
}

void unregister_temporary(int slot) {
  if (slot >= 0) g_slot_state[slot].store(0);
}

extern "C" void remove_temporaries_and_die(int sig) {
  for (int k = 0; k < kSlots; ++k)
    if (g_slot_state[k].load() == 2) ::unlink(g_slot_path[k]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);  // delivered when this handler returns: the process ends by `sig`
}

std::string dir_of(const std::string& p) {  // with its trailing '/', or "" for the current one
  const auto slash = p.rfind('/');
  return slash == std::string::npos ? std::string() : p.substr(0, slash + 1);
}

// The final target of a chain of symbolic links (the path itself if it is none, or missing).
std::string resolve_links(const std::string& path) {
  std::string p = path;
  for (int hop = 0; hop < 40; ++hop) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::vector<char> buf(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : PATH_MAX) + 1);
    const ssize_t n = ::readlink(p.c_str(), buf.data(), buf.size());
    if (n < 0 || static_cast<std::size_t>(n) >= buf.size()) return p;  // let open() say why
    const std::string t(buf.data(), static_cast<std::size_t>(n));
    p = !t.empty() && t[0] == '/' ? t : dir_of(p) + t;
  }
  errno = ELOOP;
  throw OutputError(write_error_message(path, ELOOP));
}

// The descriptor a name of the process's own streams stands for, or -1.
int own_descriptor(const std::string& p) {
  if (p == "/dev/stdout") return 1;
  if (p == "/dev/stderr") return 2;
  for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    const std::size_t len = std::strlen(prefix);
    if (p.compare(0, len, prefix) != 0 || p.size() == len || p.size() > len + 6) continue;
    if (p.find_first_not_of("0123456789", len) != std::string::npos) continue;
    return std::atoi(p.c_str() + len);
  }
  return -1;
}

// `name` cut to at most `max` bytes, not inside a UTF-8 sequence.
std::string cut(const std::string& name, std::size_t max) {
  if (name.size() <= max) return name;
  std::size_t n = max;
  while (n > 0 && (static_cast<unsigned char>(name[n]) & 0xC0U) == 0x80U) --n;
  return name.substr(0, n);
}

}  // namespace

std::string write_error_message(const std::string& path, int err) {
  return "cannot write '" + path + "': " + std::strerror(err);
}

void check_stream(std::ostream& os) {
  if (os) return;
  if (auto* b = dynamic_cast<FdStreamBuf*>(os.rdbuf()); b && b->error()) {
    throw OutputError(b->name() == "standard output" ? "cannot write standard output: " + std::string(std::strerror(b->error()))
                                                     : write_error_message(b->name(), b->error()));
  }
  throw OutputError("cannot write the output");
}

// ---- FdStreamBuf -----------------------------------------------------------------------------

FdStreamBuf::FdStreamBuf(int fd, std::string name, bool pipe_signals)
    : fd_(fd), name_(std::move(name)), pipe_signals_(pipe_signals), buf_(new char[kBuffer]) {
  setp(buf_.get(), buf_.get() + kBuffer);
}

FdStreamBuf::~FdStreamBuf() = default;  // the owner flushes (and reports) before this

bool FdStreamBuf::write_out(const char* p, std::size_t n) {
  if (error_) return false;
  while (n > 0) {
    const ssize_t w = ::write(fd_, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      if (errno == EPIPE && pipe_signals_) {  // the reader went away (`| head -1`): end as SIGPIPE
        std::signal(SIGPIPE, SIG_DFL);
        std::raise(SIGPIPE);
        ::_exit(128 + SIGPIPE);
      }
      error_ = errno;
      return false;
    }
    if (w == 0) {
      error_ = EIO;
      return false;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool FdStreamBuf::flush_all() {
  const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
  setp(buf_.get(), buf_.get() + kBuffer);
  return write_out(buf_.get(), n) && !error_;
}

FdStreamBuf::int_type FdStreamBuf::overflow(int_type ch) {
  if (!flush_all()) return traits_type::eof();
  if (!traits_type::eq_int_type(ch, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(ch);
    pbump(1);
  }
  return traits_type::not_eof(ch);
}

int FdStreamBuf::sync() { return flush_all() ? 0 : -1; }

FdStreamBuf::pos_type FdStreamBuf::seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) {
  if (!flush_all()) return pos_type(off_type(-1));
  const int whence = dir == std::ios_base::beg ? SEEK_SET : dir == std::ios_base::cur ? SEEK_CUR : SEEK_END;
  const off_t at = ::lseek(fd_, static_cast<off_t>(off), whence);
  return at < 0 ? pos_type(off_type(-1)) : pos_type(static_cast<off_type>(at));
}

FdStreamBuf::pos_type FdStreamBuf::seekpos(pos_type pos, std::ios_base::openmode mode) {
  return seekoff(off_type(pos), std::ios_base::beg, mode);
}

std::streamsize FdStreamBuf::xsputn(const char* s, std::streamsize n) {
  const auto count = static_cast<std::size_t>(n);
  const auto room = static_cast<std::size_t>(epptr() - pptr());
  if (count <= room) {
    std::memcpy(pptr(), s, count);
    pbump(static_cast<int>(count));
    return n;
  }
  if (!flush_all()) return 0;
  if (count >= kBuffer) return write_out(s, count) ? n : 0;
  std::memcpy(pptr(), s, count);
  pbump(static_cast<int>(count));
  return n;
}

// ---- OutputFile ------------------------------------------------------------------------------

OutputFile::OutputFile(std::string path) : path_(std::move(path)), os_(nullptr) {
  if (path_.empty()) throw OutputError("cannot write '': empty file name");
  const int own = own_descriptor(path_);
  if (own >= 0) {
    fd_ = ::fcntl(own, F_DUPFD_CLOEXEC, 3);  // shares the stream's offset and flags (append)
    if (fd_ < 0) fail("cannot write", errno);
    through_ = true;
  } else {
    struct stat st {};
    if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
      if (S_ISDIR(st.st_mode)) fail("cannot write", EISDIR);
      fd_ = ::open(path_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);  // a device, FIFO, socket
      if (fd_ < 0) fail("cannot write", errno);
      through_ = true;
    }
  }
  if (!through_) {
    target_ = resolve_links(path_);
    struct stat st {};
    exists_ = ::stat(target_.c_str(), &st) == 0;
    if (exists_) {
      // The shell's `>` would open it for writing: a file the user may not write (a root-owned
      // 444 file in a directory the user may write) is refused, not replaced (and taken over).
      const int probe = ::open(target_.c_str(), O_WRONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);  // no O_TRUNC
      if (probe < 0) fail("cannot write", errno);
      ::close(probe);
      mode_ = st.st_mode & 07777;
      uid_ = st.st_uid;
      gid_ = st.st_gid;
    } else {
      mode_ = 0666 & ~g_umask;
    }
    const std::string dir = dir_of(target_);
    const std::string base = target_.substr(dir.size());
    if (base.empty() || base == "." || base == "..") fail("cannot write", EISDIR);
    long name_max = ::pathconf(dir.empty() ? "." : dir.c_str(), _PC_NAME_MAX);
    if (name_max <= 0) name_max = NAME_MAX;
    const std::string suffix = "." + std::to_string(::getpid()) + ".tmp-XXXXXX";
    std::string templ = dir + "." + cut(base, static_cast<std::size_t>(name_max) - suffix.size() - 1) + suffix;
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    // SIGINT and SIGTERM are held back from this thread while the temporary is created and
    // registered: a signal between the two would leave it behind (seen under ThreadSanitizer,
    // which delivers a pending signal as the open() returns).
    sigset_t hold, before;
    sigemptyset(&hold);
    sigaddset(&hold, SIGINT);
    sigaddset(&hold, SIGTERM);
    ::pthread_sigmask(SIG_BLOCK, &hold, &before);
    fd_ = ::mkostemp(buf.data(), O_CLOEXEC);
    const int err = errno;
    if (fd_ >= 0) {
      tmp_ = buf.data();
      slot_ = register_temporary(tmp_);
    }
    ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
    if (fd_ < 0) {
      throw OutputError("cannot write '" + path_ + "': cannot create a temporary file in '" +
                        (dir.empty() ? std::string(".") : dir) + "': " + std::strerror(err));
    }
  }
  buf_ = new FdStreamBuf(fd_, path_, own == 1);
  os_.rdbuf(buf_);
}

void OutputFile::fail(const std::string& what, int err) {
  throw OutputError(what + " '" + path_ + "': " + std::strerror(err));
}

OutputFile::~OutputFile() {
  if (!committed_) {
    if (fd_ >= 0) ::close(fd_);
    if (!tmp_.empty()) ::unlink(tmp_.c_str());
    unregister_temporary(slot_);
  }
  delete buf_;
}

void OutputFile::commit() {
  if (committed_) return;
  // On failure the destructor removes the temporary; the target is untouched.
  const auto failure = [&](int err) { fail("cannot write", err); };
  if (!buf_->flush_all()) failure(buf_->error());
  if (!through_) {
    if (::fchmod(fd_, static_cast<mode_t>(mode_)) != 0) failure(errno);
    if (exists_ && (uid_ != ::geteuid() || gid_ != ::getegid()))
      if (::fchown(fd_, static_cast<uid_t>(uid_), static_cast<gid_t>(gid_)) != 0) {
        // Not permitted (not root): the file becomes ours, as with any editor.
      }
    if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) failure(errno);
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0 && errno != EINTR) failure(errno);
  if (!through_) {
    if (::rename(tmp_.c_str(), target_.c_str()) != 0) failure(errno);
    unregister_temporary(slot_);
    slot_ = -1;
  }
  committed_ = true;
}

void write_file_atomic(const std::string& path, std::string_view bytes) {
  OutputFile f(path);
  f.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  f.commit();
}

void install_output_signal_cleanup() {
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction sa {};
    sa.sa_handler = remove_temporaries_and_die;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    ::sigaction(sig, &sa, nullptr);
  }
}

bool is_output_temporary(std::string_view name) {
  // ".NAME.PID.tmp-XXXXXX"
  if (name.size() < 14 || name[0] != '.') return false;
  const auto t = name.rfind(".tmp-");
  if (t == std::string_view::npos || name.size() - t != 11) return false;
  const auto dot = name.rfind('.', t - 1);
  if (dot == std::string_view::npos || dot == 0 || dot + 1 >= t) return false;
  for (std::size_t k = dot + 1; k < t; ++k)
    if (name[k] < '0' || name[k] > '9') return false;
  return true;
}

std::size_t remove_stale_temporaries(const std::string& dir) {
  std::size_t removed = 0;
  DIR* d = ::opendir(dir.c_str());
  if (!d) return 0;
  std::vector<std::string> stale;
  while (dirent* e = ::readdir(d)) {
    const std::string_view name = e->d_name;
    if (!is_output_temporary(name)) continue;
    const auto t = name.rfind(".tmp-");
    const auto dot = name.rfind('.', t - 1);
    const long pid = std::strtol(std::string(name.substr(dot + 1, t - dot - 1)).c_str(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM) continue;  // still running
    stale.emplace_back(name);
  }
  ::closedir(d);
  for (const auto& name : stale)
    if (::unlink((dir + "/" + name).c_str()) == 0) ++removed;
  return removed;
}

}  // namespace exactgrasp
