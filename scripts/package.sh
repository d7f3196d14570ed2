#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the Debian package: the two executables, the manual page and the completion (build/release,
# nothing else), then CPack from the install rules (cmake/install.cmake, cmake/packaging.cmake).
# Prints the package's path: build/release/package/fxplorer_<version>_amd64.deb. Install it with
#   sudo apt-get install ./build/release/package/fxplorer_*_amd64.deb
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh release fxplorer fxplorer_cli_docs fxplorer_changelog >&2
rm -rf build/release/package
cpack --config build/release/CPackConfig.cmake -B build/release/package >&2
rm -rf build/release/package/_CPack_Packages  # CPack's staging tree
ls build/release/package/fxplorer_*_amd64.deb
