softgrasp_add_test(test_grasp contact_detection_test.cpp grasp_analysis_test.cpp pad_contact_test.cpp
                   paper_experiment_test.cpp)
