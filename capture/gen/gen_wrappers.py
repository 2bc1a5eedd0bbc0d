#!/usr/bin/env python3
"""Emit the capture shim's wrappers from the API model (format/gen/glapi.py).

Usage: gen_wrappers.py KHRONOS_DIR OUT_FILE

One exported C function per entry point of the model.  Each calls the real
function, then (while tracing) records the call under the writer lock:
arguments by kind, pointer data sized by the param_sizes.txt rules (the byte
counts are computed in capture/src/sizes.cpp), the return value, and the
outputs.  The few functions that need more (context events, swaps, client
arrays at draw time, GetProcAddress...) are listed in HOOKS below; the
generated wrapper calls the hand-written hook (capture/src/hooks.h) at the
named points:

  pre     hook_pre_NAME(args)                 before the real call, unlocked
  post    hook_post_NAME(args, ret&)          after the real call, unlocked (may replace ret)
  arrays  hook_arrays_NAME(w, args)           locked, before the call record (client arrays)
  inlock  hook_NAME(w, args[, ret])           locked, after the call record and its outputs
  after   hook_after_NAME(args[, ret])        after the record, unlocked
  nooutput  the output parameters are not recorded at call time
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'format', 'gen'))
import glapi  # noqa: E402

DRAW = ['arrays']
HOOKS = {
    # GLX: contexts, drawables, swaps, entry points
    'glXCreateContext': ['inlock'],
    'glXCreateNewContext': ['inlock'],
    'glXCreateContextAttribsARB': ['inlock'],
    'glXDestroyContext': ['inlock'],
    'glXMakeCurrent': ['inlock'],
    'glXMakeContextCurrent': ['inlock'],
    'glXSwapBuffers': ['pre', 'inlock', 'after'],
    'glXCreateWindow': ['inlock'],
    'glXCreatePbuffer': ['inlock'],
    'glXCreatePixmap': ['inlock'],
    'glXCreateGLXPixmap': ['inlock'],
    'glXGetProcAddress': ['post'],
    'glXGetProcAddressARB': ['post'],
    # EGL
    'eglCreateContext': ['inlock'],
    'eglDestroyContext': ['inlock'],
    'eglMakeCurrent': ['inlock'],
    'eglSwapBuffers': ['pre', 'inlock', 'after'],
    'eglGetProcAddress': ['post'],
    # GL: frame ends of single-buffered contexts
    'glFinish': ['pre', 'inlock', 'after'],
    'glFlush': ['pre', 'inlock', 'after'],
    # drawable size: a glViewport of another size marks it for a new query
    'glViewport': ['inlock'],
    # GL state the size rules and client arrays need
    'glPixelStorei': ['inlock'],
    'glPixelStoref': ['inlock'],
    'glPushClientAttrib': ['inlock'],
    'glPopClientAttrib': ['inlock'],
    'glBindBuffer': ['inlock'],
    'glBindBufferARB': ['inlock'],
    'glDeleteBuffers': ['inlock'],
    'glDeleteBuffersARB': ['inlock'],
    'glEnableClientState': ['inlock'],
    'glDisableClientState': ['inlock'],
    # glEnable/glDisable of a client array switch it, as glEnableClientState
    # does, on Mesa and the other desktop drivers
    'glEnable': ['inlock'],
    'glDisable': ['inlock'],
    'glClientActiveTexture': ['inlock'],
    'glClientActiveTextureARB': ['inlock'],
    'glVertexPointer': ['inlock'],
    'glNormalPointer': ['inlock'],
    'glColorPointer': ['inlock'],
    'glIndexPointer': ['inlock'],
    'glTexCoordPointer': ['inlock'],
    'glEdgeFlagPointer': ['inlock'],
    'glFogCoordPointer': ['inlock'],
    'glFogCoordPointerEXT': ['inlock'],
    'glSecondaryColorPointer': ['inlock'],
    'glSecondaryColorPointerEXT': ['inlock'],
    'glVertexPointerEXT': ['inlock'],
    'glNormalPointerEXT': ['inlock'],
    'glColorPointerEXT': ['inlock'],
    'glIndexPointerEXT': ['inlock'],
    'glTexCoordPointerEXT': ['inlock'],
    'glEdgeFlagPointerEXT': ['inlock'],
    'glInterleavedArrays': ['inlock'],
    'glVertexAttribPointer': ['inlock'],
    'glEnableVertexAttribArray': ['inlock'],
    'glDisableVertexAttribArray': ['inlock'],
    'glVertexAttribPointerARB': ['inlock'],
    'glEnableVertexAttribArrayARB': ['inlock'],
    'glDisableVertexAttribArrayARB': ['inlock'],
    'glBegin': ['inlock'],
    'glEnd': ['inlock'],
    # draws that read client arrays
    'glDrawArrays': DRAW,
    'glDrawArraysEXT': DRAW,
    'glDrawElements': DRAW,
    'glDrawRangeElements': DRAW,
    'glDrawRangeElementsEXT': DRAW,
    'glArrayElement': DRAW,
    'glArrayElementEXT': DRAW,
    'glMultiDrawArrays': DRAW,
    'glMultiDrawArraysEXT': DRAW,
    'glMultiDrawElements': DRAW,
    'glMultiDrawElementsEXT': DRAW,
    'glMultiModeDrawArraysIBM': DRAW,
    'glMultiModeDrawElementsIBM': DRAW,
    # select / feedback results, mapped buffers
    'glSelectBuffer': ['inlock', 'nooutput'],
    'glFeedbackBuffer': ['inlock', 'nooutput'],
    'glRenderMode': ['inlock'],
    'glMapBuffer': ['inlock'],
    'glMapBufferARB': ['inlock'],
    'glMapBufferRange': ['inlock'],
    'glFlushMappedBufferRange': ['inlock'],
    'glUnmapBuffer': ['pre', 'inlock'],
    'glUnmapBufferARB': ['pre', 'inlock'],
}

INT_KINDS = ('i8', 'i16', 'i32', 'i64')
UINT_KINDS = ('bool', 'u8', 'u16', 'u32', 'u64', 'enum', 'bitfield', 'handle', 'opaque')
OUTPUT_RULES = ('fixed', 'param', 'pname', 'pack_image', 'pixel_map', 'tex_image')


def scalar_put(kind, expr):
    if kind in INT_KINDS:
        return 'gw.arg_sint(static_cast<int64_t>(%s));' % expr
    if kind in UINT_KINDS:
        return 'gw.arg_uint(gltape::capture::to_u64(%s));' % expr
    if kind == 'f32':
        return 'gw.arg_f32(%s);' % expr
    if kind == 'f64':
        return 'gw.arg_f64(%s);' % expr
    if kind == 'string':
        return 'gw.arg_string(reinterpret_cast<const char*>(%s));' % expr
    raise ValueError(kind)


def byte_count(fn, p):
    """C++ expression of the byte count of array parameter p (input or output)."""
    n = glapi.size_expr(fn, p, 'gltape::capture::', 'gltape::capture::unpack_state()',
                        lambda n, k: 'gltape::capture::count_bytes(%s, %d)' % (n, k),
                        pack='gltape::capture::pack_state()')
    if n is not None:
        return n
    a = [fn.params[i].name for i in p.size_args]
    es = glapi.ELEM_SIZE.get(p.elem, 1)
    r = p.size_rule
    if r == 'pixel_map':
        return 'gltape::capture::pixel_map_count(%s) * %d' % (a[0], es)
    if r == 'tex_image':
        return 'gltape::capture::tex_image_bytes(%s, %s, %s, %s)' % tuple(a)
    if r == 'attribs_glx':
        return 'gltape::capture::attribs_glx_bytes(%s, %s)' % (p.name, 'true' if fn.name == 'glXChooseVisual' else 'false')
    if r == 'attribs_egl':
        return 'gltape::capture::attribs_egl_bytes(%s)' % p.name
    return None


def emit_function(fn, idx):
    hooks = HOOKS.get(fn.name, [])
    params = fn.decl_params()
    args = fn.call_args()
    ptypes = ', '.join(p.ctype for p in fn.params)
    has_ret = fn.ret_ctype != 'void'
    o = []
    o.append('extern "C" GLTAPE_EXPORT %s %s(%s) {\n' % (fn.ret_ctype, fn.name, params))
    o.append('  using Fp = %s (*)(%s);\n' % (fn.ret_ctype, ptypes))
    o.append('  Fp real = reinterpret_cast<Fp>(gltape::capture::real_at(%d));\n' % idx)
    o.append('  if (__builtin_expect(real == nullptr, 0)) {\n')
    o.append('    real = reinterpret_cast<Fp>(gltape::capture::resolve_real(%d));\n' % idx)
    if has_ret:
        o.append('    if (!real) return gltape::capture::Zero<%s>::v();\n' % fn.ret_ctype)
    else:
        o.append('    if (!real) return;\n')
    o.append('  }\n')
    if 'pre' in hooks:
        o.append('  gltape::capture::hook_pre_%s(%s);\n' % (fn.name, args))
    if has_ret:
        o.append('  %s ret = real(%s);\n' % (fn.ret_ctype, args))
    else:
        o.append('  real(%s);\n' % args)
    if 'post' in hooks:
        o.append('  gltape::capture::hook_post_%s(%s);\n' % (fn.name, ', '.join([args, 'ret']) if args else 'ret'))
    o.append('  if (gltape::capture::tracing()) {\n')
    o.append('    gltape::capture::Recorder rec;\n')
    o.append('    if (rec) {\n')
    o.append('      gltape::trace::TraceWriter& gw = rec.writer();\n')
    if 'arrays' in hooks:
        o.append('      gltape::capture::hook_arrays_%s(%s);\n' % (fn.name, ', '.join(['gw'] + ([args] if args else []))))
    o.append('      gw.begin_call(gltape::api::kFunctionTable[%d]);\n' % idx)
    outputs = []
    for i, p in enumerate(fn.params):
        if p.kind != 'array':
            o.append('      %s\n' % scalar_put(p.kind, p.name))
            continue
        r = p.size_rule
        is_input = not p.output or r in ('attribs_glx', 'attribs_egl')
        if r == 'indices':
            o.append('      gltape::capture::put_indices(gw, %s, %s, %s);\n' % (
                fn.params[p.size_args[0]].name, fn.params[p.size_args[1]].name, p.name))
            continue
        if r == 'multi_indices':
            a = [fn.params[j].name for j in p.size_args]
            o.append('      gltape::capture::put_multi_indices(gw, %s, %s, %s, %s);\n' % (a[0], a[1], p.name, a[2]))
            continue
        if r == 'shader_source':
            a = [fn.params[j].name for j in p.size_args]
            o.append('      gltape::capture::put_shader_source(gw, %s, %s, %s);\n' % (a[0], p.name, a[1]))
            continue
        if r == 'client_array':
            o.append('      gw.arg_address(gltape::capture::to_u64(%s));\n' % p.name)
            continue
        if r in ('not_recorded', 'none', 'unknown') or not is_input:
            o.append('      gltape::capture::put_address(gw, %s);\n' % p.name)
            if not is_input and r in OUTPUT_RULES and 'nooutput' not in hooks:
                outputs.append((i, p))
            continue
        n = byte_count(fn, p)
        if glapi.reads_unpack_buffer(fn, p):
            # an offset (an address) while a pixel unpack buffer is bound
            o.append('      gltape::capture::put_pixels(gw, %s, %s ? static_cast<size_t>(%s) : 0);\n' % (p.name, p.name, n))
            continue
        o.append('      gw.arg_array(%s, %s ? static_cast<size_t>(%s) : 0);\n' % (p.name, p.name, n))
    if has_ret:
        o.append('      %s\n' % scalar_put(fn.ret_kind if fn.ret_kind != 'void' else 'handle', 'ret'))
    o.append('      gw.end_call();\n')
    for i, p in outputs:
        # written into the pixel pack buffer while one is bound: nothing to copy here
        bound = ' && !gltape::capture::pack_buffer_bound()' if glapi.writes_pack_buffer(fn, p) else ''
        o.append('      if (%s%s) gw.output(%d, %s, static_cast<size_t>(%s));\n' % (p.name, bound, i, p.name, byte_count(fn, p)))
    if 'inlock' in hooks:
        extra = ([args] if args else []) + (['ret'] if has_ret else [])
        o.append('      gltape::capture::hook_%s(%s);\n' % (fn.name, ', '.join(['gw'] + extra)))
    o.append('    }\n')
    o.append('  }\n')
    if 'after' in hooks:
        extra = ([args] if args else []) + (['ret'] if has_ret else [])
        o.append('  gltape::capture::hook_after_%s(%s);\n' % (fn.name, ', '.join(extra)))
    if has_ret:
        o.append('  return ret;\n')
    o.append('}\n\n')
    return ''.join(o)


def main():
    khronos, out = sys.argv[1], sys.argv[2]
    model = glapi.load(khronos)
    names = {f.name for f in model.functions}
    for h in HOOKS:
        if h not in names:
            raise SystemExit('gen_wrappers.py: hook for %s, which is not in the model' % h)
    t = ['// Generated by capture/gen/gen_wrappers.py from the API model. Do not edit.\n',
         '#include "wrapper_support.h"\n\n']
    for idx, fn in enumerate(model.functions):
        t.append(emit_function(fn, idx))
    t.append('namespace gltape::capture {\n')
    t.append('void* const g_wrapper[] = {\n')
    for fn in model.functions:
        t.append('  reinterpret_cast<void*>(&%s),\n' % fn.name)
    t.append('};\n')
    t.append('const size_t g_wrapper_count = %d;\n' % len(model.functions))
    t.append('}  // namespace gltape::capture\n')
    text = ''.join(t)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    if not (os.path.exists(out) and open(out).read() == text):
        with open(out, 'w') as f:
            f.write(text)


if __name__ == '__main__':
    main()
