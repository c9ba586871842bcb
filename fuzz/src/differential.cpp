#include "exactgrasp/fuzz/differential.hpp"

#include "exactgrasp/fast/shadow.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <dirent.h>

#include "exactgrasp/engine/brute_force.hpp"
#include "exactgrasp/engine/engine.hpp"
#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/fast/engines.hpp"
#include "exactgrasp/fuzz/corpus.hpp"

namespace exactgrasp::fuzz {

const char* status_name(Answer::Status s) {
  switch (s) {
    case Answer::Status::ok: return "ok";
    case Answer::Status::failed: return "failed";
    case Answer::Status::timeout: return "timeout";
    case Answer::Status::unparsable: return "unparsable";
  }
  return "?";
}

const WrenchTable& CaseContext::table() {
  if (!table_) table_.emplace(set_);
  return *table_;
}

std::vector<Triple> exact_triples(const WrenchTable& t) {
  std::vector<Triple> out;
  exact_fc_triples(t, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { out.push_back({i, j, k}); });
  return out;
}
std::vector<Pair> exact_pairs(const WrenchTable& t) { return exact_fc_pairs(t); }

EngineFn registry_engine(const EngineEntry& entry, double tolerance) {
  return [&entry, tolerance](CaseContext& c) {
    Answer a;
    EngineInput in(c.set(), tolerance, entry.exact ? &c.table() : nullptr);  // the case's one table
    entry.triples(in, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { a.triples.push_back({i, j, k}); },
                  nullptr);
    a.pairs = entry.fc_pairs(in, nullptr);
    a.has_pairs = true;
    return a;
  };
}

Engines::Engines() {
  for (const EngineEntry& e : engines())
    if (e.exact) add(e.name, registry_engine(e, 0), true);
}

void Engines::add(std::string name, EngineFn run, bool exact) {
  for (auto& d : defs_)
    if (d.name == name) {
      d.run = std::move(run);
      d.exact = exact;
      return;
    }
  defs_.push_back({std::move(name), std::move(run), exact});
}

const EngineDef* Engines::find(std::string_view name) const {
  for (const auto& d : defs_)
    if (d.name == name) return &d;
  return nullptr;
}

std::vector<std::string> Engines::names() const {
  std::vector<std::string> v;
  for (const auto& d : defs_) v.push_back(d.name);
  return v;
}

const Answer& Engines::run(std::string_view name, CaseContext& c) const {
  if (auto it = c.answers.find(name); it != c.answers.end()) return it->second;
  const EngineDef* d = find(name);
  Answer a;
  if (!d) {
    a.status = Answer::Status::failed;
    a.message = "unknown engine";
  } else {
    try {
      a = d->run(c);
    } catch (const std::exception& e) {
      a = Answer{};
      a.status = Answer::Status::failed;
      a.message = std::string("exception: ") + e.what();
    }
  }
  return c.answers.emplace(std::string(name), std::move(a)).first->second;
}

std::vector<PairSpec> parse_pairs(std::string_view spec, const Engines& engines) {
  std::vector<PairSpec> out;
  std::size_t pos = 0;
  while (pos <= spec.size()) {
    std::size_t end = spec.find(',', pos);
    if (end == std::string_view::npos) end = spec.size();
    const std::string_view item = spec.substr(pos, end - pos);
    const std::size_t colon = item.find(':');
    if (colon == std::string_view::npos)
      throw std::invalid_argument("engine pair '" + std::string(item) + "' is not TEST:REFERENCE (e.g. exact:brute)");
    PairSpec p{std::string(item.substr(0, colon)), std::string(item.substr(colon + 1)), false};
    for (const std::string* e : {&p.test, &p.ref})
      if (!engines.find(*e)) {
        std::string known;
        for (const auto& n : engines.names()) known += (known.empty() ? "" : ", ") + n;
        throw std::invalid_argument("unknown engine '" + *e + "' in '" + std::string(item) + "' (known: " + known + ")");
      }
    if (p.test == p.ref) throw std::invalid_argument("engine pair '" + std::string(item) + "' compares an engine with itself");
    const bool te = engines.find(p.test)->exact, re = engines.find(p.ref)->exact;
    p.strict = (te && re) || (p.test == "cmd" && re) || (p.ref == "cmd" && te);
    out.push_back(p);
    pos = end + 1;
  }
  return out;
}

namespace {

template <class T>
void diff_lists(std::vector<T> ref, std::vector<T> test, std::vector<T>& missing, std::vector<T>& extra) {
  std::sort(ref.begin(), ref.end());
  std::sort(test.begin(), test.end());
  std::set_difference(ref.begin(), ref.end(), test.begin(), test.end(), std::back_inserter(missing));
  std::set_difference(test.begin(), test.end(), ref.begin(), ref.end(), std::back_inserter(extra));
}

}  // namespace

Difference compare(const PairSpec& pair, const Engines& engines, CaseContext& c) {
  Difference d;
  const Answer& t = engines.run(pair.test, c);
  const Answer& r = engines.run(pair.ref, c);
  if (t.status != Answer::Status::ok || r.status != Answer::Status::ok) {
    const bool tf = t.status != Answer::Status::ok;
    d.status = tf ? t.status : r.status;
    d.message = (tf ? pair.test : pair.ref) + ": " + (tf ? t.message : r.message);
    return d;
  }
  // A grasp listed twice is a duplicate, not an extra (verify's vocabulary).
  std::vector<Triple> tt = t.triples;
  std::sort(tt.begin(), tt.end());
  for (std::size_t k = 1; k < tt.size(); ++k)
    if (tt[k] == tt[k - 1] && (d.duplicates.empty() || d.duplicates.back() != tt[k])) d.duplicates.push_back(tt[k]);
  tt.erase(std::unique(tt.begin(), tt.end()), tt.end());
  std::vector<Pair> tp = t.pairs;
  std::sort(tp.begin(), tp.end());
  tp.erase(std::unique(tp.begin(), tp.end()), tp.end());
  diff_lists(r.triples, std::move(tt), d.missing, d.extra);
  if (t.has_pairs && r.has_pairs) diff_lists(r.pairs, std::move(tp), d.missing_pairs, d.extra_pairs);
  if (engines.tolerance() && (pair.test == "cmd" || pair.ref == "cmd")) {
    const auto split = [&](auto& all, auto& tolerated) {
      auto keep = all.begin();
      for (auto it = all.begin(); it != all.end(); ++it) {
        if (engines.tolerance()(c.set(), std::span<const std::uint32_t>(it->data(), it->size())))
          tolerated.push_back(*it);
        else
          *keep++ = *it;
      }
      all.erase(keep, all.end());
    };
    split(d.missing, d.tolerated_missing);
    split(d.extra, d.tolerated_extra);
    split(d.missing_pairs, d.tolerated_missing_pairs);
    split(d.extra_pairs, d.tolerated_extra_pairs);
  }
  return d;
}

std::string fast_first_condition(const ContactSet& set, double tolerance) {
  const fast::ShadowReport r = fast::run_shadow(set, tolerance, false);
  if (!r.kept_conditions.empty()) return "fast first condition " + fast::condition_disagreement_text(r.kept_conditions.front());
  if (!r.kept.empty()) return "fast first condition none (first sign: " + fast::disagreement_text(r.kept.front()) + ")";
  return "fast first condition none (no sign disagreed)";
}

// ---- Outside commands ----

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) {
    if (ch == '\'') q += "'\\''";
    else q += ch;
  }
  return q + "'";
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size()) s.replace(pos, from.size(), to);
}

}  // namespace

std::string make_scratch_dir() {
  const char* t = std::getenv("TMPDIR");
  std::string tmpl = std::string(t && *t ? t : "/tmp") + "/exactgrasp-fuzz-XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!::mkdtemp(buf.data())) throw std::runtime_error("cannot create a temporary directory from " + tmpl);
  return std::string(buf.data());
}

void remove_tree(const std::string& dir) {
  if (dir.empty()) return;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (dirent* e = ::readdir(d)) {
      const std::string name = e->d_name;
      if (name == "." || name == "..") continue;
      const std::string path = dir + "/" + name;
      struct stat st {};
      if (::lstat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) remove_tree(path);
      else ::unlink(path.c_str());
    }
    ::closedir(d);
  }
  ::rmdir(dir.c_str());
}

CommandResult run_command(const std::string& command, const ContactSet& set, const std::string& scratch_dir,
                          double timeout_seconds) {
  CommandResult res;
  std::string cmd = command;
  if (cmd.find("{contacts}") != std::string::npos) {
    const std::string path = scratch_dir + "/contacts.json";
    write_file_atomic(path, canonical_json(set));
    replace_all(cmd, "{contacts}", shell_quote(path));
  }
  if (cmd.find("{contacts.txt}") != std::string::npos) {
    const std::string path = scratch_dir + "/contacts.txt";
    write_file_atomic(path, canonical_text(set));
    replace_all(cmd, "{contacts.txt}", shell_quote(path));
  }
  return run_shell(cmd, timeout_seconds);
}

std::string quote_for_shell(const std::string& s) { return shell_quote(s); }

CommandResult run_shell(const std::string& cmd, double timeout_seconds) {
  CommandResult res;
  int out_pipe[2], err_pipe[2];
  if (::pipe(out_pipe) != 0) return res;
  if (::pipe(err_pipe) != 0) {
    ::close(out_pipe[0]), ::close(out_pipe[1]);
    return res;
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (int f : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) ::close(f);
    return res;
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::dup2(out_pipe[1], 1);
    ::dup2(err_pipe[1], 2);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    for (int f : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) ::close(f);
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also from the parent: no race with the kill below
  res.started = true;
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  bool open_out = true, open_err = true;
  char buf[65536];
  while (open_out || open_err) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      res.timed_out = true;
      break;
    }
    fds[0].fd = open_out ? out_pipe[0] : -1;
    fds[1].fd = open_err ? err_pipe[0] : -1;
    const int r = ::poll(fds, 2, static_cast<int>(std::min<long long>(left, 1000)));
    if (r < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t got = ::read(fds[k].fd, buf, sizeof buf);
      if (got <= 0) {
        (k == 0 ? open_out : open_err) = false;
        continue;
      }
      std::string& dst = k == 0 ? res.out : res.err;
      const std::size_t cap = k == 0 ? (std::size_t{64} << 20) : 4096;
      if (dst.size() < cap) dst.append(buf, std::min(static_cast<std::size_t>(got), cap - dst.size()));
    }
  }
  if (res.timed_out) ::kill(-pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ::close(out_pipe[0]);
  ::close(err_pipe[0]);
  if (WIFEXITED(status)) res.exit_status = WEXITSTATUS(status);
  else if (WIFSIGNALED(status)) res.exit_status = 128 + WTERMSIG(status);
  return res;
}

}  // namespace exactgrasp::fuzz
