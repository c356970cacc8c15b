# One executable; every cli/cmd_*.cpp registers one sub-command.
file(GLOB NVD_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# `nvd render` and reconstruct's previews need render/ (absent from an older NVD_MODULES cache).
if(NOT TARGET nvd_render)
  list(FILTER NVD_CLI_SOURCES EXCLUDE REGEX "cmd_render\\.cpp$")
endif()
# `nvd dataset` needs the patch builder (train/, absent from an older NVD_MODULES cache).
if(NOT TARGET nvd_train_dataset)
  list(FILTER NVD_CLI_SOURCES EXCLUDE REGEX "cmd_dataset\\.cpp$")
endif()
add_executable(nvd ${NVD_CLI_SOURCES})
set_target_properties(nvd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(nvd PRIVATE nvd_options CLI11::CLI11)
foreach(lib nvd_core nvd_engine nvd_io nvd_normals nvd_net nvd_grid nvd_cad nvd_synth nvd_eval nvd_fit nvd_fit_output nvd_pipeline nvd_render
    nvd_train_data nvd_train_dataset)
  if(TARGET ${lib})
    target_link_libraries(nvd PRIVATE ${lib})
  endif()
endforeach()
if(TARGET nvd_render)
  target_compile_definitions(nvd PRIVATE NVD_CLI_HAVE_RENDER=1)
endif()
