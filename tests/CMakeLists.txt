find_package(GTest REQUIRED)
include(GoogleTest)

# nvd_add_test(NAME SOURCES a.cpp b.cpp LIBS nvd_io ... [GPU])
# GPU tests run under lavapipe with the Khronos validation layer and synchronization
# validation on; any validation message of error severity fails the test.
function(nvd_add_test name)
  cmake_parse_arguments(T "GPU" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE nvd_options GTest::gtest ${T_LIBS})
  if(T_GPU)
    target_link_libraries(${name} PRIVATE nvd_gpu_test_main)
    set(env "NVD_VALIDATION=1;LP_NUM_THREADS=2")
    if(NVD_SANITIZE_GPU_NO_LEAKS)  # make sanitize: see README "Sanitizers and fuzzing"
      list(APPEND env "ASAN_OPTIONS=detect_leaks=0")
    endif()
  else()
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
    set(env "")
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                       PROPERTIES ENVIRONMENT "${env}" TIMEOUT 600 DISCOVERY_TIMEOUT 60)
endfunction()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/support/CMakeLists.txt)
  add_subdirectory(support)
endif()
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${test_dirs})
  get_filename_component(n ${d} NAME)
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt AND NOT n STREQUAL "support" AND n IN_LIST NVD_MODULES)
    add_subdirectory(${d})
  endif()
endforeach()
# The Vulkan U-Net tests live apart from tests/engine because they also need net/.
if(TARGET nvd_engine_unet AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vkunet/CMakeLists.txt)
  add_subdirectory(vkunet)
endif()

# The GPU kit's local run (bench/gpu/): needs nvd-bench-kit and the GPU tests above.
if(TARGET nvd-bench-kit AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gpukit/CMakeLists.txt)
  add_subdirectory(gpukit)
endif()

# The nvd executable itself.
if(TARGET nvd AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# The CGAL RANSAC baseline is a bench executable (bench/ransac), not a module; its smoke
# test is added whenever that target was configured.
if(TARGET nvd-ransac AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ransac/CMakeLists.txt AND NOT "ransac" IN_LIST NVD_MODULES)
  add_subdirectory(ransac)
endif()

# The installed package (cmake --install, examples/embed built against it) and the Python
# module: not stage folders, so added here when what they test was configured.
if(TARGET nvd_library AND TARGET nvd AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/install/CMakeLists.txt)
  add_subdirectory(install)
endif()
if(TARGET nvd_python AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()

# ---- Sanitized subset (issue 15) ------------------------------------------------------------
# The io/, core/, net weight-file and Levenberg-Marquardt tests (plus the fuzz regressions) are
# built a second time with AddressSanitizer + UndefinedBehaviorSanitizer against sanitized copies
# of the libraries they test (nvd_*_asan, compiled from the same sources), and run in
# `make test` as <Suite>.<Test>.asan. `make sanitize` builds the whole suite sanitized instead (and turns this
# off). -O1 keeps the extra compile time small.
option(NVD_ASAN_SUBSET "Also build and run the io/core/net-weights/LM tests under ASan+UBSan" ON)
if(NVD_ASAN_SUBSET AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(nvd_asan_flags -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  set(nvd_asan_env "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0"
                   "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
                   "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")

  # nvd_add_asan_library(original [ONLY a.cpp ...] [LIBS ...]): <original>_asan, a sanitized
  # static library of the original's sources (or of the ONLY ones, relative to its folder).
  function(nvd_add_asan_library original)
    cmake_parse_arguments(A "" "" "ONLY;LIBS" ${ARGN})
    get_target_property(dir ${original} SOURCE_DIR)
    if(A_ONLY)
      set(sources ${A_ONLY})
    else()
      get_target_property(sources ${original} SOURCES)
    endif()
    set(abs "")
    foreach(s ${sources})
      if(IS_ABSOLUTE ${s})
        list(APPEND abs ${s})
      else()
        list(APPEND abs ${dir}/${s})
      endif()
    endforeach()
    add_library(${original}_asan STATIC ${abs})
    target_compile_options(${original}_asan PRIVATE ${nvd_asan_flags} -O1)
    target_link_libraries(${original}_asan PUBLIC nvd_options ${A_LIBS})
    target_link_options(${original}_asan INTERFACE ${nvd_asan_flags})
  endfunction()

  # nvd_add_asan_test(original_test LIBS ...): same sources as the test, sanitized libraries.
  function(nvd_add_asan_test original)
    cmake_parse_arguments(A "" "" "LIBS" ${ARGN})
    if(NOT TARGET ${original})
      return()
    endif()
    get_target_property(dir ${original} SOURCE_DIR)
    get_target_property(sources ${original} SOURCES)
    set(abs "")
    foreach(s ${sources})
      list(APPEND abs ${dir}/${s})
    endforeach()
    add_executable(${original}_asan ${abs})
    target_compile_options(${original}_asan PRIVATE ${nvd_asan_flags} -O1)
    target_include_directories(${original}_asan PRIVATE ${dir})
    target_link_libraries(${original}_asan PRIVATE nvd_options GTest::gtest GTest::gtest_main ${A_LIBS})
    target_link_options(${original}_asan PRIVATE ${nvd_asan_flags})
    gtest_discover_tests(${original}_asan WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} TEST_SUFFIX .asan
                         PROPERTIES ENVIRONMENT "${nvd_asan_env}" TIMEOUT 600 DISCOVERY_TIMEOUT 60)
  endfunction()

  if(TARGET nvd_core AND TARGET nvd_io)
    nvd_add_asan_library(nvd_core)
    nvd_add_asan_library(nvd_io LIBS nvd_core_asan nlohmann_json::nlohmann_json)
    foreach(t test_core_kd_tree test_core_closest_point_on_triangle)
      nvd_add_asan_test(${t} LIBS nvd_core_asan)
    endforeach()
    foreach(t test_io_ply test_io_npy test_io_formats test_io_validate test_io_corruption test_io_fuzz_regressions
        test_io_atomic_output_folder)
      nvd_add_asan_test(${t} LIBS nvd_io_asan)
    endforeach()
  endif()
  if(TARGET nvd_net AND TARGET nvd_core_asan)
    # The weight file reader only (not the CPU network reference, too slow under ASan).
    nvd_add_asan_library(nvd_net ONLY architecture.cpp weights.cpp LIBS nvd_core_asan)
    foreach(t test_net_weights test_net_fuzz_regressions)
      nvd_add_asan_test(${t} LIBS nvd_net_asan)
    endforeach()
  endif()
  # Levenberg-Marquardt is header-only. The fitters themselves (fit_*.cpp) would add about
  # 4 CPU-minutes of sanitized Eigen code to every CI build, and one of their tests is a timing
  # test; they are covered by `make sanitize` instead.
  nvd_add_asan_test(test_fit_levenberg_marquardt)
endif()
# ---- end of the sanitized subset --------------------------------------------------------------
