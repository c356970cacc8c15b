# Smoke test of the CGAL RANSAC baseline (bench/ransac): runs the nvd-ransac executable end
# to end and links its GPL bench library for the projection maths. Added from
# tests/CMakeLists.txt only when the nvd-ransac target exists.
nvd_add_test(test_ransac_baseline SOURCES test_ransac_baseline.cpp
             LIBS nvd_bench_ransac nvd_io nvd_eval nlohmann_json::nlohmann_json)
target_compile_definitions(test_ransac_baseline PRIVATE NVD_RANSAC_EXE="$<TARGET_FILE:nvd-ransac>")
add_dependencies(test_ransac_baseline nvd-ransac)
