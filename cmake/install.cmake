# What `cmake --install` puts under the prefix (GNUInstallDirs), in two components that the
# Debian packages follow (cmake/packaging.cmake):
#   runtime      bin/tiltsim, share/tiltsim/{configs,scenarios,docs}, README.md and LICENSE there
#                too, the man page (share/man/man1/tiltsim.1.gz, when help2man is found) and the
#                bash completion (share/bash-completion/completions/tiltsim)
#   development  lib/libtiltsim_core.a, include/tiltsim/, and the CMake package
#                lib/cmake/tiltsim/ (find_package(tiltsim 0.2 REQUIRED), target tiltsim::core)
# Shipped scenarios name their vehicle and gains relative to themselves (../configs/...), so the
# installed ones run from any directory.
include(CMakePackageConfigHelpers)

set(TILTSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tiltsim)
set(TILTSIM_DATA_DIR ${CMAKE_INSTALL_DATADIR}/tiltsim)

install(TARGETS tiltsim EXPORT tiltsimTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS tiltsim_core EXPORT tiltsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/include/tiltsim/core/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tiltsim/core COMPONENT development)

install(EXPORT tiltsimTargets NAMESPACE tiltsim:: DESTINATION ${TILTSIM_CMAKE_DIR}
        COMPONENT development)
configure_package_config_file(cmake/tiltsimConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/tiltsimConfig.cmake
                              INSTALL_DESTINATION ${TILTSIM_CMAKE_DIR})
# SameMajorVersion: find_package(tiltsim 0.2) accepts 0.2.0 and any later 0.y, not 1.x.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/tiltsimConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/tiltsimConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/tiltsimConfigVersion.cmake
        DESTINATION ${TILTSIM_CMAKE_DIR} COMPONENT development)

install(DIRECTORY configs scenarios docs DESTINATION ${TILTSIM_DATA_DIR} COMPONENT runtime)
install(FILES README.md LICENSE DESTINATION ${TILTSIM_DATA_DIR} COMPONENT runtime)
install(FILES packaging/bash_completion/tiltsim
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions COMPONENT runtime)

# The man page, from `tiltsim --help` and `tiltsim --version` (help2man, Debian package help2man),
# packaging/tiltsim.h2m and a SUBCOMMANDS section with every `tiltsim SUB --help`
# (packaging/man_subcommands.sh); built only when help2man is found. tiltsim runs from PATH so
# that its usage lines name `tiltsim`, not the build directory.
find_program(TILTSIM_HELP2MAN help2man)
if(TILTSIM_HELP2MAN)
  set(TILTSIM_MAN_PAGE ${PROJECT_BINARY_DIR}/man/tiltsim.1)
  set(TILTSIM_MAN_PATH "PATH=$<TARGET_FILE_DIR:tiltsim>:$ENV{PATH}")
  add_custom_command(
    OUTPUT ${TILTSIM_MAN_PAGE}.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -E env ${TILTSIM_MAN_PATH} bash
            ${PROJECT_SOURCE_DIR}/packaging/man_subcommands.sh tiltsim
            ${PROJECT_BINARY_DIR}/man/subcommands.h2m
    COMMAND ${CMAKE_COMMAND} -E env ${TILTSIM_MAN_PATH}
            ${TILTSIM_HELP2MAN} --no-info --section=1
            "--name=batch simulator of a tilting-rotor quadcopter"
            --include=${PROJECT_BINARY_DIR}/man/subcommands.h2m
            --include=${PROJECT_SOURCE_DIR}/packaging/tiltsim.h2m --output=${TILTSIM_MAN_PAGE}
            tiltsim
    COMMAND gzip -9nf ${TILTSIM_MAN_PAGE}
    DEPENDS tiltsim ${PROJECT_SOURCE_DIR}/packaging/tiltsim.h2m
            ${PROJECT_SOURCE_DIR}/packaging/man_subcommands.sh
    COMMENT "Generating the man page man/tiltsim.1.gz (help2man)"
    VERBATIM)
  add_custom_target(tiltsim_man ALL DEPENDS ${TILTSIM_MAN_PAGE}.gz)
  install(FILES ${TILTSIM_MAN_PAGE}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
else()
  message(STATUS "help2man not found: no man page (the Debian package help2man adds it)")
endif()
