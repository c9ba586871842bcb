// Helpers for the command-line tests (tests/test_cli*.cpp): run build/exactgrasp as a child
// process with a timeout, in a fresh temporary directory, and capture everything it does.
//
// A hang is a bug: run() kills a child that outlives its timeout and reports timed_out. A death
// by signal is a crash. In a sanitizer build a sanitizer report is a crash too: the child gets
// exitcode=86 appended to ASAN_OPTIONS/UBSAN_OPTIONS/LSAN_OPTIONS, and check_clean() also looks
// for sanitizer reports on stderr.
#pragma once
#include <doctest/doctest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/exact/rational.hpp"

extern char** environ;

namespace cli_test {

namespace fs = std::filesystem;

// ---- build flavour -------------------------------------------------------------------------

inline bool sanitized() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
  return true;
#else
  return std::getenv("EXACTGRASP_SANITIZED") != nullptr;
#endif
#else
  return std::getenv("EXACTGRASP_SANITIZED") != nullptr;
#endif
}

// A run that should take milliseconds gets this long before it counts as a hang.
inline double default_timeout() { return sanitized() ? 15.0 : 5.0; }

// The exit status a sanitizer report produces in the child (see the header comment).
inline constexpr int kSanitizerExit = 86;

// ---- files ---------------------------------------------------------------------------------

inline std::string source_dir() { return EXACTGRASP_SOURCE_DIR; }
inline std::string binary() { return EXACTGRASP_BINARY; }
inline std::string data(const std::string& rel) { return source_dir() + "/tests/data/" + rel; }

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("test: cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("test: cannot write " + p.string());
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    out.push_back(text.substr(pos, eol - pos));
    pos = eol + 1;
  }
  return out;
}

inline std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

inline bool contains(const std::string& hay, const std::string& needle) {
  return hay.find(needle) != std::string::npos;
}

// A checker's output without what its verdict is about (the last line "about triples of N
// contacts, sha256 X" of `check`, the " (about ...)" of the complete/incomplete verdict): the
// tests that compare the rest exactly; the about text has tests of its own (test_proof).
inline std::string no_about(std::string out) {
  std::string r;
  std::size_t at = 0;
  while (at < out.size()) {
    std::size_t end = out.find('\n', at);
    if (end == std::string::npos) end = out.size();
    std::string line = out.substr(at, end - at);
    at = end + 1;
    if (line.rfind("about ", 0) == 0) continue;
    const auto p = line.find(" (about ");
    if (p != std::string::npos && line.back() == ')') line.erase(p);
    r += line + "\n";
  }
  return r;
}

inline bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// A fresh directory under $TMPDIR (or /tmp), removed with everything in it when destroyed.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string templ = std::string(base && *base ? base : "/tmp") + "/exactgrasp-cli-XXXXXX";
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    if (!::mkdtemp(buf.data())) throw std::runtime_error("test: mkdtemp failed");
    path_ = buf.data();
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  // Writes `text` to `name` in the directory and returns `name` (relative: runs happen here).
  std::string write(const std::string& name, const std::string& text) const {
    spit(path_ / name, text);
    return name;
  }
  // Copies a fixture from tests/data into the directory under `name`.
  std::string copy(const std::string& fixture, const std::string& name) const {
    return write(name, slurp(data(fixture)));
  }
  std::string read(const std::string& name) const { return slurp(path_ / name); }
  bool exists(const std::string& name) const { return fs::exists(path_ / name); }
  // The names of the directory's entries, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  fs::path path_;
};

// ---- running the binary --------------------------------------------------------------------

struct Result {
  int status = -1;        // exit status if exited normally
  int signal = 0;         // the signal that killed it, if any (a crash, or our kill on timeout)
  bool timed_out = false;
  std::string out, err;
  double seconds = 0;
  std::string command;    // for messages

  bool exited() const { return !timed_out && signal == 0 && status >= 0; }
};

inline std::ostream& operator<<(std::ostream& os, const Result& r) {
  os << "`" << r.command << "`: ";
  if (r.timed_out) os << "TIMED OUT after " << r.seconds << " s";
  else if (r.signal) os << "killed by signal " << r.signal << " (" << strsignal(r.signal) << ")";
  else os << "exit " << r.status;
  auto excerpt = [](const std::string& s) { return s.size() > 2000 ? s.substr(0, 2000) + "..." : s; };
  os << "\n--- stdout ---\n" << excerpt(r.out) << "\n--- stderr ---\n" << excerpt(r.err);
  return os;
}

namespace detail {
inline std::vector<std::string> child_environment() {
  std::vector<std::string> env;
  bool seen_asan = false, seen_ubsan = false, seen_lsan = false;
  for (char** e = environ; *e; ++e) {
    std::string kv = *e;
    auto patch = [&](const char* var, bool& seen) {
      const std::string prefix = std::string(var) + "=";
      if (!starts_with(kv, prefix)) return;
      seen = true;
      kv += (kv.size() > prefix.size() ? ":" : "") + std::string("exitcode=86");
    };
    patch("ASAN_OPTIONS", seen_asan);
    patch("UBSAN_OPTIONS", seen_ubsan);
    patch("LSAN_OPTIONS", seen_lsan);
    env.push_back(kv);
  }
  if (!seen_asan) env.push_back("ASAN_OPTIONS=exitcode=86");
  if (!seen_ubsan) env.push_back("UBSAN_OPTIONS=exitcode=86");
  if (!seen_lsan) env.push_back("LSAN_OPTIONS=exitcode=86");
  return env;
}
}  // namespace detail

// Runs build/exactgrasp with `args` in directory `cwd`, stdin from /dev/null; stdout is captured,
// or if `stdout_file` is given goes to that file (opened for writing, e.g. "/dev/full").
// `program` (default build/exactgrasp) is another executable to run the same way.
inline Result run_in(const fs::path& cwd, const std::vector<std::string>& args, double timeout,
                     const std::string& stdout_file, const std::string& program = std::string()) {
  Result r;
  r.command = program.empty() ? "exactgrasp" : fs::path(program).filename().string();
  for (const auto& a : args) r.command += " " + (a.size() > 60 ? a.substr(0, 60) + "..." : a);

  std::vector<std::string> argv_s{program.empty() ? binary() : program};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_s = detail::child_environment();
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  const std::string dir = cwd.string();

  int out_pipe[2], err_pipe[2];
  if (::pipe(out_pipe) != 0 || ::pipe(err_pipe) != 0) throw std::runtime_error("test: pipe failed");
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("test: fork failed");
  if (pid == 0) {
    // Child: only async-signal-safe calls from here on.
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    if (stdout_file.empty()) {
      ::dup2(out_pipe[1], 1);
    } else {
      const int fd = ::open(stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0) ::_exit(126);
      ::dup2(fd, 1);
      ::close(fd);
    }
    ::dup2(err_pipe[1], 2);
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    ::close(err_pipe[0]);
    ::close(err_pipe[1]);
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  const auto deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(timeout));
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open_fds = 2;
  constexpr std::size_t kCap = std::size_t{64} << 20;  // keep at most 64 MB of each stream
  char buf[65536];
  while (open_fds > 0) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      r.timed_out = true;
      break;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count();
    const int n = ::poll(fds, 2, static_cast<int>(std::min<long long>(left + 1, 1000)));
    if (n < 0 && errno != EINTR) break;
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t got = ::read(fds[k].fd, buf, sizeof buf);
      if (got > 0) {
        if (sinks[k]->size() < kCap) sinks[k]->append(buf, static_cast<std::size_t>(got));
      } else if (got == 0 || errno != EINTR) {
        ::close(fds[k].fd);
        fds[k].fd = -1;
        --open_fds;
      }
    }
  }
  int wstatus = 0;
  if (r.timed_out) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &wstatus, 0);
  } else {
    // Both pipes closed: the child is exiting; still, never wait forever on it.
    while (true) {
      const pid_t w = ::waitpid(pid, &wstatus, WNOHANG);
      if (w == pid) break;
      if (w < 0 && errno != EINTR) break;
      if (std::chrono::steady_clock::now() >= deadline) {
        r.timed_out = true;
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &wstatus, 0);
        break;
      }
      ::usleep(1000);
    }
  }
  for (auto& f : fds)
    if (f.fd >= 0) ::close(f.fd);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r.timed_out) {
    if (WIFEXITED(wstatus)) r.status = WEXITSTATUS(wstatus);
    else if (WIFSIGNALED(wstatus)) r.signal = WTERMSIG(wstatus);
  }
  return r;
}

inline Result run_in(const fs::path& cwd, const std::vector<std::string>& args,
                     double timeout = default_timeout()) {
  return run_in(cwd, args, timeout, std::string());
}

inline Result run_in(const TempDir& dir, const std::vector<std::string>& args,
                     double timeout = default_timeout()) {
  return run_in(dir.path(), args, timeout, std::string());
}

// A run ended by itself, in time, with no crash and no sanitizer report.
inline bool clean(const Result& r) {
  return r.exited() && r.status != kSanitizerExit && r.status != 126 && r.status != 127 &&
         !contains(r.err, "Sanitizer") && !contains(r.err, "runtime error:");
}

#define CLI_REQUIRE_CLEAN(r) REQUIRE_MESSAGE(::cli_test::clean(r), r)
#define CLI_CHECK_STATUS(r, s)             \
  do {                                     \
    CLI_REQUIRE_CLEAN(r);                  \
    CHECK_MESSAGE((r).status == (s), r);   \
  } while (0)

// ---- an independent force-closure test -----------------------------------------------------
//
// Written here from the definition, sharing nothing with exact/ but the Contact data type (the
// positions and friction-cone edges as read): a grasp is FC iff its boundary wrenches
// w = (f_x, f_y, p_x f_y - p_y f_x) positively span R^3. Finite W fails to do so iff some v != 0
// has v.w >= 0 for all w in W; if W spans R^3 such a v can be taken on an extreme ray of the dual
// cone, i.e. orthogonal to two independent wrenches of W: v = +-(a x b). So: not FC iff rank < 3,
// or some a x b != 0 has all v.w >= 0 or all <= 0.
namespace independent {

using exactgrasp::Q;
struct W3 {
  Q x, y, t;
};

inline W3 wrench(const exactgrasp::Vec2& f, const exactgrasp::Vec2& p) {
  return {f.x, f.y, p.x * f.y - p.y * f.x};
}

inline bool positively_spans(const std::vector<W3>& w) {
  bool rank3 = false;
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = a + 1; b < w.size(); ++b) {
      const W3 v{w[a].y * w[b].t - w[a].t * w[b].y, w[a].t * w[b].x - w[a].x * w[b].t,
                 w[a].x * w[b].y - w[a].y * w[b].x};
      if (sgn(v.x) == 0 && sgn(v.y) == 0 && sgn(v.t) == 0) continue;
      bool pos = false, neg = false;
      for (const auto& u : w) {
        const int s = sgn(Q(v.x * u.x + v.y * u.y + v.t * u.t));
        pos |= s > 0;
        neg |= s < 0;
      }
      if (!pos || !neg) return false;  // a separating plane through a and b
      rank3 = true;                    // some wrench is off the plane of a and b
    }
  return rank3;
}

inline bool fc(const exactgrasp::ContactSet& set, const std::vector<std::uint32_t>& grasp) {
  std::vector<W3> w;
  for (auto c : grasp) {
    const auto& k = set.contacts[c];
    w.push_back(wrench(k.left, k.p));
    w.push_back(wrench(k.right, k.p));
  }
  return positively_spans(w);
}

// The canonical grasp list (formats.md) of all FC triples, or with pairs=true all FC pairs.
inline std::string canonical_list(const exactgrasp::ContactSet& set, bool pairs) {
  std::string out;
  const auto n = static_cast<std::uint32_t>(set.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) {
      if (pairs) {
        if (fc(set, {i, j})) out += std::to_string(i) + " " + std::to_string(j) + "\n";
        continue;
      }
      for (std::uint32_t k = j + 1; k < n; ++k)
        if (fc(set, {i, j, k}))
          out += std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(k) + "\n";
    }
  return out;
}

}  // namespace independent

// Whether `text` is a canonical grasp list of `arity`-tuples of indices < n: ascending within a
// line, lines strictly increasing (so no duplicates), "\n" endings, nothing else.
inline bool is_canonical_list(const std::string& text, std::size_t arity, std::size_t n) {
  if (!text.empty() && text.back() != '\n') return false;
  std::vector<std::uint64_t> prev;
  for (const auto& line : lines_of(text)) {
    std::vector<std::uint64_t> g;
    std::size_t pos = 0;
    while (pos <= line.size()) {
      std::size_t sp = line.find(' ', pos);
      if (sp == std::string::npos) sp = line.size();
      const std::string f = line.substr(pos, sp - pos);
      if (f.empty() || f.size() > 9 || f.find_first_not_of("0123456789") != std::string::npos)
        return false;
      if (f.size() > 1 && f[0] == '0') return false;
      g.push_back(std::stoull(f));
      pos = sp + 1;
    }
    if (g.size() != arity) return false;
    for (std::size_t k = 0; k < g.size(); ++k) {
      if (g[k] >= n) return false;
      if (k && g[k - 1] >= g[k]) return false;
    }
    if (!prev.empty() && !(prev < g)) return false;
    prev = g;
  }
  return true;
}

}  // namespace cli_test
