# cmake --install BUILD --prefix P: the fpx binary in P/bin, the static libraries
# and public headers, the assets in P/share/fpx/assets and the package
# (P/lib/cmake/fpx: fpxConfig.cmake, targets fpx::<module>).
include(CMakePackageConfigHelpers)
set(FPX_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fpx)
set(FPX_INSTALL_ASSETSDIR ${CMAKE_INSTALL_DATADIR}/fpx/assets)

install(DIRECTORY ${CMAKE_SOURCE_DIR}/assets/ DESTINATION ${FPX_INSTALL_ASSETSDIR})
install(EXPORT fpxTargets NAMESPACE fpx:: DESTINATION ${FPX_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/fpxConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/fpxConfig.cmake
                              INSTALL_DESTINATION ${FPX_INSTALL_CMAKEDIR}
                              PATH_VARS FPX_INSTALL_ASSETSDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/fpxConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/fpxConfig.cmake ${CMAKE_BINARY_DIR}/fpxConfigVersion.cmake
        DESTINATION ${FPX_INSTALL_CMAKEDIR})
