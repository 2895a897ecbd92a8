# Tests of softgrasp_studies (include/softgrasp/studies/), one file per header.
softgrasp_add_test(test_studies power_law_fit_test.cpp)
target_link_libraries(test_studies PRIVATE softgrasp_studies)
# the fingertip contact study (FEM solves: a few seconds)
softgrasp_add_test(test_studies_contact contact_study_test.cpp)
target_link_libraries(test_studies_contact PRIVATE softgrasp_studies)
# the paper's Table I and trends (no FEM) and the human thumb experiment (level 0, gmsh)
softgrasp_add_test(test_studies_thumb_paper paper_reproduction_test.cpp thumb_study_test.cpp)
target_link_libraries(test_studies_thumb_paper PRIVATE softgrasp_studies)
