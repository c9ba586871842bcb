// docs/reliability.md's promises, each a reproducer of issue 16: output files (write-through to
// devices and FIFOs, symbolic links, modes, long names, write errors, signals), bounded input,
// fuzz campaigns killed and resumed.
#include <doctest/doctest.h>

#include <sys/resource.h>
#include <sys/sysmacros.h>

#include <map>
#include <random>
#include <thread>

#include "cli_support.hpp"
#include "exactgrasp/exact/output_file.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fast/double_range.hpp"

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
    auto args = [&](const std::string& dir, const char* jobs) {
      return std::vector<std::string>{"fuzz", "--runs", "1500", "--engines", "fast:exact,double-brute:exact",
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
