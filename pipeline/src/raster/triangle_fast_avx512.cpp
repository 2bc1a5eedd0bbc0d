// The fast path's AVX-512 rows (see triangle_fast.cpp): eight pixels per
// step, lane by lane the operations of fast_rows, which they fall back to
// for what they do not take (through pick_rows_portable: the scalar and AVX2
// rows are compiled once, in triangle_fast.cpp).
#include "raster/triangle_fast_spans.h"

#if defined(__x86_64__)
namespace sgl {
namespace {

// The AVX-512 span loop of the commonest fast-path triangles (no fog, no
// blending but GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA; the alpha and stencil
// tests; the z plane): span_avx2's operations lane by
// lane, eight pixels per step, with mask registers for the span's ends and
// the tests (masked loads and stores: no pixel outside the passing lanes is
// read or written).
// (GCC 12 warns about its own _mm512_undefined_* inside the conversion
// intrinsics: a known false positive.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
// fast_rows with the AVX-512 spans (BLEND: GL_SRC_ALPHA,
// GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD only): the triangle's constants once, then each
// row's covered span (or, for a triangle at most 16 pixels wide, the whole
// width with the edges tested in the lanes) eight pixels per step. A row
// whose edge values could stop being exact in double, a triangle without
// its z plane, and blending but blend_over take fast_rows (the AVX2 and
// scalar loops).
template <int M, bool DW, bool SMOOTH, bool BLEND, bool FOG>
SGL_AVX512 void rows_avx512(const FastTri& t, int x0, int y0, int x1, int y1) {
  constexpr bool kBary = SMOOTH || FOG;  // per-pixel perspective weights
  const TriangleSetup& s = *t.s;
  if ((M != kNoDepth && !s.z_plane) || (BLEND && !t.blend_over)) {
    pick_rows_portable(M, DW, SMOOTH, BLEND, FOG)(t, x0, y0, x1, y1);
    return;
  }
  const FastVertex& A = t.v[0];
  const FastVertex& B = t.v[1];
  const FastVertex& C = t.v[2];
  const int64_t st0 = s.a[0] * kSubpixelOne, st1 = s.a[1] * kSubpixelOne, st2 = s.a[2] * kSubpixelOne;
  const __m512d half = _mm512_set1_pd(0.5), x0v = _mm512_set1_pd(s.x0), dzdx = _mm512_set1_pd(s.dzdx);
  const __m512d z0 = _mm512_set1_pd(s.z0);
  const __m512d zoff = _mm512_set1_pd(s.z_offset), zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  const __m512d dmax = _mm512_set1_pd(double(kDepthMax));
  const __m256i dmaxi = _mm256_set1_epi32(int(kDepthMax)), lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  uint32_t flat_word;
  std::memcpy(&flat_word, t.flat_out, 4);
  const __m256i flat = _mm256_set1_epi32(int(flat_word));
  const __m512d qa = _mm512_set1_pd(A.q), qb = _mm512_set1_pd(B.q), qc = _mm512_set1_pd(C.q);
  const __m512d lanes_d = _mm512_setr_pd(0, 1, 2, 3, 4, 5, 6, 7);
  // the barycentrics' terms (the row's l1y_py, l2y_py set per row)
  Bary8 bary = {_mm512_set1_pd(s.l1a), _mm512_set1_pd(s.l1x), _mm512_setzero_pd(),       _mm512_set1_pd(s.l2a),
                _mm512_set1_pd(s.l2x), _mm512_setzero_pd(),   _mm512_set1_pd(t.inv_area)};
  const __m512d inc0 = _mm512_set1_pd(double(8 * st0)), inc1 = _mm512_set1_pd(double(8 * st1)),
                inc2 = _mm512_set1_pd(double(8 * st2));
  const __m512d bias0 = _mm512_set1_pd(double(s.bias[0])), bias1 = _mm512_set1_pd(double(s.bias[1])),
                bias2 = _mm512_set1_pd(double(s.bias[2]));
  const __m256 onef = _mm256_set1_ps(1.0f), zerof = _mm256_setzero_ps(), f255 = _mm256_set1_ps(255.0f),
               fhalf = _mm256_set1_ps(0.5f);
  const __m256i byte = _mm256_set1_epi32(0xFF);
  __m256 a_color[4], db[4], dc[4], flat_c[4], flat_color[4], fog_color[4];
  for (int k = 0; k < 4; ++k) {
    a_color[k] = _mm256_set1_ps(t.a_color[k]);
    db[k] = _mm256_set1_ps(t.db[k]);
    dc[k] = _mm256_set1_ps(t.dc[k]);
    flat_c[k] = _mm256_set1_ps(t.flat_c[k]);
    flat_color[k] = _mm256_set1_ps(s.flat_color[k]);
    fog_color[k] = _mm256_set1_ps(FOG ? t.fog->color[k] : 0.0f);
  }
  const SpanFog sfog = span_fog(t, FOG);
  const __m512d fog0 = _mm512_set1_pd(sfog.f0), fog1 = _mm512_set1_pd(sfog.fb), fog2 = _mm512_set1_pd(sfog.fc);
  const bool fog_linear = sfog.linear, fog_flat = sfog.flat;
  const __m256 fog_end = _mm256_set1_ps(sfog.end), fog_range = _mm256_set1_ps(sfog.range);
  // (locals: the stores below could alias t as far as the compiler knows)
  const bool alpha_test = t.alpha_test, no_color = t.no_color, z_plane = s.z_plane, z_inside = t.z_inside;
  const bool narrow = x1 - x0 <= 16;
  const int64_t px0 = int64_t(x0) * kSubpixelOne + kSubpixelOne / 2;
  // the loop four times, with and without the alpha and the stencil tests:
  // the commonest, without either, as lean as it can be
  auto loop = [&](auto alpha_tag, auto stencil_tag) SGL_AVX512 {
    constexpr bool kAlpha = decltype(alpha_tag)::value, kStencil = decltype(stencil_tag)::value;
    // the alpha and stencil tests' state, read only by the loops with them
    GLenum alpha_func = GL_ALWAYS;
    __m256 alpha_ref = zerof;
    if constexpr (kAlpha) {
      alpha_func = t.cb->alpha_func;
      alpha_ref = _mm256_set1_ps(t.cb->alpha_ref);
    }
    StencilFace sface;
    uint8_t sref = 0;
    uint32_t smask = 0;
    if constexpr (kStencil) {
      sface = t.sface;
      sref = t.sref;
      smask = sface.value_mask & 0xFF;
    }
    alignas(32) uint32_t zl[8];  // the lanes' depth values, for the stencil loop
    for (int y = y0; y < y1; ++y) {
      const int64_t pyi = int64_t(y) * kSubpixelOne + kSubpixelOne / 2;
      int64_t e[3];
      for (int i = 0; i < 3; ++i) e[i] = s.a[i] * px0 + s.b[i] * pyi + s.c[i];
      int xa = x0, xb = x1;
      const bool edges = narrow;  // a narrow triangle: the lanes test the edges (no row_span)
      if (!edges) {
        row_span(s, e, x0, x1, &xa, &xb);
        if (xa >= xb) continue;
      }
      const int64_t e0 = e[0] + st0 * int64_t(xa - x0), e1 = e[1] + st1 * int64_t(xa - x0),
                    e2 = e[2] + st2 * int64_t(xa - x0);
      if ((kBary || edges) && !edges_exact(e0, e1, e2, st0, st1, st2, xb - xa + 8)) {
        pick_rows_portable(M, DW, SMOOTH, BLEND, FOG)(t, x0, y, x1, y + 1);
        continue;
      }
      uint8_t* srow = kStencil ? t.stencil_buf + static_cast<size_t>(y) * t.width : nullptr;
      uint32_t* dp = (M != kNoDepth) ? t.depth + static_cast<size_t>(y) * t.width : nullptr;
      uint8_t* row = t.buf.pixel(0, y);
      const __m512d dy = _mm512_set1_pd(s.dzdy * ((y + 0.5) - s.y0));
      const __m256i xbv = _mm256_set1_epi32(xb);
      const double py = y + 0.5;
      bary.l1y_py = _mm512_set1_pd(s.l1y * py);
      bary.l2y_py = _mm512_set1_pd(s.l2y * py);
      __m512d ev0 = _mm512_add_pd(_mm512_set1_pd(double(e0)), _mm512_mul_pd(lanes_d, _mm512_set1_pd(double(st0))));
      __m512d ev1 = _mm512_add_pd(_mm512_set1_pd(double(e1)), _mm512_mul_pd(lanes_d, _mm512_set1_pd(double(st1))));
      __m512d ev2 = _mm512_add_pd(_mm512_set1_pd(double(e2)), _mm512_mul_pd(lanes_d, _mm512_set1_pd(double(st2))));
      for (int x = xa; x < xb; x += 8) {
        const __m256i xi = _mm256_add_epi32(_mm256_set1_epi32(x), lane);
        __mmask8 pass = _mm256_cmplt_epi32_mask(xi, xbv);  // lanes inside the span
        if (edges) {  // e + bias >= 0 on all three edges (exact integers in double)
          pass &= _mm512_cmp_pd_mask(_mm512_add_pd(ev0, bias0), zero, _CMP_GE_OQ) &
                  _mm512_cmp_pd_mask(_mm512_add_pd(ev1, bias1), zero, _CMP_GE_OQ) &
                  _mm512_cmp_pd_mask(_mm512_add_pd(ev2, bias2), zero, _CMP_GE_OQ);
        }
        const __m512d e0v = ev0, e1v = ev1, e2v = ev2;  // this group's edge values
        if (kBary || edges) {
          ev0 = _mm512_add_pd(ev0, inc0);
          ev1 = _mm512_add_pd(ev1, inc1);
          ev2 = _mm512_add_pd(ev2, inc2);
        }
        if (!pass) continue;
        // span_avx2's color(): the colour before the tests, clamped, as eight
        // lanes per channel
        __m256 c[4];
        auto color = [&]() SGL_AVX512 {
          if constexpr (kBary) {
            __m512d l0, l1, l2;
            barycentrics8(bary, z_plane, _mm512_add_pd(_mm512_cvtepi32_pd(xi), half), e0v, e1v, e2v, &l0, &l1, &l2);
            const __m512d w0 = _mm512_mul_pd(l0, qa), w1 = _mm512_mul_pd(l1, qb), w2 = _mm512_mul_pd(l2, qc);
            const __m512d W = _mm512_add_pd(_mm512_add_pd(w0, w1), w2);
            const __m512d inv = _mm512_div_pd(one, W);
            if constexpr (SMOOTH) {
              const __m256 p1 = _mm512_cvtpd_ps(_mm512_mul_pd(w1, inv)), p2 = _mm512_cvtpd_ps(_mm512_mul_pd(w2, inv));
              for (int k = 0; k < 4; ++k)
                c[k] = _mm256_add_ps(_mm256_add_ps(a_color[k], _mm256_mul_ps(p1, db[k])), _mm256_mul_ps(p2, dc[k]));
            } else {
              for (int k = 0; k < 4; ++k) c[k] = flat_color[k];
            }
            if constexpr (FOG) {  // fogged(): 1 / W where W != 0, else 0
              const __m512d invW = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(W, zero, _CMP_NEQ_UQ), inv);
              const __m512d p1 = _mm512_mul_pd(w1, invW), p2 = _mm512_mul_pd(w2, invW);
              const __m256 z = _mm256_and_ps(  // |coord|
                  _mm512_cvtpd_ps(_mm512_add_pd(_mm512_add_pd(fog0, _mm512_mul_pd(p1, fog1)), _mm512_mul_pd(p2, fog2))),
                  _mm256_castsi256_ps(_mm256_set1_epi32(0x7FFFFFFF)));
              __m256 fk;
              if (fog_flat) {
                fk = onef;
              } else if (fog_linear) {  // fog_factor: (end - z) / (end - start), clamped
                const __m256 v = _mm256_div_ps(_mm256_sub_ps(fog_end, z), fog_range);
                fk = _mm256_mask_mov_ps(_mm256_mask_mov_ps(v, _mm256_cmp_ps_mask(v, onef, _CMP_GT_OQ), onef),
                                        _mm256_cmp_ps_mask(v, zerof, _CMP_LT_OQ), zerof);
              } else {  // GL_EXP, GL_EXP2: fog_factor lane by lane
                alignas(32) float zl[8], fl[8];
                _mm256_store_ps(zl, z);
                for (int k = 0; k < 8; ++k)
                  fl[k] = fog_factor(t.fog->mode, zl[k], t.fog->density, t.fog->start, t.fog->end);
                fk = _mm256_load_ps(fl);
              }
              const __m256 gk = _mm256_sub_ps(onef, fk);
              for (int k = 0; k < 3; ++k)
                c[k] = _mm256_add_ps(_mm256_mul_ps(fk, c[k]), _mm256_mul_ps(gk, fog_color[k]));
            }
            for (int k = 0; k < 4; ++k) {  // clamp01 (NaN kept)
              const __m256 v = _mm256_mask_mov_ps(c[k], _mm256_cmp_ps_mask(c[k], onef, _CMP_GT_OQ), onef);
              c[k] = _mm256_mask_mov_ps(v, _mm256_cmp_ps_mask(v, zerof, _CMP_LT_OQ), zerof);
            }
          } else {
            for (int k = 0; k < 4; ++k) c[k] = flat_c[k];
          }
        };
        bool have_color = false;
        if constexpr (kAlpha) {  // first (GL 1.5 4.1): it needs the colour
          color();
          have_color = true;
          pass &= alpha_mask8(alpha_func, c[3], alpha_ref);
          if (!pass) continue;
        }
        if constexpr (M != kNoDepth) {
          const __m512d xd = _mm512_add_pd(_mm512_cvtepi32_pd(xi), half);
          const __m512d z =
              _mm512_add_pd(_mm512_add_pd(_mm512_add_pd(z0, _mm512_mul_pd(dzdx, _mm512_sub_pd(xd, x0v))), dy), zoff);
          // depth_to_u24: <= 0 -> 0, >= 1 -> max, NaN -> 0, else z * max + 0.5 truncated
          __m256i zi = _mm512_cvttpd_epi32(_mm512_add_pd(_mm512_mul_pd(z, dmax), half));
          if (!z_inside) {
            const __mmask8 keep = _mm512_cmp_pd_mask(z, zero, _CMP_NLE_UQ) & _mm512_cmp_pd_mask(z, z, _CMP_ORD_Q);
            zi = _mm256_maskz_mov_epi32(keep, zi);
            zi = _mm256_mask_mov_epi32(zi, _mm512_cmp_pd_mask(z, one, _CMP_GE_OQ), dmaxi);
          }
          if constexpr (!kStencil) {
            const __m256i d = _mm256_maskz_loadu_epi32(pass, dp + x);
            if constexpr (M == kNever) pass = 0;
            else if constexpr (M == kLess) pass &= _mm256_cmplt_epi32_mask(zi, d);
            else if constexpr (M == kEqual) pass &= _mm256_cmpeq_epi32_mask(zi, d);
            else if constexpr (M == kLequal) pass &= _mm256_cmple_epi32_mask(zi, d);
            else if constexpr (M == kGreater) pass &= _mm256_cmpgt_epi32_mask(zi, d);
            else if constexpr (M == kNotequal) pass &= _mm256_cmpneq_epi32_mask(zi, d);
            else if constexpr (M == kGequal) pass &= _mm256_cmpge_epi32_mask(zi, d);
            if constexpr (DW) _mm256_mask_storeu_epi32(dp + x, pass, zi);
          } else {
            _mm256_store_si256(reinterpret_cast<__m256i*>(zl), zi);
          }
        }
        if constexpr (kStencil) {  // stencil, then depth, lane by lane in x order (span_avx2's loop)
          __mmask8 kept = 0;
          for (int k = 0; k < 8; ++k) {
            if (!(pass >> k & 1)) continue;
            uint8_t* sp = srow + x + k;
            if (!compare_func(sface.func, sref & smask, *sp & smask)) {
              stencil_write(sp, sface.fail, sref, sface.write_mask);
              continue;
            }
            if constexpr (M != kNoDepth) {
              if (!depth_pass<M>(zl[k], dp[x + k])) {
                stencil_write(sp, sface.zfail, sref, sface.write_mask);
                continue;
              }
              if constexpr (DW) dp[x + k] = zl[k];
            }
            stencil_write(sp, sface.zpass, sref, sface.write_mask);
            kept = __mmask8(kept | (1u << k));
          }
          pass = kept;
        }
        if (no_color || !pass) continue;
        int* out = reinterpret_cast<int*>(row + 4 * size_t(x));
        if constexpr (!SMOOTH && !BLEND && !FOG) {
          _mm256_mask_storeu_epi32(out, pass, flat);  // float_to_u8 of the flat colour
          continue;
        }
        if (!have_color) color();
        if constexpr (BLEND) {  // blend_pixel's operations
          const __m256i dw = _mm256_maskz_loadu_epi32(pass, out);
          const __m256 sa = c[3], da = _mm256_sub_ps(onef, sa);
          for (int k = 0; k < 4; ++k) {
            const __m256 d =
                _mm256_div_ps(_mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(dw, 8 * k), byte)), f255);
            __m256 v = _mm256_add_ps(_mm256_mul_ps(c[k], sa), _mm256_mul_ps(d, da));
            v = _mm256_mask_mov_ps(v, _mm256_cmp_ps_mask(v, onef, _CMP_GT_OQ), onef);  // float_to_u8's clamp
            c[k] = _mm256_mask_mov_ps(v, _mm256_cmp_ps_mask(v, zerof, _CMP_LT_OQ), zerof);
          }
        }
        // float_to_u8 on each channel
        __m256i word = _mm256_setzero_si256();
        for (int k = 0; k < 4; ++k) {
          const __m256i u =
              _mm256_and_si256(_mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(c[k], f255), fhalf)), byte);
          word = _mm256_or_si256(word, _mm256_slli_epi32(u, 8 * k));
        }
        _mm256_mask_storeu_epi32(out, pass, word);
      }
    }
  };
  using Yes = std::true_type;
  using No = std::false_type;
  if (alpha_test) {
    if (t.stencil) loop(Yes{}, Yes{});
    else loop(Yes{}, No{});
  } else {
    if (t.stencil) loop(No{}, Yes{});
    else loop(No{}, No{});
  }
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

template <int M, bool DW, bool SMOOTH, bool BLEND, bool FOG>
struct Avx512Rows {
  static constexpr FastFn fn = rows_avx512<M, DW, SMOOTH, BLEND, FOG>;
};

}  // namespace

FastFn pick_rows_avx512(int mode, bool dw, bool smooth, bool blend, bool fog) {
  return pick_rows<Avx512Rows>(mode, dw, smooth, blend, fog);
}

}  // namespace sgl
#endif
