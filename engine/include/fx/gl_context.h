// SPDX-License-Identifier: MIT
#pragma once
// A headless OpenGL 4.5 core context through EGL: no window, no display server.
// The renderer works with any current GL 4.5 context; this is the one used by `fxplorer render`,
// the tests and servers. The viewer makes its own (GLFW) instead.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fx {

// A failure of the GL driver or of context creation (exit code 1, not bad input).
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One way of getting a headless context, in the order they are tried.
struct GlDeviceInfo {
  std::string name;       // "EGL device 0 (/dev/dri/renderD128)", "Mesa surfaceless"
  bool software = false;  // a CPU rasteriser (llvmpipe, softpipe)
  bool usable = false;    // a GL 4.5 core context could be made on it
  std::string renderer;   // GL_RENDERER when usable, otherwise why it failed
};

// Every candidate, each probed by creating (and destroying) a context on it. For `--gpu`.
std::vector<GlDeviceInfo> list_gl_devices();

// Creates a GL 4.5 core context on the best candidate (hardware EGL devices first, then Mesa
// surfaceless, then software EGL devices) and makes it current on the calling thread without a
// surface. Throws GlError with one line naming everything tried when none works.
class HeadlessGlContext {
 public:
  HeadlessGlContext();
  ~HeadlessGlContext();
  HeadlessGlContext(const HeadlessGlContext&) = delete;
  HeadlessGlContext& operator=(const HeadlessGlContext&) = delete;

  void make_current();
  const std::string& device_name() const;  // which candidate was used
  const std::string& renderer() const;     // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace fx
