# SPDX-License-Identifier: MIT
# The Debian package, built by CPack from the install rules (cmake/install.cmake) with prefix
# /usr: `scripts/package.sh` writes build/release/fxplorer_<version>_amd64.deb. Its Depends are
# computed from the executables' shared libraries (dpkg-shlibdeps) plus what they open by path:
# the viewer's font. docs/packaging.md says what lintian reports and why.

set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "fxplorer")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "The fxplorer authors")
set(CPACK_PACKAGE_CONTACT "The fxplorer authors <fxplorer@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")  # fxplorer_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# Opened by path, not linked: the viewer's UI font; a GL driver for EGL and GLX (Mesa's llvmpipe
# renders without a GPU); ffmpeg for --video, Xvfb for the viewer on a server.
# Opened by path or loaded at run time, so dpkg-shlibdeps cannot see them: the viewer's UI font;
# libEGL and libGL (glvnd: libepoxy and GLFW load them) with a vendor driver behind them (Mesa's,
# or a GPU vendor's); Mesa's DRI drivers for llvmpipe without a GPU; ffmpeg for --video, Xvfb for
# the viewer on a server.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, libegl1, libgl1, libegl-mesa0 | libegl-vendor")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri, libglx-mesa0")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "ffmpeg, xvfb")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "node-graph fractal composer")
# The extended description, wrapped as Debian's control files want (CPack indents each line).
set(CPACK_PACKAGE_DESCRIPTION "fxplorer composes 3D fractals from nodes: fractal distance estimators
(Mandelbulb, Mandelbox, quaternion Julia, Sierpinski), space folds for
hybrids, orbit traps, lighting, glow and fog. A code generator turns the
graph into one GLSL fragment shader, checked with glslang, rendered by
sphere tracing in a viewer with a node editor or headless from the
command line (EGL; Mesa's llvmpipe without a GPU). Renders carry the
graph they show; shaders export for OpenGL 4.5 and Shadertoy.")
include(CPack)
