# bench/conformance: how well the default tolerance policy separates real
# differences from the freedom the GL spec gives implementations.
#   bench-conformance-perturbation TRACE...   detection of single-call perturbations
#   run.sh BUILD [TRACES_DIR...]              that table on the corpus (and more
#                                             traces), plus agreement of conformant
#                                             implementations (gltape compare)
if(NOT TARGET gltape_replay OR NOT TARGET gltape_conformance)
  return()
endif()
add_executable(bench-conformance-perturbation perturbation.cpp)
target_link_libraries(bench-conformance-perturbation PRIVATE gltape_conformance gltape_replay)
target_link_libraries(bench-conformance-perturbation PRIVATE gltape_warnings)
