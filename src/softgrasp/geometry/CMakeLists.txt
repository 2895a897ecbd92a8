target_sources(softgrasp PRIVATE polytope_depth.cpp)
