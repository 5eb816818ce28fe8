// `cmake --install` into a DESTDIR: the binary, the OIIO module (found relative to the binary),
// the man page and the bash and zsh completions; the installed binary renders. The man page
// and the bash completion are checked against every flag the commands' --help lists.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include "glint/io/image_writer.h"
#include "support/run_glint.h"

namespace fs = std::filesystem;

namespace glint {
namespace {

using test::run_glint;

const char* kCommands[] = {"render", "batch", "sweep",  "check",
                           "deps",   "serve", "format", "expand"};

// The long flags a command's --help lists.
std::set<std::string> long_flags(const std::string& command, const fs::path& cwd) {
  const std::string help = run_glint(command + " --help", cwd).out;
  std::set<std::string> flags;
  static const std::regex kFlag(R"((^|[ ,])(--[a-z][a-z-]*))");
  for (std::sregex_iterator it(help.begin(), help.end(), kFlag), end; it != end; ++it)
    flags.insert((*it)[2].str());
  flags.erase("--help");
  return flags;
}

TEST(InstallCli, CmakeInstallPutsEveryFileInPlaceAndTheBinaryRenders) {
  const fs::path d = test::fresh_dir("install_cli_test", "destdir");
  const fs::path log = d / "install.log";
  const std::string cmd = "DESTDIR='" + (d / "root").string() + "' cmake --install '" +
                          GLINT_BINARY_DIR + "' --prefix /opt/glint >'" + log.string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << test::slurp(log);
  const fs::path prefix = d / "root" / "opt" / "glint";
  const fs::path module = prefix / "lib" / "glint" / "libglint_oiio.so";
  for (const fs::path& p :
       {prefix / "bin" / "glint", module, prefix / "share" / "man" / "man1" / "glint.1",
        prefix / "share" / "bash-completion" / "completions" / "glint",
        prefix / "share" / "zsh" / "site-functions" / "_glint"}) {
    EXPECT_TRUE(fs::is_regular_file(p)) << p;
  }
  EXPECT_EQ(test::slurp(prefix / "share" / "man" / "man1" / "glint.1"),
            test::slurp(fs::path(GLINT_SOURCE_DIR) / "docs" / "glint.1"));

  // The installed binary renders an EXR (PNG needs no module), loading the installed module
  // (bin/../lib/glint), as the dynamic loader's own log shows.
  test::write_text(d / "s.glint",
                   "glint 1\nimage { size 8 6  background [0.2 0.4 0.6] }\n"
                   "camera { position [0 0 3] }\nobject o { icosphere 1 }\n");
  const test::GlintRun r = test::run_program((prefix / "bin" / "glint").string(),
                                             "render s.glint -o x.exr", d, {}, "LD_DEBUG=files");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("file=" + module.string() + " [0];  dynamically loaded"), std::string::npos)
      << r.err.substr(0, 2000);
  EXPECT_EQ(r.out, "wrote x.exr\n");
  EXPECT_EQ(io::read_image_info((d / "x.exr").string()).width, 8);
}

TEST(InstallCli, TheManPageDescribesEveryFlag) {
  const fs::path d = test::fresh_dir("install_cli_test", "man");
  const std::string man = test::slurp(fs::path(GLINT_SOURCE_DIR) / "docs" / "glint.1");
  for (const char* command : kCommands) {
    EXPECT_NE(man.find(std::string(".BI \"") + command), std::string::npos) << command;
    for (std::string flag : long_flags(command, d)) {
      std::string roff;
      for (char c : flag) roff += c == '-' ? std::string("\\-") : std::string(1, c);
      EXPECT_NE(man.find(roff), std::string::npos) << command << " " << flag;
    }
  }
  if (std::system("groff --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "no groff";
  const std::string cmd = "groff -man -Tutf8 -ww -z '" + std::string(GLINT_SOURCE_DIR) +
                          "/docs/glint.1' >'" + (d / "groff.log").string() + "' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(test::slurp(d / "groff.log"), "");
}

// Completes `words` (the last one being typed) with the bash completion function.
std::string complete(const fs::path& cwd, const std::string& words) {
  const fs::path script = cwd / "complete.sh";
  test::write_text(script, "source '" + std::string(GLINT_SOURCE_DIR) +
                               "/completions/glint.bash'\nCOMP_WORDS=(" + words +
                               ")\nCOMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 ))\n_glint\n"
                               "printf '%s\\n' \"${COMPREPLY[@]}\" | sort\n");
  const std::string quoted = std::string("'").append(script.string()).append("'");
  return test::run_program("/bin/bash", quoted, cwd).out;
}

TEST(InstallCli, BashCompletesCommandsFlagsAndScenes) {
  const fs::path d = test::fresh_dir("install_cli_test", "bash");
  EXPECT_EQ(complete(d, "glint ren"), "render\n");
  EXPECT_EQ(complete(d, "glint render --mk"), "--mkdir\n");
  EXPECT_EQ(complete(d, "glint render a.glint --bit-depth ''"), "16\n32\n8\n");
  EXPECT_EQ(complete(d, "glint help ch"), "check\n");
  test::write_text(d / "one.glint", "glint 1\n");
  test::write_text(d / "note.txt", "");
  EXPECT_EQ(complete(d, "glint check o"), "one.glint\n");
  // Every flag of every command's --help is offered.
  for (const char* command : kCommands) {
    const std::string offered = complete(d, std::string("glint ") + command + " -");
    for (const std::string& flag : long_flags(command, d))
      EXPECT_NE(offered.find(flag + "\n"), std::string::npos) << command << " " << flag;
  }
  if (std::system("zsh --version >/dev/null 2>&1") == 0) {
    const std::string zsh = "zsh -n '" + std::string(GLINT_SOURCE_DIR) + "/completions/_glint'";
    EXPECT_EQ(std::system(zsh.c_str()), 0);
  }
}

}  // namespace
}  // namespace glint
