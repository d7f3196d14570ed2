// SPDX-License-Identifier: MIT
// The executable split (editor/cli/gl_forward.cpp): the light fxplorer links neither GL, a window
// nor OpenImageIO, and hands render, extract, view and mesh to fxplorer-gl beside it so that
// help, errors and exit codes read exactly as from the whole CLI.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

const fs::path kLight = FX_BINARY;
const fs::path kGl = fs::path(FX_BINARY).parent_path() / "fxplorer-gl";

struct Output {
  int code = -1;
  std::string text;  // stdout and stderr, interleaved
};

Output run(const std::string& command) {
  Output out;
  FILE* pipe = ::popen((command + " 2>&1 </dev/null").c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buffer{};
  for (size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) out.text.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  out.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

std::string shell_quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// The shared libraries the dynamic loader maps for `binary`, one per line (ldd).
std::string loaded_libraries(const fs::path& binary) {
  const Output out = run("ldd " + shell_quoted(binary));
  EXPECT_EQ(out.code, 0) << out.text;
  return out.text;
}

constexpr const char* kHeavyLibraries[] = {"libOpenImageIO", "libEGL", "libGLX", "libglfw", "libepoxy", "libGL.so"};

TEST(Startup, LightExecutableLoadsNeitherGlNorImageLibraries) {
  const std::string libs = loaded_libraries(kLight);
  ASSERT_NE(libs.find("libc.so"), std::string::npos) << libs;  // ldd did list something
  for (const char* heavy : kHeavyLibraries) EXPECT_EQ(libs.find(heavy), std::string::npos) << heavy << " in\n" << libs;
}

TEST(Startup, CheckLoadsNoLibraryAtRunTime) {
  // epoxy and GLFW open libEGL and libGL with dlopen, which ldd cannot see: the loader's own
  // log (LD_DEBUG=files) lists every file mapped, at start-up or later.
  const Output out =
      run("LD_DEBUG=files " + shell_quoted(kLight) + " check " FX_SOURCE_DIR "/graphs/examples/mandelbulb.json");
  EXPECT_EQ(out.code, 0) << out.text;
  ASSERT_NE(out.text.find("file=libc.so"), std::string::npos) << out.text;  // the log is there
  for (const char* heavy : kHeavyLibraries)
    EXPECT_EQ(out.text.find(std::string("file=") + heavy), std::string::npos) << heavy << " in\n" << out.text;
  // The same log of a render, forwarded to fxplorer-gl, does show them.
  const fs::path image = fs::temp_directory_path() / ("fx_startup_" + std::to_string(::getpid()) + ".png");
  const Output render = run("LD_DEBUG=files " + shell_quoted(kLight) +
                            " render " FX_SOURCE_DIR "/graphs/examples/mandelbulb.json --size 16x9 --samples 1 -q -o " +
                            shell_quoted(image));
  fs::remove(image);
  EXPECT_EQ(render.code, 0) << render.text;
  for (const char* heavy : {"file=libEGL", "file=libOpenImageIO", "file=libepoxy"})
    EXPECT_NE(render.text.find(heavy), std::string::npos) << heavy;
}

TEST(Startup, GlExecutableLinksWhatTheLightOneLeavesOut) {
  // The same check on fxplorer-gl finds them: the light executable's test can see them.
  const std::string libs = loaded_libraries(kGl);
  for (const char* heavy : {"libOpenImageIO", "libglfw", "libepoxy"})
    EXPECT_NE(libs.find(heavy), std::string::npos) << heavy << " missing in\n" << libs;
}

// Runs `binary args` with argv[0] "fxplorer", as a user's PATH would: CLI11 names the program
// after argv[0] in usage lines.
Output run_as_fxplorer(const fs::path& binary, const std::string& args) {
  return run("bash -c \"exec -a fxplorer " + shell_quoted(binary) + " " + args + "\"");
}

TEST(Startup, HelpAndErrorsReadAsFromTheWholeCli) {
  for (const char* args : {"--help", "--version", "", "rendr", "render --help", "render", "render --size 3 x.json",
                           "--nodes /nonexistent mesh --help", "view --no-such-flag", "extract", "check --help",
                           "check /nonexistent.json", "nodes --json -- render"}) {
    const Output light = run_as_fxplorer(kLight, args);
    const Output whole = run_as_fxplorer(kGl, args);
    EXPECT_EQ(light.code, whole.code) << "fxplorer " << args;
    EXPECT_EQ(light.text, whole.text) << "fxplorer " << args;
    EXPECT_FALSE(light.text.empty()) << "fxplorer " << args;
  }
}

TEST(Startup, MissingGlExecutableIsOneLineAndExitCodeOne) {
  const fs::path dir = fs::temp_directory_path() / ("fx_startup_alone_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(kLight, dir / "fxplorer");
  const Output out = run(shell_quoted(dir / "fxplorer") + " render x.json");
  EXPECT_EQ(out.code, 1);
  // Where a build keeps it and where an install does (../libexec/fxplorer/), both named.
  EXPECT_EQ(out.text, "fxplorer: cannot start " + (dir / "fxplorer-gl").string() + " (or " +
                          (dir.parent_path() / "libexec" / "fxplorer" / "fxplorer-gl").string() +
                          "): No such file or directory\n");
  // The light commands need nothing beside them.
  const Output nodes = run(shell_quoted(dir / "fxplorer") + " nodes");
  EXPECT_EQ(nodes.code, 0) << nodes.text;
  fs::remove_all(dir);
}

}  // namespace
