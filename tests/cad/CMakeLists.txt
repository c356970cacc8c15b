nvd_add_test(test_cad_ground_truth SOURCES test_ground_truth.cpp LIBS nvd_cad nvd_io TKFillet)
nvd_add_test(test_cad_voronoi_labels SOURCES test_voronoi_labels.cpp LIBS nvd_cad TKFillet TKBO)
