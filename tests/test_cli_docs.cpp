// SPDX-License-Identifier: MIT
// The manual page and the bash completion come from the command line's own definitions
// (editor/cli/cli_docs.h): every command `fxplorer --help` lists and every option its own --help
// lists is in the page, and bash completes commands, options, an option's choices and files by
// the type an argument names. If a command or option were added without them, these fail.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>

#include "render_cli_test.h"

namespace {

namespace fs = std::filesystem;
using fx::test::read_file_bytes;

class CliDocs : public fx::test::FolderCliTest {
 protected:
  std::string run(const std::string& args) {
    std::string out;
    EXPECT_EQ(fxplorer(args, &out), 0) << args;
    return out;
  }

  // The command names under "SUBCOMMANDS:" in `fxplorer --help`.
  std::vector<std::string> commands() {
    std::vector<std::string> names;
    std::stringstream help(run("--help"));
    bool in_list = false;
    for (std::string line; std::getline(help, line);) {
      if (line.rfind("Subcommands:", 0) == 0 || line.rfind("SUBCOMMANDS:", 0) == 0) {
        in_list = true;
        continue;
      }
      std::smatch m;
      if (in_list && std::regex_match(line, m, std::regex(R"(\s+([a-z]+)\s.*)"))) names.push_back(m[1]);
    }
    return names;
  }

  // Runs `script` in bash after sourcing the completion file; what it prints.
  std::string in_bash(const std::string& script) {
    std::ofstream(dir_ / "completion.bash") << run("--bash-completion");
    std::ofstream(dir_ / "probe.sh") << "source ./completion.bash\n" << script << "\n";
    std::string out;
    EXPECT_EQ(fxplorer_shell("bash ./probe.sh", &out), 0);
    return out;
  }
  int fxplorer_shell(const std::string& line, std::string* out) {
    const std::string cmd = "cd '" + dir_.string() + "' && " + line + " > shell.out 2>&1";
    const int status = std::system(cmd.c_str());
    *out = read_file_bytes(dir_ / "shell.out");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

TEST_F(CliDocs, TheManualPageHasEveryCommandAndEveryOptionItsHelpLists) {
  const std::string page = run("--man-page");
  ASSERT_NE(page.find(".TH FXPLORER 1"), std::string::npos) << page.substr(0, 400);
  EXPECT_NE(page.find("\"fxplorer " FX_VERSION_FOR_TESTS "\""), std::string::npos) << "the version in the header";
  const auto names = commands();
  ASSERT_GE(names.size(), 10u) << "fxplorer --help lists the commands";
  for (const std::string& name : names) {
    EXPECT_NE(page.find(".SS \"fxplorer " + name + "\""), std::string::npos) << "no section for " << name;
    const std::string help = run(name + " --help");
    const std::regex long_option(R"(--([a-z][a-z0-9-]*))");
    std::set<std::string> options;
    for (auto it = std::sregex_iterator(help.begin(), help.end(), long_option); it != std::sregex_iterator(); ++it)
      options.insert((*it)[1]);
    // Each option of this command's help is in this command's section (up to the next one).
    const size_t at = page.find(".SS \"fxplorer " + name + "\"");
    const size_t end = page.find(".SS ", at + 1);
    const std::string section = page.substr(at, end == std::string::npos ? std::string::npos : end - at);
    for (std::string option : options) {
      if (help.find("--" + option + " ") == std::string::npos && help.find("--" + option + "\n") == std::string::npos &&
          help.find("," + std::string("--") + option) == std::string::npos)
        continue;  // a mention in running text (a footer's example), not an option of this command
      std::string roff;
      for (char c : option) roff += c == '-' ? std::string("\\-") : std::string(1, c);
      EXPECT_NE(section.find("\\-\\-" + roff), std::string::npos)
          << name << " --" << option << " is not in its section";
    }
  }
  EXPECT_NE(page.find(".SH EXIT STATUS"), std::string::npos);
  EXPECT_NE(page.find("FXPLORER_NODES"), std::string::npos);
}

TEST_F(CliDocs, TheManualPageIsValidRoffThatManRenders) {
  std::ofstream(dir_ / "fxplorer.1") << run("--man-page");
  std::string out;
  // man's own check: -l reads the file, -Tutf8 formats it, warnings go to the output.
  // (sed drops the overstrikes man makes bold with, so the text can be searched.)
  ASSERT_EQ(fxplorer_shell(
                "bash -o pipefail -c \"MANWIDTH=100 man --warnings -l -Tutf8 ./fxplorer.1 | sed 's/.\\x08//g'\"", &out),
            0)
      << out;
  EXPECT_EQ(out.find("warning"), std::string::npos) << out.substr(0, 2000);
  EXPECT_NE(out.find("fxplorer render"), std::string::npos);
}

TEST_F(CliDocs, BashCompletesCommandsOptionsChoicesAndFilesByType) {
  std::ofstream(dir_ / "scene.json") << "{}";
  std::ofstream(dir_ / "notes.txt") << "";
  std::ofstream(dir_ / "shot.png") << "";
  fs::create_directories(dir_ / "sub");
  const std::string out = in_bash(
      "complete_line() { COMP_WORDS=(\"$@\"); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); _fxplorer; "
      "echo \"[${COMPREPLY[*]}]\"; }\n"
      "complete_line fxplorer ren\n"
      "complete_line fxplorer render --si\n"
      "complete_line fxplorer compile --target ''\n"
      "complete_line fxplorer check ''\n"
      "complete_line fxplorer extract ''\n"
      "complete_line fxplorer render scene.json -o ''\n"
      "complete_line fxplorer thumbnails ''\n");
  std::stringstream lines(out);
  std::vector<std::string> got;
  for (std::string line; std::getline(lines, line);) got.push_back(line);
  ASSERT_EQ(got.size(), 7u) << out;
  EXPECT_EQ(got[0], "[render]");
  EXPECT_EQ(got[1], "[--size]");
  EXPECT_NE(got[2].find("shadertoy"), std::string::npos) << got[2];
  EXPECT_NE(got[2].find("glsl"), std::string::npos) << got[2];
  // A graph argument: .json files and folders, not the text file or the picture.
  EXPECT_NE(got[3].find("scene.json"), std::string::npos) << got[3];
  EXPECT_NE(got[3].find("sub"), std::string::npos) << got[3];
  EXPECT_EQ(got[3].find("notes.txt"), std::string::npos) << got[3];
  EXPECT_EQ(got[3].find("shot.png"), std::string::npos) << got[3];
  // extract reads a picture.
  EXPECT_NE(got[4].find("shot.png"), std::string::npos) << got[4];
  EXPECT_EQ(got[4].find("scene.json"), std::string::npos) << got[4];
  // render -o: an image name.
  EXPECT_NE(got[5].find("shot.png"), std::string::npos) << got[5];
  // thumbnails takes a folder.
  EXPECT_EQ(got[6], "[sub]");
}

}  // namespace
