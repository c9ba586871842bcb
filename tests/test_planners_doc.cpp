// docs/planners.md runs as written: every command of its ```sh blocks, in order, in one fresh
// directory where build/ is the build directory and tests/ the repository's tests, python3 is
// /usr/bin/python3; each must exit with the status its "# exit N" comment names (0 without one).
// A doc edit that breaks a command, or a change of behaviour the doc describes, fails here.
#include <doctest/doctest.h>

#include <sys/wait.h>

#include <cstdlib>

#include "cli_support.hpp"

using namespace cli_test;

namespace {

struct DocCommand {
  std::string text;
  int status = 0;
};

std::vector<DocCommand> sh_commands(const std::string& markdown) {
  std::vector<DocCommand> out;
  bool in_sh = false;
  for (const auto& line : lines_of(markdown)) {
    if (starts_with(line, "```")) {
      in_sh = !in_sh && line == "```sh";
      continue;
    }
    if (!in_sh || line.empty() || line[0] == '#') continue;
    DocCommand c;
    c.text = line;
    const std::size_t mark = line.rfind("# exit ");
    if (mark != std::string::npos) {
      c.status = std::stoi(line.substr(mark + 7));
      c.text = line.substr(0, mark);
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace

TEST_CASE("docs/planners.md: every command runs as written, with its exit status") {
  const std::vector<DocCommand> commands = sh_commands(slurp(source_dir() + "/docs/planners.md"));
  REQUIRE(commands.size() >= 10);
  TempDir dir;
  const fs::path bin = fs::path(binary()).parent_path();
  fs::create_symlink(bin, dir.path() / "build");
  fs::create_symlink(fs::path(source_dir()) / "tests", dir.path() / "tests");
  fs::create_directory(dir.path() / "bin");
  fs::create_symlink("/usr/bin/python3", dir.path() / "bin" / "python3");
  const std::string path = (dir.path() / "bin").string() + ":/usr/bin:/bin";
  for (const auto& c : commands) {
    const std::string script = "cd '" + dir.path().string() + "' && PATH='" + path + "' && export PATH && { " + c.text +
                               "\n} > last.out 2> last.err";
    const int raw = std::system(script.c_str());
    REQUIRE_MESSAGE(WIFEXITED(raw), c.text);
    CHECK_MESSAGE(WEXITSTATUS(raw) == c.status, c.text << "\n--- stdout ---\n"
                                                       << dir.read("last.out") << "\n--- stderr ---\n"
                                                       << dir.read("last.err"));
  }
  // What the doc says the commands show.
  CHECK(dir.exists("corpus"));
  CHECK(first_line(dir.read("theirs.txt")) == "0 1 2");
}
