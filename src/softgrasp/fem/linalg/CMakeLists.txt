# fem/linalg: the sparse Cholesky factorization (CHOLMOD or Eigen), half solves of its factor and
# projected conjugate gradients (all private to the library). Uses Eigen only.
target_sources(softgrasp PRIVATE
  sparse_cholesky.cpp)

# CHOLMOD (SuiteSparse, Debian libsuitesparse-dev) through Eigen's CholmodSupport; Debian's
# SuiteSparse 5 ships no CMake config, so find it by hand. Without it the FEM falls back to
# Eigen's SimplicialLDLT (about 15x slower, REFERENCES §4).
find_path(SOFTGRASP_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(SOFTGRASP_CHOLMOD_LIBRARY cholmod)
find_library(SOFTGRASP_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
if(SOFTGRASP_CHOLMOD_INCLUDE_DIR AND SOFTGRASP_CHOLMOD_LIBRARY AND SOFTGRASP_SUITESPARSECONFIG_LIBRARY)
  message(STATUS "softgrasp FEM: CHOLMOD found (${SOFTGRASP_CHOLMOD_LIBRARY})")
  target_compile_definitions(softgrasp PRIVATE SOFTGRASP_HAVE_CHOLMOD=1)
  target_include_directories(softgrasp SYSTEM PRIVATE ${SOFTGRASP_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(softgrasp PRIVATE ${SOFTGRASP_CHOLMOD_LIBRARY}
                        ${SOFTGRASP_SUITESPARSECONFIG_LIBRARY})
  # the BLAS under CHOLMOD (OpenBLAS, libopenblas-dev) for the half solves' dense kernels
  # (sparse_cholesky.cpp); without it they run on Eigen's
  find_library(SOFTGRASP_BLAS_LIBRARY blas)
  if(SOFTGRASP_BLAS_LIBRARY)
    target_compile_definitions(softgrasp PRIVATE SOFTGRASP_HAVE_BLAS=1)
    target_link_libraries(softgrasp PRIVATE ${SOFTGRASP_BLAS_LIBRARY})
  endif()
else()
  message(STATUS "softgrasp FEM: CHOLMOD not found, using Eigen's SimplicialLDLT")
endif()

# softgrasp_use_private_factorization(TARGET): lets a test or benchmark include the library's
# private headers (src/, e.g. softgrasp/fem/linalg/sparse_cholesky.hpp) with the library's own CHOLMOD
# settings, so that the factorization it compiles is the one the library uses.
function(softgrasp_use_private_factorization target)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  if(SOFTGRASP_CHOLMOD_INCLUDE_DIR AND SOFTGRASP_CHOLMOD_LIBRARY
     AND SOFTGRASP_SUITESPARSECONFIG_LIBRARY)
    target_compile_definitions(${target} PRIVATE SOFTGRASP_HAVE_CHOLMOD=1)
    target_include_directories(${target} SYSTEM PRIVATE ${SOFTGRASP_CHOLMOD_INCLUDE_DIR})
    target_link_libraries(${target} PRIVATE ${SOFTGRASP_CHOLMOD_LIBRARY}
                          ${SOFTGRASP_SUITESPARSECONFIG_LIBRARY})
  endif()
endfunction()
