# Fidelity tests: one line per program of this folder (see tests/replay/CMakeLists.txt).
#   gltape_fidelity_test(NAME [PROGRAM ARGS...])
gltape_fidelity_test(fbo-core-names)
