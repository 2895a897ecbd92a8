softgrasp_add_test(test_grasp contact_detection_test.cpp grasp_analysis_test.cpp pad_contact_test.cpp
                   pad_contact_fields_test.cpp paper_experiment_test.cpp)
# the human-hand pinch (issue 7 item 5): thumb and index pads from the parametric thumb, gmsh
softgrasp_add_test(test_grasp_human_pinch human_pinch_test.cpp)
# per-tet pad materials (skin layers) through the pipeline and the human pinch (issue 7)
softgrasp_add_test(test_grasp_pad_layers pad_layers_test.cpp)
# the grip-force sweep (grasp/grip_sweep.hpp): re-analyses at scaled grip totals
softgrasp_add_test(test_grasp_grip_sweep grip_sweep_test.cpp)
