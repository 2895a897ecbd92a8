# Tests of softgrasp_studies (include/softgrasp/studies/), one file per header.
softgrasp_add_test(test_studies power_law_fit_test.cpp)
target_link_libraries(test_studies PRIVATE softgrasp_studies)
