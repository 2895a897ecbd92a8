# Mesh files (OBJ, STL, PLY, OFF) through assimp; assimp stays private to softgrasp_io.
find_package(assimp CONFIG REQUIRED)
target_sources(softgrasp_io PRIVATE mesh_file.cpp format_checks.cpp)
target_link_libraries(softgrasp_io PRIVATE assimp::assimp)
