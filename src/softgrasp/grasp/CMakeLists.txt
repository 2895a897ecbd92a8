target_sources(softgrasp PRIVATE contact_detection.cpp grasp_analysis.cpp grip_sweep.cpp
               human_pinch.cpp pad_contact.cpp paper_experiment.cpp scene.cpp)
