target_sources(softgrasp PRIVATE paper_experiment.cpp)
