// SPDX-License-Identifier: MIT
// Headless GL 4.5 core contexts through EGL. Two platforms need no display server: EGL devices
// (EGL_EXT_platform_device: NVIDIA's driver and Mesa's DRM render nodes) and Mesa's surfaceless
// platform (llvmpipe on machines with no GPU, as in CI).
#include "fx/gl_context.h"

// epoxy's EGL header replaces <EGL/egl.h> (the two clash); it dispatches EGL and GL alike.
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstring>
#include <optional>
#include <string_view>

namespace fx {
namespace {

bool has_extension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const size_t end = rest.find(' ');
    if (rest.substr(0, end) == name) return true;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return false;
}

std::string egl_error_name(EGLint code) {
  switch (code) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: return "EGL error " + std::to_string(code);
  }
}

std::string egl_failure(const char* call) {
  return std::string(call) + " failed (" + egl_error_name(eglGetError()) + ")";
}

// A platform display to try: which platform, which native handle, how to name it.
struct Candidate {
  std::string name;
  EGLenum platform = 0;
  void* native = nullptr;  // EGLDeviceEXT for the device platform
  bool software = false;
};

// The EXT entry points are not exported by libEGL; they come through eglGetProcAddress.
struct DeviceApi {
  PFNEGLQUERYDEVICESEXTPROC query_devices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
};

DeviceApi load_device_api() {
  DeviceApi api;
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (has_extension(client, "EGL_EXT_platform_base")) {
    api.get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  }
  if (has_extension(client, "EGL_EXT_device_enumeration") || has_extension(client, "EGL_EXT_device_base")) {
    api.query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    api.query_device_string =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  }
  return api;
}

// Hardware devices first, then Mesa surfaceless, then software devices (on Mesa the software
// "device" is llvmpipe again, so surfaceless is the same thing by a better-trodden path).
std::vector<Candidate> enumerate_candidates(const DeviceApi& api, std::string& notes) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  std::vector<Candidate> hardware, software;
  if (api.get_platform_display == nullptr) {
    notes += "EGL_EXT_platform_base missing; ";
  } else if (api.query_devices == nullptr || !has_extension(client, "EGL_EXT_platform_device")) {
    notes += "EGL devices not supported (no EGL_EXT_device_enumeration/EGL_EXT_platform_device); ";
  } else {
    EGLint count = 0;
    if (api.query_devices(0, nullptr, &count) && count > 0) {
      std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
      api.query_devices(count, devices.data(), &count);
      for (EGLint i = 0; i < count; ++i) {
        const char* extensions = api.query_device_string(devices[i], EGL_EXTENSIONS);
        Candidate c;
        c.platform = EGL_PLATFORM_DEVICE_EXT;
        c.native = devices[i];
        c.software = has_extension(extensions, "EGL_MESA_device_software");
        std::string detail;
        if (has_extension(extensions, "EGL_EXT_device_drm")) {
          const char* file = api.query_device_string(devices[i], EGL_DRM_DEVICE_FILE_EXT);
          if (file != nullptr) detail = file;
        }
        if (detail.empty()) detail = c.software ? "software" : "hardware";
        c.name = "EGL device " + std::to_string(i) + " (" + detail + ")";
        (c.software ? software : hardware).push_back(std::move(c));
      }
    } else {
      notes += "no EGL devices; ";
    }
  }
  std::vector<Candidate> all = std::move(hardware);
  if (api.get_platform_display != nullptr && has_extension(client, "EGL_MESA_platform_surfaceless")) {
    all.push_back({"Mesa surfaceless", EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, true});
  } else {
    notes += "Mesa surfaceless not supported; ";
  }
  for (auto& c : software) all.push_back(std::move(c));
  return all;
}

// What a successful attempt holds.
struct Opened {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;  // a 1x1 pbuffer only where surfaceless is missing
  std::string renderer;
};

void close_opened(Opened& o) {
  if (o.display == EGL_NO_DISPLAY) return;
  eglMakeCurrent(o.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (o.context != EGL_NO_CONTEXT) eglDestroyContext(o.display, o.context);
  if (o.surface != EGL_NO_SURFACE) eglDestroySurface(o.display, o.surface);
  // No eglTerminate: displays are shared per platform/device within a process, so terminating
  // one would pull it from under any other context made on it.
  o = {};
}

// Tries to make a current GL 4.5 core context on one candidate. On failure returns why.
std::optional<Opened> try_open(const DeviceApi& api, const Candidate& c, std::string& why) {
  Opened o;
  o.display = api.get_platform_display(c.platform, c.native, nullptr);
  if (o.display == EGL_NO_DISPLAY) {
    why = egl_failure("eglGetPlatformDisplayEXT");
    return std::nullopt;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(o.display, &major, &minor)) {
    why = egl_failure("eglInitialize");
    o.display = EGL_NO_DISPLAY;
    return std::nullopt;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why = egl_failure("eglBindAPI(EGL_OPENGL_API)");
    close_opened(o);
    return std::nullopt;
  }
  const char* extensions = eglQueryString(o.display, EGL_EXTENSIONS);
  const bool surfaceless = has_extension(extensions, "EGL_KHR_surfaceless_context");

  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!surfaceless || !has_extension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLint found = 0;
    if (!eglChooseConfig(o.display, config_attribs, &config, 1, &found) || found == 0) {
      why = found == 0 ? "no EGL config with desktop OpenGL" : egl_failure("eglChooseConfig");
      close_opened(o);
      return std::nullopt;
    }
  }
  const EGLint context_attribs[] = {
      EGL_CONTEXT_MAJOR_VERSION,           4,       EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  o.context = eglCreateContext(o.display, config, EGL_NO_CONTEXT, context_attribs);
  if (o.context == EGL_NO_CONTEXT) {
    why = egl_failure("eglCreateContext(OpenGL 4.5 core)");
    close_opened(o);
    return std::nullopt;
  }
  if (!surfaceless) {
    const EGLint pbuffer_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    o.surface = eglCreatePbufferSurface(o.display, config, pbuffer_attribs);
    if (o.surface == EGL_NO_SURFACE) {
      why = "no EGL_KHR_surfaceless_context and " + egl_failure("eglCreatePbufferSurface");
      close_opened(o);
      return std::nullopt;
    }
  }
  if (!eglMakeCurrent(o.display, o.surface, o.surface, o.context)) {
    why = egl_failure("eglMakeCurrent");
    close_opened(o);
    return std::nullopt;
  }
  // Drivers may hand out a compatible newer or (wrongly) older version; check what we got.
  if (epoxy_gl_version() < 45) {
    why = "got OpenGL " + std::to_string(epoxy_gl_version() / 10) + "." + std::to_string(epoxy_gl_version() % 10) +
          ", need 4.5";
    close_opened(o);
    return std::nullopt;
  }
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  o.renderer = renderer != nullptr ? renderer : "unknown renderer";
  return o;
}

}  // namespace

struct HeadlessGlContext::State {
  Opened opened;
  std::string device_name;
};

HeadlessGlContext::HeadlessGlContext() : state_(std::make_unique<State>()) {
  const DeviceApi api = load_device_api();
  std::string tried;
  const std::vector<Candidate> candidates = enumerate_candidates(api, tried);
  for (const Candidate& c : candidates) {
    std::string why;
    if (auto opened = try_open(api, c, why)) {
      state_->opened = *opened;
      state_->device_name = c.name;
      return;
    }
    tried += c.name + ": " + why + "; ";
  }
  if (tried.size() >= 2) tried.resize(tried.size() - 2);
  throw GlError("no headless OpenGL 4.5 core context (EGL): " + (tried.empty() ? "nothing to try" : tried));
}

HeadlessGlContext::~HeadlessGlContext() { close_opened(state_->opened); }

void HeadlessGlContext::make_current() {
  const Opened& o = state_->opened;
  if (!eglMakeCurrent(o.display, o.surface, o.surface, o.context)) throw GlError(egl_failure("eglMakeCurrent"));
}

const std::string& HeadlessGlContext::device_name() const { return state_->device_name; }
const std::string& HeadlessGlContext::renderer() const { return state_->opened.renderer; }

std::vector<GlDeviceInfo> list_gl_devices() {
  const DeviceApi api = load_device_api();
  std::string notes;
  std::vector<GlDeviceInfo> result;
  // Probing makes each context current in turn; put back whatever the caller had.
  const EGLDisplay previous_display = eglGetCurrentDisplay();
  const EGLContext previous_context = eglGetCurrentContext();
  const EGLSurface previous_draw = eglGetCurrentSurface(EGL_DRAW);
  const EGLSurface previous_read = eglGetCurrentSurface(EGL_READ);
  for (const Candidate& c : enumerate_candidates(api, notes)) {
    GlDeviceInfo info;
    info.name = c.name;
    info.software = c.software;
    std::string why;
    if (auto opened = try_open(api, c, why)) {
      info.usable = true;
      info.renderer = opened->renderer;
      info.software = info.software || info.renderer.find("llvmpipe") != std::string::npos ||
                      info.renderer.find("softpipe") != std::string::npos;
      close_opened(*opened);
    } else {
      info.renderer = why;
    }
    result.push_back(std::move(info));
  }
  if (previous_context != EGL_NO_CONTEXT) {
    eglMakeCurrent(previous_display, previous_draw, previous_read, previous_context);
  }
  return result;
}

}  // namespace fx
