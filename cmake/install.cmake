# Installation (`cmake --install BUILD --prefix P`) and the Debian package (`cpack -G DEB` in the
# build folder); README.md "Install" says how the program finds its data.
install(TARGETS rlpr-lab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/maps/ DESTINATION ${RLPR_INSTALL_DATA_DIR}/maps)
if(EXISTS ${PROJECT_SOURCE_DIR}/experiments)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/experiments/
    DESTINATION ${RLPR_INSTALL_DATA_DIR}/experiments)
endif()
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
# The fonts are compiled into the binary; their licence travels with it.
install(FILES ${PROJECT_SOURCE_DIR}/assets/fonts/LICENSE
  DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME LICENSE.DejaVu-fonts)

set(CPACK_PACKAGE_NAME rlpr-lab)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Qualitative spatial abstraction in reinforcement learning (le-RLPR, TSTC, APSST, SITSA)")
set(CPACK_PACKAGE_DESCRIPTION
  "A disc robot in a Box2D office learns navigation with Q(lambda) on le-RLPR, with a map editor, live view and a headless command line (EGL, PNG, MP4).")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "rlpr-lab maintainers")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Shared libraries from dpkg-shlibdeps; the Mesa EGL and GL drivers are loaded at run time
# (headless rendering and the window), so no library names them.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb")
include(CPack)
