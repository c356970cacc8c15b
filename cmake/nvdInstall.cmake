# Install rules of the nvd libraries, headers, executable and CMake package (docs/embedding.md).
# Included once from the top-level CMakeLists.txt, after every stage folder has been added, so
# it sees every target that this configuration builds (NVD_MODULES may be a subset).
#
#   P/bin/nvd                        the CLI
#   P/include/nvd/<stage>/*.h        public headers, source layout kept (#include "grid/udf.h");
#                                    nvd_options puts P/include/nvd on every target's include path
#   P/lib/libnvd_<stage>.a           stage libraries (static, see below)
#   P/lib/cmake/nvd/                 nvdConfig.cmake, nvdConfigVersion.cmake, nvdTargets.cmake
#
# Static libraries: the stages are already STATIC (the CLI and the tests link them that way),
# the embedded SPIR-V lives in nvd_shaders as plain data that the linker keeps because the
# engine's shader registry references it, and a static link leaves an application (or the
# Python module) with no runtime search path or symbol-visibility questions. They are built
# position-independent (CMAKE_POSITION_INDEPENDENT_CODE), so a shared object can take them in.
#
# Public headers: every header of every installed stage folder. The stages are libraries that
# are used and tested one by one (docs/architecture.md), their headers include each other
# (fit/ -> eval/, cad/; grid/ -> engine/, net/), so a hand-picked subset would break includes.
# Not installed: cli/ (the executable's own), bench/ (never, and with it the GPL CGAL
# baseline), tests/.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(NVD_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/nvd)
set(NVD_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/nvd)

# Stage libraries: one per NVD_MODULES folder that built a library named nvd_<folder>, plus
# the Vulkan U-Net library that engine/ops builds and the fitters' library of fit/primitives. A module added later (e.g. render/) is
# picked up by the same rule.
set(nvd_installed_libraries "")
foreach(dir ${NVD_MODULES})
  if(TARGET nvd_${dir})
    list(APPEND nvd_installed_libraries nvd_${dir})
  endif()
endforeach()
foreach(sublibrary nvd_engine_unet nvd_fit_primitives nvd_fit_model nvd_fit_cells nvd_fit_topology nvd_fit_brep nvd_fit_output)
  if(TARGET ${sublibrary})
    list(APPEND nvd_installed_libraries ${sublibrary})
  endif()
endforeach()

# One INTERFACE target for applications: nvd::nvd pulls in every stage and, through them,
# Vulkan, Eigen, TBB, OpenCASCADE, nlohmann_json and Threads. (`nvd` is the executable's name,
# hence the export name.)
add_library(nvd_library INTERFACE)
set_target_properties(nvd_library PROPERTIES EXPORT_NAME nvd)
target_link_libraries(nvd_library INTERFACE ${nvd_installed_libraries} nvd_options)
add_library(nvd::nvd ALIAS nvd_library)

install(TARGETS nvd_options nvd_library ${nvd_installed_libraries}
        EXPORT nvdTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# Headers of the folders whose library is installed (engine/ brings engine/ops/ with it).
foreach(dir ${NVD_MODULES})
  if(TARGET nvd_${dir} AND NOT dir STREQUAL "shaders" AND IS_DIRECTORY ${PROJECT_SOURCE_DIR}/${dir})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${NVD_INSTALL_INCLUDEDIR}/${dir}
            FILES_MATCHING PATTERN "*.h")
  endif()
endforeach()

if(TARGET nvd)
  install(TARGETS nvd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# Dependencies that only some stages bring, for nvdConfig.cmake's find_dependency calls.
if(TARGET nvd_cad OR TARGET nvd_synth OR TARGET nvd_fit)
  set(NVD_INSTALL_HAS_OCC ON)
else()
  set(NVD_INSTALL_HAS_OCC OFF)
endif()
if(TARGET nvd_render)
  set(NVD_INSTALL_HAS_RENDER ON)
else()
  set(NVD_INSTALL_HAS_RENDER OFF)
endif()

install(EXPORT nvdTargets NAMESPACE nvd:: DESTINATION ${NVD_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/nvdConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/nvdConfig.cmake
                              INSTALL_DESTINATION ${NVD_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/nvdConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/nvdConfig.cmake ${PROJECT_BINARY_DIR}/cmake/nvdConfigVersion.cmake
        DESTINATION ${NVD_INSTALL_CMAKEDIR})
