target_sources(softgrasp PRIVATE pad_contact.cpp paper_experiment.cpp)
