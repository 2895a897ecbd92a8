softgrasp_add_test(test_core error_test.cpp)
