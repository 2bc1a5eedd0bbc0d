#!/usr/bin/env python3
"""Emit the replay dispatch table from the API model (format/gen/glapi.py).

Usage: gen_dispatch.py KHRONOS_DIR OUT_FILE

One thunk per GL function: it unpacks the recorded trace::Value arguments into
C arguments and calls the backend's entry point (Dispatch::procs, resolved
once per context). Object-name parameters go through the name maps; glGen*
outputs register the names the backend returned. The few functions that need
more than that are listed in SPECIAL and written by hand (replay/src/special_calls.cpp);
functions without effect on rendering (glGet*, glIs*...) are SKIPPED, GLX and
EGL functions are never dispatched (contexts follow the trace's records).
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'format', 'gen'))
import glapi  # noqa: E402

# Hand-written thunks (replay/src/special_calls.cpp): special_<name>.
SPECIAL = {
    'glGenLists', 'glDeleteLists', 'glCallLists', 'glListBase', 'glNewList', 'glEndList',
    'glReadPixels', 'glDrawBuffer', 'glReadBuffer',
    'glFeedbackBuffer', 'glSelectBuffer',
    'glMultiDrawElements', 'glMultiDrawElementsEXT', 'glMultiModeDrawArraysIBM', 'glMultiModeDrawElementsIBM',
    'glClientActiveTexture', 'glClientActiveTextureARB',
    'glBegin', 'glEnd', 'glArrayElement', 'glArrayElementEXT',
    'glMapBuffer', 'glMapBufferARB', 'glMapBufferRange', 'glFlushMappedBufferRange',
    'glGetTexImage',
    # GL 2.0: the strings of a shader, the current program (its uniform
    # locations), the locations programs are given (dispatched without
    # --verify too: later calls name them)
    'glShaderSource', 'glUseProgram', 'glGetUniformLocation', 'glGetAttribLocation',
}

# Object-name parameters (GLuint scalars and arrays) by parameter name.
NAME_PARAMS = {
    'texture': 'Texture', 'textures': 'Texture',
    'list': 'List',
    'buffer': 'Buffer', 'buffers': 'Buffer',
    'id': 'Query', 'ids': 'Query',
    'framebuffer': 'Framebuffer', 'framebuffers': 'Framebuffer',
    'renderbuffer': 'Renderbuffer', 'renderbuffers': 'Renderbuffer',
    'sampler': 'Sampler', 'samplers': 'Sampler',
    'program': 'Program', 'shader': 'Program',  # glGetAttachedShaders' output is compared as is
}

# Object names whose kind another parameter gives: ARB_copy_image's
# srcName/dstName are renderbuffers under GL_RENDERBUFFER, else textures.
TARGET_NAME_PARAMS = {'srcName': 'srcTarget', 'dstName': 'dstTarget'}
GL_RENDERBUFFER = '0x8D41'

# ARB_vertex_program/ARB_fragment_program objects have names of their own.
ASM_PROGRAM_FUNCTIONS = {'glGenProgramsARB', 'glDeleteProgramsARB', 'glBindProgramARB', 'glIsProgramARB'}


def name_space(fn, p):
    """The NameSpace of an object-name parameter, or None."""
    if p.base != 'GLuint':
        return None
    if fn.name in ASM_PROGRAM_FUNCTIONS:
        return 'AsmProgram' if p.name in ('program', 'programs') else None
    return NAME_PARAMS.get(p.name)


# Functions that return a new object name: the trace's return value maps to the backend's.
RETURN_NAMES = {'glCreateShader': 'Program', 'glCreateProgram': 'Program'}


def location_expr(fn, p, i):
    """GL 2.0 uniform locations and generic attribute indices go through the
    replay's maps (Dispatch::uniform_location, attrib_index), or None."""
    names = [q.name for q in fn.params]
    if p.name == 'location' and fn.name.startswith(('glUniform', 'glGetUniform')):
        prog = 'c.args[%d].u' % names.index('program') if 'program' in names else '0'
        return 'd.uniform_location(%s, c.args[%d].i)' % (prog, i)
    if p.name == 'index' and 'VertexAttrib' in fn.name:
        return 'd.attrib_index(c.args[%d].u)' % i
    return None

# Rules whose parameter may legitimately be an address, not data: an offset
# into a bound buffer object (or a client array pointer set again at draw
# time from the ClientArray records).
ADDRESS_OK = {'client_array', 'indices', 'image', 'pack_image', 'bitmap', 'multi_indices'}
# The binding that makes such an address an offset (client arrays: the
# ClientArray records point them at recorded data before each draw).
BUFFER_BINDING = {'indices': '0x8895', 'multi_indices': '0x8895',  # GL_ELEMENT_ARRAY_BUFFER_BINDING
                  'image': '0x88EF', 'bitmap': '0x88EF',             # GL_PIXEL_UNPACK_BUFFER_BINDING
                  'pack_image': '0x88ED'}                            # GL_PIXEL_PACK_BUFFER_BINDING


# Queries whose answer can exceed Dispatch::out's 64 KiB minimum and whose size
# the model does not give (a texture image): not dispatched. Every other
# query's answer fits (glGetMap*: at most MAX_EVAL_ORDER^2 points of 4
# doubles; glGetPolygonStipple: 128 bytes) or has a size rule.
UNSIZED_QUERIES = {'glGetCompressedTexImage', 'glGetCompressedTexImageARB'}


def skipped(fn):
    """Functions with no effect on what is rendered: never dispatched.
    Queries all (glGet*, glGetStringi, glIs*, glCheckFramebufferStatus and its
    EXT name): their outputs are in the trace as Output records and return
    values."""
    n = fn.name
    return (n.startswith('glGet') or n.startswith('glIs') or n.startswith('glAreTexturesResident')
            or n in ('glCheckFramebufferStatus', 'glCheckFramebufferStatusEXT'))


def scalar_expr(p, i):
    k = p.kind
    v = 'c.args[%d]' % i
    if k == 'f32':
        return '%s.f' % v
    if k == 'f64':
        return '%s.d' % v
    if k in ('i8', 'i16', 'i32', 'i64'):
        return 'static_cast<%s>(%s.i)' % (p.ctype, v)
    if k == 'handle':
        return 'reinterpret_cast<%s>(static_cast<uintptr_t>(%s.u))' % (p.ctype, v)
    return 'static_cast<%s>(%s.u)' % (p.ctype, v)


def recorded_bytes(fn, p):
    """C++ expression of the bytes the call reads from input array p (the
    capture's size rule, gltape/gl_sizes.h), or None when not checked here."""
    if p.size_rule == 'pack_image':
        return None
    return glapi.size_expr(fn, p, 'glsizes::', 'd.unpack()', lambda n, k: 'd.count(%s) * %d' % (n, k),
                           arg=lambda name: 'a_' + name)


def thunk(fn):
    """C++ body of the generic thunk, or None when the function cannot be
    dispatched generically (then it is reported as unsupported at run time)."""
    lines = []
    args = []
    gens = []
    deletes = []
    checks = []  # after every scalar local exists
    for i, p in enumerate(fn.params):
        ns = name_space(fn, p)
        if p.kind in ('string',):
            lines.append('  if (c.args[%d].tag == trace::Value::Tag::Address) return d.unrecorded(c, %d);' % (i, i))
            args.append('reinterpret_cast<%s>(d.in(c.args[%d]))' % (p.ctype, i))
        elif p.kind == 'array':
            if p.output:
                if ns:
                    n = fn.params[p.size_args[0]].name if p.size_args else None
                    if n is None:
                        return None
                    lines.append('  GLuint* names%d = static_cast<GLuint*>(d.out(%d, sizeof(GLuint) * d.count(%s)));'
                                 % (i, i, n))
                    gens.append('  d.generated(NameSpace::%s, %d, names%d, d.count(%s));' % (ns, i, i, n))
                    args.append('names%d' % i)
                else:
                    if fn.name in UNSIZED_QUERIES:
                        return None  # a query whose answer's size is not known here: not verified
                    size = glapi.size_expr(fn, p, 'glsizes::', 'd.unpack()', lambda n, k: 'd.count(%s) * %d' % (n, k),
                                           arg=lambda name: 'a_' + name)
                    args.append('static_cast<%s>(d.out(%d, %s))' % (p.ctype, i, size if size else '0'))
            else:
                if ns:
                    n = fn.params[p.size_args[0]].name if p.size_args else None
                    if n is None:
                        return None
                    lines.append('  if (c.args[%d].tag == trace::Value::Tag::Address) return d.unrecorded(c, %d);' % (i, i))
                    lines.append('  const GLuint* names%d = d.map_names(NameSpace::%s, c.args[%d], d.count(%s));'
                                 % (i, ns, i, n))
                    args.append('names%d' % i)
                    if fn.name.startswith('glDelete'):
                        deletes.append('  d.deleted(NameSpace::%s, c.args[%d], d.count(%s));' % (ns, i, n))
                else:
                    unpack_source = glapi.reads_unpack_buffer(fn, p)
                    if p.size_rule not in ADDRESS_OK and not unpack_source:
                        lines.append('  if (c.args[%d].tag == trace::Value::Tag::Address) return d.unrecorded(c, %d);'
                                     % (i, i))
                    n = recorded_bytes(fn, p)
                    if n is not None:
                        # the recorded data must cover what the call reads
                        checks.append('  if (c.args[%d].tag == trace::Value::Tag::Data && c.args[%d].size < size_t(%s)) '
                                      'return d.unrecorded(c, %d);' % (i, i, n, i))
                    if p.size_rule == 'indices':
                        # the recorded indices must cover what the call reads
                        lines.append('  if (!d.indices_fit(c.args[%d], d.count(%s), a_%s)) return d.unrecorded(c, %d);'
                                     % (i, fn.params[p.size_args[0]].name, fn.params[p.size_args[1]].name, i))
                    binding = '0x88EF' if unpack_source else BUFFER_BINDING.get(p.size_rule)  # GL_PIXEL_UNPACK_BUFFER_BINDING
                    if binding:
                        # an address is an offset only while a buffer is bound:
                        # otherwise it points into the traced process
                        lines.append('  if (c.args[%d].tag == trace::Value::Tag::Address && !d.buffer_bound(%s)) '
                                     'return d.unrecorded(c, %d);' % (i, binding, i))
                    args.append('(%s)(d.in(c.args[%d]))' % (p.ctype, i))
        else:
            e = scalar_expr(p, i)
            target = TARGET_NAME_PARAMS.get(p.name) if p.base == 'GLuint' else None
            names = [q.name for q in fn.params]
            if ns:
                e = 'd.name(NameSpace::%s, c.args[%d].u)' % (ns, i)
            elif target in names:
                e = ('d.name(c.args[%d].u == %s ? NameSpace::Renderbuffer : NameSpace::Texture, c.args[%d].u)'
                     % (names.index(target), GL_RENDERBUFFER, i))
            elif location_expr(fn, p, i):
                e = location_expr(fn, p, i)
            # keep parameter names readable for count expressions
            lines.append('  const %s %s = %s;' % (p.ctype, 'a_' + p.name, e))
            args.append('a_' + p.name)
    lines.extend(checks)
    # count expressions refer to the parameter's local name
    body = []
    for ln in lines:
        for p in fn.params:
            ln = ln.replace('d.count(%s)' % p.name, 'd.count(a_%s)' % p.name)
        body.append(ln)
    gens = [g.replace('d.count(', 'd.count(a_') for g in gens]
    deletes = [g.replace('d.count(', 'd.count(a_') for g in deletes]
    ptypes = ', '.join(p.ctype for p in fn.params)
    call = 'reinterpret_cast<%s (*)(%s)>(d.procs[F(%s)])(%s)' % (fn.ret_ctype, ptypes, fn.name, ', '.join(args))
    body.extend(deletes)
    if fn.ret_ctype != 'void' and '*' not in fn.ret_ctype:
        # --verify compares what queries (and glRenderMode) return with the trace
        body.append('  d.returned = static_cast<int64_t>(%s);' % call)
    else:
        body.append('  %s;' % call)
    body.extend(gens)
    if fn.name in RETURN_NAMES:
        body.append('  if (c.ret.tag == trace::Value::Tag::Scalar && c.ret.u && d.returned)')
        body.append('    d.names->maps[static_cast<size_t>(NameSpace::%s)].set(static_cast<uint32_t>(c.ret.u), '
                    'static_cast<uint32_t>(d.returned));' % RETURN_NAMES[fn.name])
    return body


def main():
    khronos, out = sys.argv[1], sys.argv[2]
    model = glapi.load(khronos)
    head = ['// Generated by replay/gen/gen_dispatch.py from the API model. Do not edit.\n',
            '#include <GL/gl.h>\n#include <GL/glext.h>\n\n#include <cstdint>\n\n',
            '#include "dispatch.h"\n#include "gltape/gl_sizes.h"\n\n',
            'namespace gltape::replay {\n',
            '#define F(name) static_cast<size_t>(api::Fn::name)\n',
            'namespace {\n']
    body = []
    table = []
    specials_seen = set()
    for fn in model.functions:
        if fn.api != 'gl':
            table.append('  {nullptr, ThunkKind::NotGL},  // %s\n' % fn.name)
            continue
        if fn.name in SPECIAL:
            specials_seen.add(fn.name)
            table.append('  {special_%s, ThunkKind::Special},\n' % fn.name)
            continue
        lines = thunk(fn)
        if skipped(fn):
            # dispatched only under --verify, which compares the answers
            # (pointer returns, glGetString, are called but not compared)
            if lines is None:
                table.append('  {nullptr, ThunkKind::Skip},  // %s\n' % fn.name)
                continue
            kind = 'Query'
        else:
            kind = 'Generic'
        if lines is None:
            table.append('  {nullptr, ThunkKind::Unsupported},  // %s\n' % fn.name)
            continue
        body.append('void t_%s(Dispatch& d, const trace::Call& c) {\n' % fn.name)
        body.append('  (void)c;\n' if not fn.params else '')
        body.append('\n'.join(lines) + '\n}\n')
        table.append('  {t_%s, ThunkKind::%s},\n' % (fn.name, kind))
    missing = SPECIAL - specials_seen
    if missing:
        raise SystemExit('gen_dispatch: special functions not in the model: %s' % ', '.join(sorted(missing)))
    decl = ['}  // namespace\n\n']
    text = ''.join(head) + ''.join(body) + ''.join(decl)
    text += 'const ThunkEntry kThunkTable[] = {\n' + ''.join(table) + '};\n'
    text += 'const size_t kThunkCount = %d;\n' % len(table)
    text += 'static_assert(sizeof(kThunkTable) / sizeof(kThunkTable[0]) == static_cast<size_t>(api::Fn::Count));\n'
    text += '#undef F\n}  // namespace gltape::replay\n'
    os.makedirs(os.path.dirname(out), exist_ok=True)
    if not (os.path.exists(out) and open(out).read() == text):
        with open(out, 'w') as f:
            f.write(text)


if __name__ == '__main__':
    main()
