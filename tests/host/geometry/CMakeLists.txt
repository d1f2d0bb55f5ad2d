vlp_add_gtest(geometry_tests SOURCES receiver_model_test.cpp LIBS vlp_geometry Ceres::ceres)
