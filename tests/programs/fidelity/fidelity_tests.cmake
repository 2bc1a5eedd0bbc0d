# Fidelity tests: one line per program of this folder (see tests/replay/CMakeLists.txt).
#   gltape_fidelity_test(NAME [PROGRAM ARGS...])
gltape_fidelity_test(fbo-core-names)
gltape_fidelity_test(alpha-less)
gltape_fidelity_test(queries)
gltape_fidelity_test(map-buffer)
gltape_fidelity_test(arrays-clipped SOFT_DEFECT "3-pixel-wide lines: 7-9 pixels differ from llvmpipe's (issue 23)")
gltape_fidelity_test(depth-stencil SOFT_DEFECT "EXT_packed_depth_stencil pixel transfers (issue 23)")
gltape_fidelity_test(glsl-quad SOFT_DEFECT "GLSL is not implemented by our pipeline")
