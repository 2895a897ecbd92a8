# softgrasp_studies: what the CLI commands compute, as library calls a user makes without the
# CLI — the fingertip contact study (finger, material, rigid body, forces → samples, power-law
# fits, limit surface, MuJoCo export), the human thumb experiment, the paper reproduction. It sits
# on top of the core (softgrasp) and the file formats (softgrasp_io: a study may read a mesh or a
# data file); the CLI (apps/) and the Python module call it, it calls neither. Headers:
# include/softgrasp/studies/ (namespace softgrasp::studies), no third-party type but Eigen.
find_package(Threads REQUIRED)  # the sensitivity grid's cells run on std::thread
add_library(softgrasp_studies power_law_fit.cpp contact_study.cpp hertz_reference.cpp
            mujoco_export.cpp study_input_error.cpp thumb_study.cpp paper_reproduction.cpp
            sensitivity_grid.cpp link_tip_pad.cpp paper_grid.cpp dlr_hand_pinch.cpp)
add_library(softgrasp::studies ALIAS softgrasp_studies)
target_link_libraries(softgrasp_studies PUBLIC softgrasp softgrasp_io
                      PRIVATE fmt::fmt Threads::Threads softgrasp_warnings)
