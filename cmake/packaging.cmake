# Debian packages with CPack: `cpack -G DEB` in the build directory writes
#   tiltsim_<version>_<arch>.deb      the runtime component (cmake/install.cmake): /usr/bin/tiltsim,
#                                     /usr/share/tiltsim, the man page and the bash completion;
#                                     Depends computed by dpkg-shlibdeps (package dpkg-dev)
#   tiltsim-dev_<version>_<arch>.deb  the development component: the static library, the headers
#                                     and the CMake package; Depends on tiltsim and on the -dev
#                                     packages its users compile and link against
set(CPACK_PACKAGE_NAME tiltsim)
set(CPACK_PACKAGE_VENDOR "The tiltsim authors")
set(CPACK_PACKAGE_CONTACT "The tiltsim authors")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_COMPONENTS_ALL runtime development)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "The tiltsim authors")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME tiltsim)
# Each description: its first line is the package summary, the rest the long description.
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION
    "Batch simulator of a single-axis tilting-rotor quadcopter
tiltsim flies scenarios (YAML: a vehicle, controller gains, a reference trajectory) through the
paper's nonlinear model and controller and writes CSV time series and run summaries. It also
solves trims, tabulates the attitude envelope, compares runs and runs many scenarios in one
process. Shipped scenarios and configs are in /usr/share/tiltsim.")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME tiltsim-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "tiltsim (= ${PROJECT_VERSION}), libeigen3-dev (>= 3.3), libyaml-cpp-dev, libfmt-dev")
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION
    "Batch simulator of a tilting-rotor quadcopter (library and headers)
The simulation library of tiltsim (static), its C++17 headers and its CMake package:
find_package(tiltsim 0.2 REQUIRED) and target_link_libraries(... tiltsim::core).")

include(CPack)
