// What every side of a comparison shares: the state bisection compares, and
// the choice of side for a spec (stored frames, in this process, in a child).
#include "compare_side.h"

#include "compare_side_frames.h"

#include "compare_side_frames.h"

namespace gltape::conformance {

const std::vector<StateQuery>& state_queries() {
  static const std::vector<StateQuery> kState = {
      {"GL_CURRENT_COLOR", 4, 'f'},
      {"GL_CURRENT_NORMAL", 3, 'f'},
      {"GL_CURRENT_TEXTURE_COORDS", 4, 'f'},
      {"GL_VIEWPORT", 4, 'i'},
      {"GL_DEPTH_RANGE", 2, 'f'},
      {"GL_MODELVIEW_MATRIX", 16, 'f'},
      {"GL_PROJECTION_MATRIX", 16, 'f'},
      {"GL_TEXTURE_MATRIX", 16, 'f'},
      {"GL_COLOR_CLEAR_VALUE", 4, 'f'},
      {"GL_DEPTH_CLEAR_VALUE", 1, 'f'},
      {"GL_POINT_SIZE", 1, 'f'},
      {"GL_LINE_WIDTH", 1, 'f'},
      {"GL_POLYGON_OFFSET_FACTOR", 1, 'f'},
      {"GL_POLYGON_OFFSET_UNITS", 1, 'f'},
      {"GL_FOG_COLOR", 4, 'f'},
      {"GL_FOG_DENSITY", 1, 'f'},
      {"GL_FOG_START", 1, 'f'},
      {"GL_FOG_END", 1, 'f'},
      {"GL_LIGHT_MODEL_AMBIENT", 4, 'f'},
      {"GL_ALPHA_TEST_REF", 1, 'f'},
      {"GL_SHADE_MODEL", 1, 'i'},
      {"GL_CULL_FACE_MODE", 1, 'i'},
      {"GL_FRONT_FACE", 1, 'i'},
      {"GL_DEPTH_FUNC", 1, 'i'},
      {"GL_DEPTH_WRITEMASK", 1, 'i'},
      {"GL_BLEND_SRC", 1, 'i'},
      {"GL_BLEND_DST", 1, 'i'},
      {"GL_MATRIX_MODE", 1, 'i'},
      {"GL_SCISSOR_BOX", 4, 'i'},
      {"GL_COLOR_WRITEMASK", 4, 'i'},
      {"GL_POLYGON_MODE", 2, 'i'},
      {"GL_STENCIL_FUNC", 1, 'i'},
      {"GL_STENCIL_REF", 1, 'i'},
      {"GL_STENCIL_VALUE_MASK", 1, 'i'},
      {"GL_STENCIL_FAIL", 1, 'i'},
      {"GL_STENCIL_PASS_DEPTH_FAIL", 1, 'i'},
      {"GL_STENCIL_PASS_DEPTH_PASS", 1, 'i'},
      {"GL_STENCIL_WRITEMASK", 1, 'i'},
      {"GL_FOG_MODE", 1, 'i'},
      {"GL_ALPHA_TEST_FUNC", 1, 'i'},
      {"GL_LOGIC_OP_MODE", 1, 'i'},
      {"GL_LIGHTING", 1, 'e'},
      {"GL_LIGHT0", 1, 'e'},
      {"GL_LIGHT1", 1, 'e'},
      {"GL_LIGHT2", 1, 'e'},
      {"GL_LIGHT3", 1, 'e'},
      {"GL_DEPTH_TEST", 1, 'e'},
      {"GL_BLEND", 1, 'e'},
      {"GL_CULL_FACE", 1, 'e'},
      {"GL_TEXTURE_1D", 1, 'e'},
      {"GL_TEXTURE_2D", 1, 'e'},
      {"GL_FOG", 1, 'e'},
      {"GL_ALPHA_TEST", 1, 'e'},
      {"GL_STENCIL_TEST", 1, 'e'},
      {"GL_SCISSOR_TEST", 1, 'e'},
      {"GL_NORMALIZE", 1, 'e'},
      {"GL_COLOR_MATERIAL", 1, 'e'},
      {"GL_POLYGON_OFFSET_FILL", 1, 'e'},
      {"GL_LINE_SMOOTH", 1, 'e'},
      {"GL_POINT_SMOOTH", 1, 'e'},
      {"GL_POLYGON_SMOOTH", 1, 'e'},
      {"GL_COLOR_LOGIC_OP", 1, 'e'},
      {"GL_CLIP_PLANE0", 1, 'e'},
  };
  return kState;
}

std::unique_ptr<CompareSide> make_compare_side(const SideOptions& options) {
  if (is_frames_spec(options.spec)) return make_frames_side(options);  // stored frames: no backend, no child
  return options.in_process ? make_local_side(options) : make_process_side(options);
}

}  // namespace gltape::conformance
