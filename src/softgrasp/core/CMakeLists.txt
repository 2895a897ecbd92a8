target_sources(softgrasp PRIVATE error.cpp)
