# The `nvd` Python module (pybind11 + numpy from Debian). Optional: without pybind11, or
# without the stages it calls, it is skipped with a message.
if(NOT (TARGET nvd_grid AND TARGET nvd_fit_output AND TARGET nvd_io AND TARGET nvd_pipeline))
  message(STATUS "python: the grid, fit, io and pipeline stages are not all configured; the nvd module is skipped")
  return()
endif()

# Debian's pybind11 and numpy are packaged for the system interpreter, so that is the
# default even when another python3 (pyenv, conda) comes first on PATH; -DPython3_EXECUTABLE
# picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "python: pybind11 or the Python headers not found (apt-get install pybind11-dev python3-dev); the nvd module is skipped")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE nvd_numpy_missing
                OUTPUT_QUIET ERROR_QUIET)
if(nvd_numpy_missing)
  message(STATUS "python: ${Python3_EXECUTABLE} cannot import numpy (apt-get install python3-numpy); the nvd module is skipped")
  return()
endif()

# NO_EXTRAS: no link-time optimisation of the module (it would redo the link serially on
# every build for no measurable gain: the work is in the stage libraries).
pybind11_add_module(nvd_python MODULE NO_EXTRAS module.cpp arrays.cpp pipeline.cpp)
set_target_properties(nvd_python PROPERTIES OUTPUT_NAME nvd LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(nvd_python PRIVATE NVD_VERSION="${PROJECT_VERSION}")
# tests/python runs the module with the interpreter it was built for.
set_target_properties(nvd_python PROPERTIES NVD_PYTHON_INTERPRETER ${Python3_EXECUTABLE})
target_link_libraries(nvd_python PRIVATE nvd_options nvd_io nvd_grid nvd_fit nvd_fit_output nvd_pipeline nvd_engine nvd_net nlohmann_json::nlohmann_json)
# The stage archives are linked in whole; their symbols stay private to the module so they
# cannot interpose on another extension's copies of the same libraries (Eigen, nlohmann_json).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(nvd_python PRIVATE -Wl,--exclude-libs,ALL)
endif()
message(STATUS "python: building the nvd module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

# Installed as <prefix>/lib/python3/dist-packages/nvd.*.so (Debian's folder for /usr; with
# another prefix put that folder on PYTHONPATH).
set(NVD_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "install folder of the nvd Python module, relative to the prefix")
install(TARGETS nvd_python LIBRARY DESTINATION ${NVD_PYTHON_INSTALL_DIR})
