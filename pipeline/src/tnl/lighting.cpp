#include "tnl/lighting.h"

#include <cmath>

namespace sgl {

bool lighting_reads_position(const LightingState& L) {
  if (L.local_viewer) return true;
  for (const Light& li : L.light)
    if (li.enabled && li.position[3] != 0.0f) return true;
  return false;
}

void light_face(const LightingState& L, const Material& m, const Vec4& eye, const float n[3], Vec4* primary,
                Vec4* secondary) {
  float c[3], s[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) c[k] = m.emission[k] + m.ambient[k] * L.model_ambient[k];
  // vertex position as a 3-vector (eye has w; divide when w != 1)
  float V[3] = {eye[0], eye[1], eye[2]};
  if (eye[3] != 0.0f && eye[3] != 1.0f)
    for (float& x : V) x /= eye[3];
  for (int i = 0; i < kMaxLights; ++i) {
    const Light& li = L.light[i];
    if (!li.enabled) continue;
    float VP[3];
    float att = 1.0f;
    if (li.position[3] != 0.0f) {
      float P[3] = {li.position[0] / li.position[3], li.position[1] / li.position[3], li.position[2] / li.position[3]};
      for (int k = 0; k < 3; ++k) VP[k] = P[k] - V[k];
      float d = std::sqrt(dot3(VP, VP));
      if (d > 0.0f)
        for (float& x : VP) x /= d;
      float denom = li.attenuation[0] + li.attenuation[1] * d + li.attenuation[2] * d * d;
      att = denom != 0.0f ? 1.0f / denom : 0.0f;
    } else {
      for (int k = 0; k < 3; ++k) VP[k] = li.position[k];
      normalize3(VP);
    }
    float spot = 1.0f;
    if (li.spot_cutoff != 180.0f) {
      float sd[3] = {li.spot_direction[0], li.spot_direction[1], li.spot_direction[2]};
      normalize3(sd);
      float PV[3] = {-VP[0], -VP[1], -VP[2]};
      float cosang = dot3(PV, sd);
      float coscut = std::cos(li.spot_cutoff * 3.14159265358979323846f / 180.0f);
      if (cosang < coscut) spot = 0.0f;
      else spot = std::pow(std::fmax(cosang, 0.0f), li.spot_exponent);
    }
    float f = att * spot;
    if (f == 0.0f) continue;
    float ndotvp = dot3(n, VP);
    float diff = std::fmax(ndotvp, 0.0f);
    // GL 1.5: f_i = 1 when n.VP != 0. We use n.VP > 0 (no highlight on the
    // unlit side), as the reference implementations' LIT does.
    float spec = 0.0f;
    if (ndotvp > 0.0f) {
      float h[3];
      if (L.local_viewer) {
        float ve[3] = {-V[0], -V[1], -V[2]};
        normalize3(ve);
        for (int k = 0; k < 3; ++k) h[k] = VP[k] + ve[k];
      } else {
        h[0] = VP[0];
        h[1] = VP[1];
        h[2] = VP[2] + 1.0f;
      }
      normalize3(h);
      float ndoth = dot3(n, h);
      if (ndoth > 0.0f) spec = std::pow(ndoth, m.shininess);
      else if (m.shininess == 0.0f) spec = 1.0f;
    }
    for (int k = 0; k < 3; ++k) {
      c[k] += f * (m.ambient[k] * li.ambient[k] + diff * m.diffuse[k] * li.diffuse[k]);
      float sk = f * spec * m.specular[k] * li.specular[k];
      if (L.color_control == GL_SEPARATE_SPECULAR_COLOR) s[k] += sk;
      else c[k] += sk;
    }
  }
  *primary = vec4(clamp01(c[0]), clamp01(c[1]), clamp01(c[2]), clamp01(m.diffuse[3]));
  *secondary = vec4(clamp01(s[0]), clamp01(s[1]), clamp01(s[2]), 0.0f);
}

}  // namespace sgl
