# SPDX-License-Identifier: MIT
# `cmake --install build/release --prefix P`: the program, its shipped graphs, docs and desktop
# integration under P (docs/packaging.md lists the layout). Nothing installed names the source or
# build tree: fxplorer finds fxplorer-gl and share/fxplorer relative to itself, so the prefix can
# move. The Debian package (cmake/packaging.cmake) is these same rules with P = /usr.

set(FX_SHARE_DIR "${CMAKE_INSTALL_DATADIR}/fxplorer")
set(FX_DESKTOP_DIR "${PROJECT_SOURCE_DIR}/editor/desktop")

install(TARGETS fxplorer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(TARGETS fxplorer-gl RUNTIME DESTINATION "${CMAKE_INSTALL_LIBEXECDIR}/fxplorer")

# The example graphs and the node library's sources (read-only references: the program carries
# the nodes built in; the viewer opens these graphs as templates).
install(DIRECTORY "${PROJECT_SOURCE_DIR}/graphs/" DESTINATION "${FX_SHARE_DIR}/graphs"
        FILES_MATCHING PATTERN "*.json")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/nodes/" DESTINATION "${FX_SHARE_DIR}/nodes"
        FILES_MATCHING PATTERN "*.json" PATTERN "*.glsl")

# The guides. The licence travels as the Debian-style copyright file, which holds its text and
# the licences of what fxplorer links.
file(GLOB FX_DOC_FILES "${PROJECT_SOURCE_DIR}/docs/*.md" "${PROJECT_SOURCE_DIR}/docs/*.png")
install(FILES "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/CHANGELOG.md" ${FX_DOC_FILES}
              "${PROJECT_SOURCE_DIR}/cmake/debian/copyright" DESTINATION "${CMAKE_INSTALL_DOCDIR}")
# Debian's changelog.gz: one entry per version that points at CHANGELOG.md.
configure_file("${PROJECT_SOURCE_DIR}/cmake/debian/changelog.in" "${PROJECT_BINARY_DIR}/changelog" @ONLY)
set(FX_CHANGELOG_GZ "${PROJECT_BINARY_DIR}/changelog.gz")
add_custom_command(
  OUTPUT "${FX_CHANGELOG_GZ}"
  COMMAND gzip -9 -n -c "${PROJECT_BINARY_DIR}/changelog" > "${FX_CHANGELOG_GZ}"
  DEPENDS "${PROJECT_BINARY_DIR}/changelog")
add_custom_target(fxplorer_changelog ALL DEPENDS "${FX_CHANGELOG_GZ}")
install(FILES "${FX_CHANGELOG_GZ}" DESTINATION "${CMAKE_INSTALL_DOCDIR}")

# The manual page and the bash completion, written from the command line (editor/CMakeLists.txt).
install(FILES "${PROJECT_BINARY_DIR}/editor/fxplorer.1.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
install(FILES "${PROJECT_BINARY_DIR}/editor/fxplorer.bash-completion" DESTINATION "${CMAKE_INSTALL_DATADIR}/bash-completion/completions"
        RENAME fxplorer)

# Desktop integration: the menu entry, the graph file type (by name and by content), the
# thumbnailer file managers run, and the icon fxplorer drew (scripts/make-icons.sh).
install(FILES "${FX_DESKTOP_DIR}/fxplorer.desktop" DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
install(FILES "${FX_DESKTOP_DIR}/fxplorer-mime.xml" DESTINATION "${CMAKE_INSTALL_DATADIR}/mime/packages"
        RENAME fxplorer.xml)
install(FILES "${FX_DESKTOP_DIR}/fxplorer.thumbnailer" DESTINATION "${CMAKE_INSTALL_DATADIR}/thumbnailers")
foreach(size 16 24 32 48 64 128 256)
  install(FILES "${FX_DESKTOP_DIR}/icons/fxplorer-${size}.png"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps" RENAME fxplorer.png)
endforeach()
