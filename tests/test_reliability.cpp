// docs/reliability.md's promises, each a reproducer of issue 16: output files (write-through to
// devices and FIFOs, symbolic links, modes, long names, write errors, signals), bounded input,
// fuzz campaigns killed and resumed.
#include <doctest/doctest.h>

#include <sys/resource.h>
#include <sys/sysmacros.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <set>
#include <thread>

#include "cli_support.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/output_file.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fast/double_range.hpp"
#include "exactgrasp/verify/grasp_list.hpp"
#include "exactgrasp/verify/report_reader.hpp"
#include "exactgrasp/verify/verify.hpp"

using namespace cli_test;

namespace {

std::string contacts(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pos(-100, 100), dir(-9, 9);
  std::string s;
  for (int k = 0; k < n; ++k) {
    int nx = dir(rng), ny = dir(rng);
    if (nx == 0 && ny == 0) nx = 1;
    s += std::to_string(pos(rng)) + " " + std::to_string(pos(rng)) + " " + std::to_string(nx) + " " +
         std::to_string(ny) + " 1/2\n";
  }
  return s;
}

// exactgrasp started in the background (stdout/stderr to files in `dir`); kill() and wait().
struct Child {
  pid_t pid = -1;
  Child(const TempDir& dir, const std::vector<std::string>& args) {
    std::vector<std::string> a{binary()};
    a.insert(a.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& x : a) argv.push_back(x.data());
    argv.push_back(nullptr);
    const std::string cwd = dir.path().string();
    pid = ::fork();
    if (pid == 0) {
      if (::chdir(cwd.c_str()) != 0) ::_exit(126);
      const int out = ::open("child.out", O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open("child.err", O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int in = ::open("/dev/null", O_RDONLY);
      ::dup2(in, 0);
      ::dup2(out, 1);
      ::dup2(err, 2);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  // The wait status.
  int wait() {
    int st = 0;
    ::waitpid(pid, &st, 0);
    return st;
  }
};

bool has_line(const std::string& out, const std::string& line) {
  for (const auto& l : lines_of(out))
    if (l == line) return true;
  return false;
}

std::vector<std::string> temporaries(const TempDir& dir, const std::string& sub = "") {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir.path() / sub))
    if (contains(e.path().filename().string(), ".tmp-")) out.push_back(e.path().filename().string());
  return out;
}

}  // namespace

// A shell pipeline (bash, $E = build/exactgrasp) in `dir`; stdout and stderr captured through a
// pipe (no file-size limit applies to it).
namespace {
Result run_bash(const TempDir& dir, const std::string& script, double timeout = 20) {
  const std::string path = dir / "script.sh";
  spit(path, "E=" + binary() + "\n" + script + "\n");
  Result r;
  r.command = "bash -c '" + script + "'";
  const std::string cmd = "cd '" + dir.path().string() + "' && timeout " + std::to_string(static_cast<int>(timeout)) +
                          " bash script.sh 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  std::size_t got;
  while ((got = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, got);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}
}  // namespace

TEST_SUITE("output files") {
  TEST_CASE("-o on a FIFO writes through; the FIFO stays") {
    TempDir d;
    d.write("c.txt", contacts(30, 1));
    REQUIRE(::mkfifo((d / "fifo").c_str(), 0600) == 0);
    std::string got;
    std::thread reader([&] { got = slurp(d / "fifo"); });
    const Result r = run_in(d, {"enumerate", "c.txt", "-o", "fifo"});
    reader.join();
    CLI_CHECK_STATUS(r, 0);
    const Result plain = run_in(d, {"enumerate", "c.txt"});
    CHECK(got == plain.out);
    CHECK(!got.empty());
    struct stat st {};
    REQUIRE(::lstat((d / "fifo").c_str(), &st) == 0);
    CHECK(S_ISFIFO(st.st_mode));
    CHECK(temporaries(d).empty());
  }

  TEST_CASE("-o on a device node writes through (mknod c 1 3 stays a device)") {
    TempDir d;
    d.write("c.txt", contacts(8, 2));
    if (::mknod((d / "mynull").c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
      MESSAGE("mknod not permitted here (not root): skipped");
      return;
    }
    for (const char* cmd : {"enumerate", "certify"}) {
      const Result r = run_in(d, {cmd, "c.txt", "-o", "mynull"});
      CLI_CHECK_STATUS(r, 0);
      struct stat st {};
      REQUIRE(::lstat((d / "mynull").c_str(), &st) == 0);
      CHECK(S_ISCHR(st.st_mode));
    }
    CHECK(temporaries(d).empty());
  }

  TEST_CASE("-o /dev/stdout writes to the standard output") {
    TempDir d;
    d.write("c.txt", contacts(8, 3));
    const Result a = run_in(d, {"enumerate", "c.txt", "-o", "/dev/stdout"});
    const Result b = run_in(d, {"enumerate", "c.txt"});
    CLI_CHECK_STATUS(a, 0);
    CHECK(a.out == b.out);
    CHECK(!a.out.empty());
  }

  TEST_CASE("-o through a symbolic link replaces the target atomically, keeps the link and the mode") {
    TempDir d;
    d.write("c.txt", contacts(8, 4));
    d.write("real", "old\n");
    REQUIRE(::chmod((d / "real").c_str(), 0600) == 0);
    fs::create_symlink("real", d.path() / "link");
    fs::create_symlink("link", d.path() / "link2");  // a chain
    const Result r = run_in(d, {"enumerate", "c.txt", "-o", "link2"});
    CLI_CHECK_STATUS(r, 0);
    CHECK(fs::is_symlink(d.path() / "link"));
    CHECK(fs::is_symlink(d.path() / "link2"));
    CHECK(d.read("real") == run_in(d, {"enumerate", "c.txt"}).out);
    struct stat st {};
    REQUIRE(::stat((d / "real").c_str(), &st) == 0);
    CHECK((st.st_mode & 07777) == 0600);
    CHECK(temporaries(d).empty());
  }

  TEST_CASE("the replaced file's mode is kept; a new file gets 0666 less the umask") {
    TempDir d;
    d.write("c.txt", contacts(8, 5));
    d.write("out", "x\n");
    REQUIRE(::chmod((d / "out").c_str(), 0640) == 0);
    CLI_CHECK_STATUS(run_in(d, {"enumerate", "c.txt", "-o", "out"}), 0);
    struct stat st {};
    REQUIRE(::stat((d / "out").c_str(), &st) == 0);
    CHECK((st.st_mode & 07777) == 0640);
    const mode_t um = ::umask(022);
    ::umask(um);
    CLI_CHECK_STATUS(run_in(d, {"enumerate", "c.txt", "-o", "new"}), 0);
    REQUIRE(::stat((d / "new").c_str(), &st) == 0);
    CHECK((st.st_mode & 07777) == (0666 & ~um));
  }

  TEST_CASE("a name of 250 or 255 bytes is written (the temporary's name stays within NAME_MAX)") {
    TempDir d;
    d.write("c.txt", contacts(8, 6));
    for (std::size_t len : {250u, 255u}) {
      const std::string name(len, 'a');
      const Result r = run_in(d, {"enumerate", "c.txt", "-o", name});
      CLI_CHECK_STATUS(r, 0);
      CHECK(d.exists(name));
      fs::remove(d.path() / name);
    }
    CHECK(temporaries(d).empty());
  }

  TEST_CASE("the temporary: mkstemp-made, private, in the target's directory, within NAME_MAX") {
    TempDir d;
    const std::string target = d / std::string(255, 'b');
    {
      exactgrasp::OutputFile f(target);
      f.stream() << "hello\n";
      const auto tmps = temporaries(d);
      REQUIRE(tmps.size() == 1);
      CHECK(tmps[0].size() <= 255);
      CHECK(exactgrasp::is_output_temporary(tmps[0]));
      struct stat st {};
      REQUIRE(::lstat((d.path() / tmps[0]).c_str(), &st) == 0);
      CHECK(S_ISREG(st.st_mode));
      CHECK((st.st_mode & 0077) == 0);  // nobody else can read it while it is written
      CHECK(!fs::exists(target));       // the target appears only on commit
      f.commit();
    }
    CHECK(slurp(target) == "hello\n");
    CHECK(temporaries(d).empty());
    {  // uncommitted: removed, target untouched
      exactgrasp::OutputFile f(target);
      f.stream() << "other\n";
    }
    CHECK(slurp(target) == "hello\n");
    CHECK(temporaries(d).empty());
  }

  TEST_CASE("write errors: the reason, exit 2, no usage hint, no partial file") {
    TempDir d;
    d.write("c.txt", contacts(8, 7));
    const Result full = run_in(d.path(), {"enumerate", "c.txt"}, default_timeout(), "/dev/full");
    CLI_CHECK_STATUS(full, 2);
    CHECK(contains(full.err, "cannot write standard output: No space left on device"));
    CHECK(!contains(full.err, "--help"));
    const Result help = run_in(d.path(), {"enumerate", "--help"}, default_timeout(), "/dev/full");
    CLI_CHECK_STATUS(help, 2);
    CHECK(contains(help.err, "No space left on device"));
    const Result overview = run_in(d.path(), {"--help"}, default_timeout(), "/dev/full");
    CLI_CHECK_STATUS(overview, 2);
    const Result nodir = run_in(d, {"enumerate", "c.txt", "-o", "no/such/dir/out"});
    CLI_CHECK_STATUS(nodir, 2);
    CHECK(contains(nodir.err, "No such file or directory"));
    CHECK(!contains(nodir.err, "--help"));
    fs::create_directory(d.path() / "adir");
    const Result isdir = run_in(d, {"enumerate", "c.txt", "-o", "adir"});
    CLI_CHECK_STATUS(isdir, 2);
    CHECK(contains(isdir.err, "Is a directory"));
    const Result cert = run_in(d, {"certify", "c.txt", "-o", "no/such/dir/out"});
    CLI_CHECK_STATUS(cert, 2);
    CHECK(contains(cert.err, "No such file or directory"));
  }

  TEST_CASE("ulimit -f: 'File too large', exit 2, the target absent, no temporary") {
    TempDir d;
    d.write("c.txt", contacts(60, 8));
    const Result r = run_bash(d, "ulimit -f 4; \"$E\" enumerate c.txt -o out; echo status=$?");
    CHECK_MESSAGE(contains(r.out, "File too large"), r.out);
    CHECK_MESSAGE(contains(r.out, "status=2"), r.out);
    CHECK(!d.exists("out"));
    CHECK(temporaries(d).empty());
  }

  TEST_CASE("EPIPE (`| head -1`) ends quietly with status 141, even with SIGPIPE ignored") {
    TempDir d;
    d.write("c.txt", contacts(100, 9));
    for (const char* trap : {"", "trap '' PIPE; "}) {
      const Result r = run_bash(d, std::string(trap) +
                                       "\"$E\" enumerate c.txt 2>err | head -1 >/dev/null; echo status=${PIPESTATUS[0]}");
      CHECK_MESSAGE(contains(r.out, "status=141"), r.out);
      CHECK(d.read("err").empty());
    }
  }

  TEST_CASE("killed mid-write (SIGINT, SIGTERM, SIGKILL): -o is absent or complete; signals remove the temporary") {
    TempDir d;
    d.write("big.txt", contacts(300, 10));
    d.write("cert.txt", contacts(24, 11));
    const std::string full = run_in(d, {"enumerate", "big.txt", "--engine", "brute"}, 60).out;
    const std::string full_cert = run_in(d, {"certify", "cert.txt"}, 60).out;
    REQUIRE(full.size() > 1000000);
    std::mt19937 rng(16);
    std::uniform_int_distribution<int> delay(20, 400);
    int signalled = 0;
    for (int round = 0; round < 9; ++round) {
      const int sig = round % 3 == 0 ? SIGINT : round % 3 == 1 ? SIGTERM : SIGKILL;
      const bool cert = round >= 6;
      Child c(d, cert ? std::vector<std::string>{"certify", "cert.txt", "-o", "out"}
                      : std::vector<std::string>{"enumerate", "big.txt", "--engine", "brute", "-o", "out"});
      std::this_thread::sleep_for(std::chrono::milliseconds(delay(rng)));
      ::kill(c.pid, sig);
      const int st = c.wait();
      if (WIFSIGNALED(st)) {
        ++signalled;
        CHECK(WTERMSIG(st) == sig);
        if (sig != SIGKILL) CHECK(temporaries(d).empty());
      }
      if (d.exists("out")) CHECK(d.read("out") == (cert ? full_cert : full));
      fs::remove(d.path() / "out");
      for (const auto& t : temporaries(d)) fs::remove(d.path() / t);  // SIGKILL's leftovers
    }
    CHECK(signalled > 0);
  }
}

TEST_SUITE("bounded input") {
  TEST_CASE("/dev/zero fails at once: enumerate, verify, check") {
    TempDir d;
    d.write("c.txt", contacts(6, 12));
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"enumerate", "/dev/zero"}, {"verify", "c.txt", "/dev/zero"}, {"check", "c.txt", "/dev/zero"}}) {
      const Result r = run_in(d, args);
      CLI_CHECK_STATUS(r, 2);
      CHECK(contains(r.err, "NUL byte"));
    }
  }

  TEST_CASE("an endless stream without NUL stops at the size limit (--max-input)") {
    TempDir d;
    d.write("c.txt", contacts(6, 13));
    const Result e = run_bash(d, "yes '0 0 1 0 1' | \"$E\" enumerate /dev/stdin --max-input 1M; echo status=$?");
    CHECK_MESSAGE(contains(e.out, "larger than 1048576 bytes"), e.out);
    CHECK(contains(e.out, "status=2"));
    const Result v = run_bash(d, "yes '0 1 2' | \"$E\" verify c.txt /dev/stdin --max-input 2M; echo status=$?");
    CHECK_MESSAGE(contains(v.out, "larger than 2097152 bytes"), v.out);
    CHECK(contains(v.out, "status=2"));
  }

  TEST_CASE("the limit applies to regular files and can be raised; bad values are usage errors") {
    TempDir d;
    d.write("c.txt", contacts(200, 14));  // a few kB
    const Result small = run_in(d, {"enumerate", "c.txt", "--max-input", "1K"});
    CLI_CHECK_STATUS(small, 2);
    CHECK(contains(small.err, "larger than 1024 bytes"));
    CHECK(contains(small.err, "--max-input"));
    CLI_CHECK_STATUS(run_in(d, {"enumerate", "c.txt", "--max-input=64K", "--pairs"}), 0);
    for (const char* bad : {"0", "-1", "1T", "", "12x"}) CLI_CHECK_STATUS(run_in(d, {"enumerate", "c.txt", "--max-input", bad}), 2);
  }

  TEST_CASE("a 1,000,000-character unknown JSON key is quoted to a few dozen characters") {
    TempDir d;
    d.write("k.json", "{\"contacts\": [], \"" + std::string(1000000, 'k') + "\": 1}");
    const Result r = run_in(d, {"enumerate", "k.json"});
    CLI_CHECK_STATUS(r, 2);
    CHECK(r.err.size() < 400);
    CHECK(contains(r.err, "unknown key"));
  }

  TEST_CASE("a line of 10^7 fields fails at once, without building them all") {
    TempDir d;
    std::string line;
    line.reserve(20000000);
    for (int k = 0; k < 10000000; ++k) line += "1 ";
    d.write("wide.txt", line + "\n");
    const Result r = run_in(d, {"enumerate", "wide.txt"}, 10);
    CLI_CHECK_STATUS(r, 2);
    CHECK(contains(r.err, "wide.txt:1:13: field 7: unexpected field"));
    CHECK(contains(r.err, "this one has more than 4096"));
    CHECK(r.seconds < 5);
  }

  TEST_CASE("a grasp-list line of 10^7 fields: both grasp-list readers stop at 4097 fields, same message") {
    TempDir d;
    d.write("c.txt", contacts(6, 15));
    // Three good indices, then 3s: the first unexpected field is the fourth (column 7).
    std::string line = "0 1 2 ";
    line.reserve(20000000);
    for (int k = 3; k < 10000000; ++k) line += "3 ";
    d.write("wide.txt", "0 1 2\n" + line + "\n");
    const std::string want = "wide.txt:2:7: index 4: unexpected field: a grasp line has 3 contact indices, "
                             "this one has more than 4096";
    for (const auto& args : std::vector<std::vector<std::string>>{{"verify", "c.txt", "wide.txt"},
                                                                   {"certify", "c.txt", "wide.txt"}}) {
      const Result r = run_in(d, args, 60);
      CLI_CHECK_STATUS(r, 2);
      CHECK_MESSAGE(contains(r.err, want), r.err);
    }
    // The library's two readers (verify's streamed one, and read_grasp_list) say the same, from a
    // file and from memory; a line of exactly 4097 fields is counted, one more is "more than".
    const auto set = exactgrasp::read_contacts_text(contacts(6, 15), "c.txt");
    const auto streamed = [&](const std::string& text) {
      exactgrasp::ReportFormat f;
      f.arity = 3;
      try {
        exactgrasp::ReportReader rr(text, "wide.txt", set, f);
        while (rr.next()) {
        }
      } catch (const exactgrasp::InputError& e) {
        return std::string(e.what());
      }
      return std::string();
    };
    const auto listed = [&](const std::string& text) {
      try {
        (void)exactgrasp::read_grasp_list(text, "wide.txt", 3, set.size());
      } catch (const exactgrasp::InputError& e) {
        return std::string(e.what());
      }
      return std::string();
    };
    const std::string big = "0 1 2\n" + line + "\n";
    CHECK(contains(streamed(big), want));
    CHECK(streamed(big) == listed(big));
    std::string exact4097 = "0 1 2", more;
    for (int k = 3; k < 4097; ++k) exact4097 += " 3";
    more = exact4097 + " 3";
    CHECK(contains(streamed(exact4097), "this one has 4097"));
    CHECK(streamed(exact4097) == listed(exact4097));
    CHECK(contains(streamed(more), "this one has more than 4096"));
    CHECK(streamed(more) == listed(more));
  }

  TEST_CASE("the number grammar of docs/formats.md: +3, .5, 1., -.5 are numbers; '.', '+', '1e' are not") {
    TempDir d;
    d.write("ok.txt", "+3 .5 1. -.5 1\n0 0 1 0 +1/2\n1 1 -1 0 0.\n");
    CLI_CHECK_STATUS(run_in(d, {"enumerate", "ok.txt"}), 0);
    for (const char* bad : {".", "+", "1e", "1/-2", "1.5/2", "- 1"}) {
      d.write("bad.txt", std::string("0 0 1 0 ") + bad + "\n");
      CLI_CHECK_STATUS(run_in(d, {"enumerate", "bad.txt"}), 2);
    }
  }
}

TEST_SUITE("fuzz campaigns") {
  TEST_CASE("--seconds and --timeout are validated after conversion (1e-400 is not a deadline)") {
    TempDir d;
    for (const char* t : {"1e-400", "1e400", "0", "-1", "0.0001"}) {
      CLI_CHECK_STATUS(run_in(d, {"fuzz", "--seconds", t, "--quiet"}), 2);
      CLI_CHECK_STATUS(run_in(d, {"fuzz", "--timeout", t, "--runs", "1", "--quiet"}), 2);
    }
  }

  TEST_CASE("the deadline is honoured within 2 % (shrinks included)") {
    TempDir d;
    const double t = 2.0;
    const Result r = run_in(d, {"fuzz", "--seconds", "2", "--engines", "fast:exact,double-brute:exact", "--jobs", "2",
                                "--record", "1000", "--out", "c", "--quiet"},
                            30);
    CLI_CHECK_STATUS(r, 0);
    const auto at = r.out.find(" in ");
    REQUIRE(at != std::string::npos);
    const double took = std::stod(r.out.substr(at + 4));
    CHECK(took >= t);
    CHECK_MESSAGE(took <= t * (sanitized() ? 1.10 : 1.02), r.out);
    CHECK(temporaries(d, "c").empty());
  }

  TEST_CASE("a failed corpus write in a worker: a clear error, exit 2, state kept, resumable") {
    TempDir d;
    const std::vector<std::string> args{"fuzz", "--runs", "400", "--engines", "fast:exact", "--jobs", "2", "--quiet"};
    auto with = [&](const std::string& dir) {
      auto a = args;
      a.push_back("--out");
      a.push_back(dir);
      return a;
    };
    CLI_CHECK_STATUS(run_in(d, with("ref"), 60), 0);
    // Plant a directory where the reference run wrote a .note: that write must fail.
    fs::create_directory(d.path() / "bad");
    std::string planted;
    for (const auto& e : fs::directory_iterator(d.path() / "ref"))
      if (e.path().extension() == ".note") planted = e.path().filename().string();
    REQUIRE(!planted.empty());
    fs::create_directory(d.path() / "bad" / planted);
    const Result r = run_in(d, with("bad"), 60);
    CLI_CHECK_STATUS(r, 2);
    CHECK(contains(r.err, "cannot write"));
    CHECK(contains(r.err, "Is a directory"));
    CHECK(!contains(r.err, "terminate"));
    fs::remove(d.path() / "bad" / planted);
    CLI_CHECK_STATUS(run_in(d, with("bad"), 60), 0);
    std::string ref_state, bad_state;
    for (const auto& e : fs::directory_iterator(d.path() / "ref"))
      if (starts_with(e.path().filename().string(), "state-")) ref_state = slurp(e.path());
    for (const auto& e : fs::directory_iterator(d.path() / "bad"))
      if (starts_with(e.path().filename().string(), "state-")) bad_state = slurp(e.path());
    CHECK(!ref_state.empty());
    CHECK(ref_state == bad_state);
    // A state file that cannot be written: the same clean error.
    fs::path state;
    for (const auto& e : fs::directory_iterator(d.path() / "ref"))
      if (starts_with(e.path().filename().string(), "state-")) state = e.path();
    fs::create_directory(d.path() / "st");
    fs::create_directory(d.path() / "st" / state.filename());
    const Result s = run_in(d, with("st"), 60);
    CLI_CHECK_STATUS(s, 2);
    CHECK(contains(s.err, "is not a regular file"));
    auto fresh = with("st");
    fresh.push_back("--fresh");
    const Result f = run_in(d, fresh, 60);
    CLI_CHECK_STATUS(f, 2);
    CHECK(contains(f.err, "Is a directory"));
    CHECK(!contains(f.err, "--help"));
  }

  TEST_CASE("killed with SIGINT and SIGKILL at random moments and resumed: the same counts and corpus") {
    TempDir d;
    // 1500 cases (500 under the sanitizers, where they take about as long as 1500 do here, so the
    // kills below still land inside a run).
    const std::string runs = sanitized() ? "500" : "1500";
    auto args = [&](const std::string& dir, const char* jobs) {
      return std::vector<std::string>{"fuzz", "--runs", runs, "--engines", "fast:exact,double-brute:exact",
                                      "--jobs", jobs, "--record", "3", "--out", dir, "--quiet"};
    };
    auto dir_text = [&](const std::string& dir, bool corpus) {
      std::map<std::string, std::string> files;
      for (const auto& e : fs::directory_iterator(d.path() / dir)) {
        const std::string name = e.path().filename().string();
        if (starts_with(name, "state-") || corpus) files[name] = slurp(e.path());
      }
      return files;
    };
    std::mt19937 rng(1234);
    // Early enough that the first rounds land inside a run (1500 cases take under a second here).
    std::uniform_int_distribution<int> delay(20, 400);
    for (const char* jobs : {"1", "2"}) {
      const std::string ref = std::string("ref") + jobs, run = std::string("run") + jobs;
      CLI_CHECK_STATUS(run_in(d, args(ref, jobs), 120), 0);
      int interrupted = 0;
      for (int round = 0; round < 8; ++round) {
        const int sig = round % 2 ? SIGKILL : SIGINT;
        Child c(d, args(run, jobs));
        std::this_thread::sleep_for(std::chrono::milliseconds(delay(rng)));
        ::kill(c.pid, sig);
        const int st = c.wait();
        if (sig == SIGINT && WIFEXITED(st) && WEXITSTATUS(st) == 130) {
          ++interrupted;
          CHECK(contains(d.read("child.out"), "INTERRUPTED by signal 2"));
        }
      }
      CHECK(interrupted > 0);
      const Result last = run_in(d, args(run, jobs), 120);
      CLI_CHECK_STATUS(last, 0);
      CHECK(temporaries(d, run).empty());
      const bool corpus = std::string(jobs) == "1";  // which findings are recorded is deterministic with one job
      CHECK(dir_text(ref, corpus) == dir_text(run, corpus));
    }
  }
}

TEST_SUITE("the double engines outside binary64") {
  // A frictionless contact at (x, 0) with normal (0, 1): its wrench is (0, 1, x), so x is the
  // torque component exactly.
  static std::string at_x(const std::string& x) { return "0 0 1 0 1\n" + x + " 0 0 1 0\n0 1 0 -1 1\n"; }
  static std::string pow2(int e) {
    mpz_class p;
    mpz_ui_pow_ui(p.get_mpz_t(), 2, static_cast<unsigned long>(e < 0 ? -e : e));
    return e < 0 ? "1/" + p.get_str() : p.get_str();
  }

  TEST_CASE("double_range_problem: exactly on 2^±340 is in range, just off either side is not") {
    using exactgrasp::fast::double_range_problem;
    auto check = [](const std::string& x) {
      return double_range_problem(exactgrasp::read_contacts_text(at_x(x), "t.txt")).has_value();
    };
    CHECK(!check(pow2(340)));
    const mpz_class mega = mpz_class(pow2(340)) * 1000000;
    CHECK(check(mpz_class(mega + 1).get_str() + "/1000000"));   // 2^340 + 10^-6: a hair above
    CHECK(!check(mpz_class(mega - 1).get_str() + "/1000000"));  // 2^340 - 10^-6: a hair below
    CHECK(!check(pow2(-340)));
    mpz_class p;
    mpz_ui_pow_ui(p.get_mpz_t(), 2, 340);
    CHECK(check("1/" + mpz_class(p + 1).get_str()));   // just below 2^-340
    CHECK(!check("1/" + mpz_class(p - 1).get_str()));  // just above 2^-340
    CHECK(!check("0"));
    const auto problem = double_range_problem(exactgrasp::read_contacts_text(at_x("1e400"), "t.txt"));
    REQUIRE(problem.has_value());
    CHECK(problem->contact == 1);
    CHECK(problem->where.line == 2);
  }

  TEST_CASE("enumerate --engine fast|double-brute refuse 1e400 and 1e-400 (exit 2, the reason); exact answers") {
    TempDir d;
    d.write("huge.txt", at_x("1e400"));
    d.write("tiny.txt", at_x("1e-400"));
    for (const char* f : {"huge.txt", "tiny.txt"}) {
      for (const char* e : {"fast", "double-brute"}) {
        const Result r = run_in(d, {"enumerate", f, "--engine", e});
        CLI_CHECK_STATUS(r, 2);
        CHECK(contains(r.err, std::string(f) + ":2:1: contact 1:"));
        CHECK(contains(r.err, std::string(f) == "huge.txt" ? "too large" : "too small"));
        CHECK(r.out.empty());
      }
      CLI_CHECK_STATUS(run_in(d, {"enumerate", f}), 0);
    }
  }
}

TEST_SUITE("verify reports") {
  // All triples of n contacts, each a line.
  static std::vector<std::string> all_triples(int n) {
    std::vector<std::string> out;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        for (int k = j + 1; k < n; ++k) out.push_back(std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(k));
    return out;
  }

  TEST_CASE("more than 1000 duplicated grasps: the report says how many it left out (text and JSON)") {
    TempDir d;
    const int n = 30;
    d.write("c.txt", contacts(n, 17));
    const std::vector<std::string> fc = lines_of(run_in(d, {"enumerate", "c.txt"}, 60).out);
    std::set<std::string> fc_set(fc.begin(), fc.end());
    std::vector<std::string> not_fc;
    for (const auto& t : all_triples(n))
      if (!fc_set.count(t)) not_fc.push_back(t);
    REQUIRE(fc.size() > 1000);
    REQUIRE(not_fc.size() > 1100);
    not_fc.resize(1100);
    // Every FC triple twice, and 1100 triples that are not FC twice.
    std::string list;
    for (int twice = 0; twice < 2; ++twice) {
      for (const auto& t : fc) list += t + "\n";
      for (const auto& t : not_fc) list += t + "\n";
    }
    d.write("twice.txt", list);
    const std::uint64_t dups = fc.size() + not_fc.size(), shown = 1000 + 1000;
    const Result r = run_in(d, {"verify", "c.txt", "twice.txt", "--max-explained", "0"}, 120);
    CLI_CHECK_STATUS(r, 1);  // the 1100 extras
    std::size_t blocks = 0;
    for (const auto& l : lines_of(r.out)) blocks += starts_with(l, "duplicate ");
    CHECK(blocks == shown);
    CHECK_MESSAGE(has_line(r.out, "duplicates-omitted " + std::to_string(dups - shown) +
                                      ": grasps listed more than once and not shown above (at most 1000 FC and 1000 "
                                      "other ones are)"),
                  r.out.substr(0, 300));
    CHECK(contains(r.out, "(" + std::to_string(dups) + " grasps listed more than once)"));
    const Result j = run_in(d, {"verify", "--json", "c.txt", "twice.txt", "--max-explained", "0"}, 120);
    CLI_CHECK_STATUS(j, 1);
    const auto doc = nlohmann::json::parse(j.out);
    CHECK(doc["duplicates"].size() == shown);
    CHECK(doc["duplicates_omitted"] == dups - shown);
    CHECK(doc["duplicate_grasps"] == dups);
    // Below the cap nothing is left out, and the line is absent.
    d.write("few.txt", fc[0] + "\n" + fc[0] + "\n" + fc[1] + "\n");
    const Result few = run_in(d, {"verify", "c.txt", "few.txt"}, 60);
    CHECK(!contains(few.out, "duplicates-omitted"));
    CHECK(nlohmann::json::parse(run_in(d, {"verify", "--json", "c.txt", "few.txt"}, 60).out)["duplicates_omitted"] == 0);
  }
}

TEST_SUITE("check is not vacuous") {
  TEST_CASE("a certificate file cut short: mid-line is an error naming the line; empty is '0 certificates', exit 1") {
    TempDir d;
    d.copy("cli/box5.txt", "box5.txt");
    const std::string full = run_in(d, {"certify", "box5.txt"}).out;
    REQUIRE(lines_of(full).size() > 5);
    const std::size_t cut = full.find('\n', full.size() / 2) + 10;  // ten bytes into a line
    const std::size_t line = static_cast<std::size_t>(std::count(full.begin(), full.begin() + static_cast<long>(cut), '\n')) + 1;
    d.write("cut.jsonl", full.substr(0, cut));
    const Result r = run_in(d, {"check", "box5.txt", "cut.jsonl"});
    CLI_CHECK_STATUS(r, 2);
    CHECK_MESSAGE(contains(r.err, "cut.jsonl:" + std::to_string(line) + ":"), r.err);
    CHECK(r.out.empty());
    d.write("empty.jsonl", "");
    const Result e = run_in(d, {"check", "box5.txt", "empty.jsonl"});
    CLI_CHECK_STATUS(e, 1);
    CHECK(contains(e.out, "certificates 0 hold 0 fail 0"));
  }
}

TEST_SUITE("huge numbers") {
  // Five contacts, one of them with a friction coefficient of `digits` decimal digits (a
  // 100,000-digit number made verify take minutes: every one of the margin LP's ~500 candidate
  // systems was solved in 100,000-digit rationals).
  static std::string huge_set(int digits) {
    std::mt19937 rng(5);
    std::string big = "1";
    for (int k = 1; k < digits; ++k) big += static_cast<char>('0' + rng() % 10);
    return "0 0 1 0 1/2\n4 0 -1 0 1/2\n3 3 0 -1 " + big + "\n2 -3 0 1 1/2\n1 1 1 1 1/3\n";
  }
  static std::vector<exactgrasp::Grasp> grasps_of(std::size_t n) {
    std::vector<exactgrasp::Grasp> out;
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j) {
        out.push_back({i, j});
        for (std::uint32_t k = j + 1; k < n; ++k) out.push_back({i, j, k});
      }
    return out;
  }

  TEST_CASE("the filtered margin equals the exhaustive one: random, degenerate and 2,000-digit sets") {
    using exactgrasp::MarginStats;
    std::vector<exactgrasp::ContactSet> sets;
    sets.push_back(exactgrasp::read_contacts_text(huge_set(2000), "huge.txt"));
    for (unsigned seed = 0; seed < 40; ++seed) sets.push_back(exactgrasp::read_contacts_text(contacts(5, 100 + seed), "r.txt"));
    // Degenerate: the shrunk cases of the regression corpus (every case condition on its boundary).
    for (const auto& e : fs::directory_iterator(source_dir() + "/tests/regression"))
      if (e.path().extension() == ".json" && sets.size() < 80) sets.push_back(exactgrasp::read_contact_file(e.path().string()));
    std::size_t candidates = 0, exact = 0;
    for (const auto& s : sets)
      for (const auto& g : grasps_of(std::min<std::size_t>(s.size(), 6))) {
        exactgrasp::Wrench fv, ev;
        MarginStats fs_, es;
        const exactgrasp::Q f = exactgrasp::grasp_margin_stats(s, g, &fv, &fs_);
        const exactgrasp::Q ex = exactgrasp::grasp_margin_stats(s, g, &ev, &es, true);
        REQUIRE(f == ex);
        REQUIRE(fv.x == ev.x);  // the same attaining direction: the first in enumeration order
        REQUIRE(fv.y == ev.y);
        REQUIRE(fv.t == ev.t);
        CHECK(es.exact == es.candidates);
        CHECK(fs_.exact <= fs_.candidates);
        candidates += fs_.candidates;
        exact += fs_.exact;
      }
    MESSAGE("margin candidates " << candidates << ", evaluated exactly " << exact);
    CHECK(exact * 4 < candidates);
  }

  TEST_CASE("a 100,000-digit number: the margin LP solves few candidates exactly; verify, draw, explain answer") {
    const std::string text = huge_set(100000);
    const auto set = exactgrasp::read_contacts_text(text, "huge.txt");
    // Structural bound: on this input the interval pass leaves at most a tenth of the candidates
    // (at most a fifth for any one grasp)
    // to exact arithmetic (before: all ~500 of each of the 20 triples and pairs).
    std::size_t candidates = 0, exact = 0;
    for (const auto& g : grasps_of(set.size())) {
      exactgrasp::Wrench v;
      exactgrasp::MarginStats st;
      const exactgrasp::Q m = exactgrasp::grasp_margin_stats(set, g, &v, &st);
      CAPTURE(g.size());
      CHECK(st.exact * 5 <= st.candidates);
      candidates += st.candidates;
      exact += st.exact;
      // The direction attains the margin: max over the wrenches of -v.w/|w|_1 = m, |v|_max = 1.
      exactgrasp::Q worst;
      bool first = true;
      for (const auto& w : exactgrasp::grasp_wrenches(set, g)) {
        const exactgrasp::Q norm = exactgrasp::Q(abs(w.x)) + exactgrasp::Q(abs(w.y)) + exactgrasp::Q(abs(w.t));
        const exactgrasp::Q val = -(v.x * w.x + v.y * w.y + v.t * w.t) / norm;
        if (first || val > worst) worst = val;
        first = false;
      }
      CHECK(worst == m);
      const exactgrasp::Q ax = abs(v.x), ay = abs(v.y), at = abs(v.t);
      CHECK(std::max({ax, ay, at}) == 1);
      CHECK((sgn(m) > 0) == cli_test::independent::fc(set, g));
    }
    MESSAGE("100,000 digits: margin candidates " << candidates << ", evaluated exactly " << exact);
    CHECK(exact * 10 <= candidates);
    // The commands, with a timeout only as a guard against a hang.
    TempDir d;
    d.write("huge.txt", text);
    d.write("empty.txt", "");
    const double guard = sanitized() ? 600 : 120;
    const Result truth = run_in(d, {"enumerate", "huge.txt"}, guard);
    CLI_CHECK_STATUS(truth, 0);
    const auto fc_lines = lines_of(truth.out);
    const Result r = run_in(d, {"verify", "huge.txt", "empty.txt"}, guard);
    CLI_CHECK_STATUS(r, 1);
    CHECK(first_line(r.out) == "missing " + std::to_string(fc_lines.size()) + " extra 0 agree 0");
    for (const auto& l : fc_lines) CHECK(has_line(r.out, "missing " + l));
    const Result dr = run_in(d, {"draw", "--grasp", "2,3,4", "huge.txt", "-o", "p.svg"}, guard);
    CLI_CHECK_STATUS(dr, 0);
    CHECK(contains(d.read("p.svg"), "</svg>"));
    CHECK_FALSE(std::regex_search(d.read("p.svg"), std::regex("\\b(inf|nan)\\b", std::regex::icase)));
    const Result ex = run_in(d, {"explain", "huge.txt", "2", "3", "4"}, guard);
    CLI_CHECK_STATUS(ex, 0);
    CHECK(contains(ex.out, "triple {2,3,4}"));
  }
}
