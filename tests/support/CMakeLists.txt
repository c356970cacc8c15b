add_library(nvd_gpu_test_main STATIC gpu_test_main.cpp)
target_link_libraries(nvd_gpu_test_main PUBLIC nvd_engine GTest::gtest)
