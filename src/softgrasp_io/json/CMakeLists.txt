# The JSON documents of the CLI and the Python module: the contacts file, the quality and grasp
# reports, the human fingerpad data file.
target_sources(softgrasp_io PRIVATE quality_file.cpp quality_report.cpp grasp_report.cpp
               human_fingerpad_file.cpp)
