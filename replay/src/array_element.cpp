#include "array_element.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>

#include "gltape/gl_sizes.h"

namespace gltape::replay {
namespace {

// The letters of a type in entry-point names (glColor3ubv), or null.
const char* type_letters(uint32_t type) {
  switch (type) {
    case GL_BYTE: return "b";
    case GL_UNSIGNED_BYTE: return "ub";
    case GL_SHORT: return "s";
    case GL_UNSIGNED_SHORT: return "us";
    case GL_INT: return "i";
    case GL_UNSIGNED_INT: return "ui";
    case GL_FLOAT: return "f";
    case GL_DOUBLE: return "d";
    default: return nullptr;
  }
}
// bytes of one component (0 for a type no array takes)
size_t type_bytes(uint32_t type) { return glsizes::type_size(type); }

// Slots of format/SPEC.md.
constexpr uint32_t kVertex = 0, kNormal = 1, kColor = 2, kIndex = 3, kEdgeFlag = 4, kFogCoord = 5, kSecondary = 6,
                   kTexCoord0 = 7, kInterleaved = 31, kGeneric0 = 32;

class Emitter {
 public:
  Emitter(ResolveProc resolve, void* self, std::string* why) : resolve_(resolve), self_(self), why_(why) {}

  // name(v), name(unit, v) or name(index, v): every entry point called here
  // takes a pointer, optionally after an enum or index.
  bool call(const std::string& name, const void* v) {
    ProcAddress p = resolve_(self_, name.c_str());
    if (!p) return fail(name + " is not provided by the backend");
    reinterpret_cast<void (*)(const void*)>(p)(v);
    return true;
  }
  bool call(const std::string& name, uint32_t first, const void* v) {
    ProcAddress p = resolve_(self_, name.c_str());
    if (!p) return fail(name + " is not provided by the backend");
    reinterpret_cast<void (*)(uint32_t, const void*)>(p)(first, v);
    return true;
  }
  bool fail(const std::string& what) {
    if (why_) *why_ = what;
    return false;
  }

 private:
  ResolveProc resolve_;
  void* self_;
  std::string* why_;
};

// The components of a BGRA colour in RGBA order (ARB_vertex_array_bgra:
// unsigned bytes only).
const uint8_t* rgba_of_bgra(const uint8_t* bgra, uint8_t* out) {
  out[0] = bgra[2];
  out[1] = bgra[1];
  out[2] = bgra[0];
  out[3] = bgra[3];
  return out;
}

// A generic attribute of `size` components of `type`: the entry point of
// that size and type where GL has one, else (the unsigned and byte types of
// sizes 1-3) the four-component one with the missing components at their
// defaults (0, 0, 1, in the type's units: a normalized 1 is the type's
// largest value, whose conversion is exactly 1).
bool generic_attribute(Emitter& e, const RecordedElement& el, const uint8_t* v) {
  const char* t = type_letters(el.type);
  if (!t) return e.fail("generic attribute of an unknown type");
  const int size = el.size == GL_BGRA ? 4 : el.size;
  uint8_t bgra[4];
  if (el.size == GL_BGRA) v = rgba_of_bgra(v, bgra);
  const std::string tt = t;
  if (el.normalized && el.type != GL_FLOAT && el.type != GL_DOUBLE) {
    if (size == 4) return e.call("glVertexAttrib4N" + tt + "v", el.attrib_index, v);
    alignas(8) uint8_t padded[32] = {};
    const size_t tb = type_bytes(el.type);
    std::memcpy(padded, v, tb * size_t(size));
    // w = 1: the largest value of the type
    const uint64_t one = el.type == GL_BYTE             ? 0x7f
                         : el.type == GL_UNSIGNED_BYTE  ? 0xff
                         : el.type == GL_SHORT          ? 0x7fff
                         : el.type == GL_UNSIGNED_SHORT ? 0xffff
                         : el.type == GL_INT            ? 0x7fffffff
                                                        : 0xffffffff;
    std::memcpy(padded + 3 * tb, &one, tb);
    return e.call("glVertexAttrib4N" + tt + "v", el.attrib_index, padded);
  }
  const bool any_size = el.type == GL_SHORT || el.type == GL_FLOAT || el.type == GL_DOUBLE;
  if (any_size || size == 4) return e.call("glVertexAttrib" + std::to_string(size) + tt + "v", el.attrib_index, v);
  // the others exist only with four components: 0, 0, 1 after the given ones
  alignas(8) uint8_t padded[32] = {};
  const size_t tb = type_bytes(el.type);
  std::memcpy(padded, v, tb * size_t(size));
  const uint64_t one = 1;
  std::memcpy(padded + 3 * tb, &one, tb);
  return e.call("glVertexAttrib4" + tt + "v", el.attrib_index, padded);
}

// The arrays of a glInterleavedArrays format (GL 2.1 table 2.5): texture
// coordinates, colour, normal and vertex at their offsets.
struct InterleavedLayout {
  int tex = 0, color = 0;  // component counts (0: none)
  uint32_t color_type = GL_FLOAT;
  bool normal = false;
  int vertex = 0;
  size_t tex_at = 0, color_at = 0, normal_at = 0, vertex_at = 0;
};
bool interleaved_layout(uint32_t format, InterleavedLayout* l) {
  const size_t f = sizeof(float);
  switch (format) {
    case GL_V2F: *l = {0, 0, GL_FLOAT, false, 2, 0, 0, 0, 0}; return true;
    case GL_V3F: *l = {0, 0, GL_FLOAT, false, 3, 0, 0, 0, 0}; return true;
    case GL_C4UB_V2F: *l = {0, 4, GL_UNSIGNED_BYTE, false, 2, 0, 0, 0, 4}; return true;
    case GL_C4UB_V3F: *l = {0, 4, GL_UNSIGNED_BYTE, false, 3, 0, 0, 0, 4}; return true;
    case GL_C3F_V3F: *l = {0, 3, GL_FLOAT, false, 3, 0, 0, 0, 3 * f}; return true;
    case GL_N3F_V3F: *l = {0, 0, GL_FLOAT, true, 3, 0, 0, 0, 3 * f}; return true;
    case GL_C4F_N3F_V3F: *l = {0, 4, GL_FLOAT, true, 3, 0, 0, 4 * f, 7 * f}; return true;
    case GL_T2F_V3F: *l = {2, 0, GL_FLOAT, false, 3, 0, 0, 0, 2 * f}; return true;
    case GL_T4F_V4F: *l = {4, 0, GL_FLOAT, false, 4, 0, 0, 0, 4 * f}; return true;
    case GL_T2F_C4UB_V3F: *l = {2, 4, GL_UNSIGNED_BYTE, false, 3, 0, 2 * f, 0, 2 * f + 4}; return true;
    case GL_T2F_C3F_V3F: *l = {2, 3, GL_FLOAT, false, 3, 0, 2 * f, 0, 5 * f}; return true;
    case GL_T2F_N3F_V3F: *l = {2, 0, GL_FLOAT, true, 3, 0, 0, 2 * f, 5 * f}; return true;
    case GL_T2F_C4F_N3F_V3F: *l = {2, 4, GL_FLOAT, true, 3, 0, 2 * f, 6 * f, 9 * f}; return true;
    case GL_T4F_C4F_N3F_V4F: *l = {4, 4, GL_FLOAT, true, 4, 0, 4 * f, 8 * f, 11 * f}; return true;
    default: return false;
  }
}
size_t interleaved_bytes(const InterleavedLayout& l) { return l.vertex_at + size_t(l.vertex) * sizeof(float); }

}  // namespace

bool replay_array_element(ResolveProc resolve, void* self, const RecordedElement* elements, size_t count,
                          uint32_t client_active_texture, std::string* why) {
  Emitter e(resolve, self, why);
  const RecordedElement* by_slot[64] = {};
  for (size_t i = 0; i < count; ++i) {
    const RecordedElement& el = elements[i];
    if (el.slot >= 64) return e.fail("an array slot out of range");
    const int comps = el.size == GL_BGRA ? 4 : el.size;
    size_t need = el.slot == kInterleaved ? 0
                  : el.slot == kEdgeFlag  ? 1
                                          : size_t(std::max(comps, 1)) * type_bytes(el.type);
    InterleavedLayout il;
    if (el.slot == kInterleaved) {
      if (!interleaved_layout(uint32_t(el.size), &il)) return e.fail("an unknown glInterleavedArrays format");
      need = interleaved_bytes(il);
    }
    if (el.bytes < need) return e.fail("a recorded element is shorter than its format");
    by_slot[el.slot] = &el;
  }
  // GL 2.1 section 2.8's order: the vertex last (it provokes the vertex).
  auto suffix = [&](const RecordedElement& el, int comps) -> std::string {
    const char* t = type_letters(el.type);
    return t ? std::to_string(comps) + t + "v" : std::string();
  };
  if (const RecordedElement* el = by_slot[kEdgeFlag]) {
    const GLboolean flag = el->data[0];
    if (!e.call("glEdgeFlagv", &flag)) return false;
  }
  InterleavedLayout il;
  const RecordedElement* inter = by_slot[kInterleaved];
  if (inter) interleaved_layout(uint32_t(inter->size), &il);
  for (uint32_t u = 0; u < kInterleaved - kTexCoord0; ++u) {
    const RecordedElement* el = by_slot[kTexCoord0 + u];
    if (!el) continue;
    const std::string s = suffix(*el, el->size);
    if (s.empty()) return e.fail("texture coordinates of an unknown type");
    if (!e.call("glMultiTexCoord" + s, GL_TEXTURE0 + u, el->data)) return false;
  }
  if (inter && il.tex &&
      !e.call("glMultiTexCoord" + std::to_string(il.tex) + "fv", client_active_texture, inter->data + il.tex_at))
    return false;
  if (const RecordedElement* el = by_slot[kColor]) {
    uint8_t bgra[4];
    const bool is_bgra = el->size == GL_BGRA;
    const std::string s = suffix(*el, is_bgra ? 4 : el->size);
    if (s.empty()) return e.fail("a colour of an unknown type");
    if (!e.call("glColor" + s, is_bgra ? rgba_of_bgra(el->data, bgra) : el->data)) return false;
  }
  if (inter && il.color &&
      !e.call(il.color_type == GL_UNSIGNED_BYTE ? "glColor4ubv" : "glColor" + std::to_string(il.color) + "fv",
              inter->data + il.color_at))
    return false;
  if (const RecordedElement* el = by_slot[kSecondary]) {
    uint8_t bgra[4];
    const bool is_bgra = el->size == GL_BGRA;
    const std::string s = suffix(*el, 3);
    if (s.empty()) return e.fail("a secondary colour of an unknown type");
    if (!e.call("glSecondaryColor" + s, is_bgra ? rgba_of_bgra(el->data, bgra) : el->data)) return false;
  }
  if (const RecordedElement* el = by_slot[kFogCoord]) {
    if (el->type != GL_FLOAT && el->type != GL_DOUBLE) return e.fail("a fog coordinate of an unknown type");
    if (!e.call(el->type == GL_FLOAT ? "glFogCoordfv" : "glFogCoorddv", el->data)) return false;
  }
  if (const RecordedElement* el = by_slot[kNormal]) {
    const std::string s = suffix(*el, 3);
    if (s.empty()) return e.fail("a normal of an unknown type");
    if (!e.call("glNormal" + s, el->data)) return false;
  }
  if (inter && il.normal && !e.call("glNormal3fv", inter->data + il.normal_at)) return false;
  if (const RecordedElement* el = by_slot[kIndex]) {
    const char* t = type_letters(el->type);
    if (!t) return e.fail("a colour index of an unknown type");
    if (!e.call(std::string("glIndex") + t + "v", el->data)) return false;
  }
  for (uint32_t k = 1; k < 64 - kGeneric0; ++k)
    if (const RecordedElement* el = by_slot[kGeneric0 + k])
      if (!generic_attribute(e, *el, el->data)) return false;
  if (const RecordedElement* el = by_slot[kGeneric0]) return generic_attribute(e, *el, el->data);
  if (const RecordedElement* el = by_slot[kVertex]) {
    const std::string s = suffix(*el, el->size);
    if (s.empty()) return e.fail("a vertex of an unknown type");
    return e.call("glVertex" + s, el->data);
  }
  if (inter) return e.call("glVertex" + std::to_string(il.vertex) + "fv", inter->data + il.vertex_at);
  return true;
}

}  // namespace gltape::replay
