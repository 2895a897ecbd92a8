target_sources(softgrasp_io PRIVATE scene_file.cpp)
