# The Python module `fpx` (pybind11 from Debian): build/python/fpx*.so, importable
# with PYTHONPATH=build/python; installed into the Python's dist-packages.
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(fpx_python MODULE NO_EXTRAS
  src/module.cpp src/bind_plan.cpp src/bind_explore.cpp src/bind_eval.cpp src/python_planner.cpp)
target_link_libraries(fpx_python PRIVATE fpx::geometry fpx::floorplan fpx::coverage fpx::render
                                         fpx::explorer fpx::evaluation)
set_target_properties(fpx_python PROPERTIES OUTPUT_NAME fpx
                                            LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
fpx_warnings(fpx_python)
set(FPX_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE PATH
    "Where cmake --install puts the Python module (relative to the prefix)")
install(TARGETS fpx_python LIBRARY DESTINATION ${FPX_PYTHON_INSTALL_DIR})
