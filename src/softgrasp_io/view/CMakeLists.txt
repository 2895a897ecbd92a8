# The view document of the browser viewer (format "softgrasp.view", docs/viewer.md); its
# "generator" names the project version.
target_sources(softgrasp_io PRIVATE view_document.cpp)
set_source_files_properties(view_document.cpp TARGET_DIRECTORY softgrasp_io PROPERTIES
  COMPILE_DEFINITIONS "SOFTGRASP_VERSION=\"${PROJECT_VERSION}\"")
