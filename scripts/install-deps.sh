#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs every package fxplorer needs on Debian 12 (bookworm). Idempotent: re-running
# only installs what is missing. All third-party code comes from Debian; nothing is vendored.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # the fuzz preset: clang with libFuzzer and the sanitizer runtimes (docs/fuzzing.md)
  clang-14 libclang-rt-14-dev
  # scripts/check-format.sh (.clang-format)
  clang-format-14
  # libraries named by the product card and DESIGN.md
  glslang-dev glslang-tools
  libglfw3-dev libglm-dev libtinygltf-dev libopenimageio-dev
  nlohmann-json3-dev libimgui-dev libepoxy-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # headless and windowed rendering without a GPU (Mesa llvmpipe, Xvfb)
  libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev mesa-utils xvfb xauth
  # the viewer's TrueType UI and canvas text (DejaVu Sans)
  fonts-dejavu-core
  # animation: video encoding (render --video, fxplorer video) and the Slurm farm test
  ffmpeg slurm-wlm munge
  # the exported web page's test (tests/web, ctest -L web): headless Chromium (WebGL2 through
  # SwiftShader) driven by Node over the DevTools protocol
  chromium nodejs
  # iinfo: the EXR passes test reads the channel names as a compositor's tools list them
  openimageio-tools
  # the Debian package (scripts/package.sh, scripts/test-package.sh): dpkg-shlibdeps and file for
  # CPack's computed Depends, lintian, and what the installed package's test reads with
  dpkg-dev file lintian man-db desktop-file-utils shared-mime-info libglib2.0-bin
  # fxplorer import's tests and docs/import.md: Mandelbulber2's example scenes and its own
  # renders of them (mandelbulber2 --nogui) to compare against; only run, nothing of it is copied
  mandelbulber2
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
