file(GLOB FPX_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fpx/*.cpp)
add_executable(fpx ${FPX_APP_SOURCES})
target_link_libraries(fpx PRIVATE fpx::geometry fpx::floorplan fpx::coverage fpx::render
                                  fpx::explorer fpx::evaluation CLI11::CLI11
                                  nlohmann_json::nlohmann_json)
fpx_warnings(fpx)
install(TARGETS fpx RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
