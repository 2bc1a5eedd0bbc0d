#!/usr/bin/env python3
"""Generates softgl's entry-point table (the names softgl_get_proc_address
resolves) from the API model (format/gen/glapi.py), so that capture, replay
and the pipeline agree on one list of functions.

Every GL function of the model is an entry point of softgl, except:
  - the vertex attribute variants, which gen_vertex_variants.py generates
    and lists itself (its names file is read to leave them out here);
  - the functions of NOT_IMPLEMENTED features, unless listed in
    IMPLEMENTED_ANYWAY.
An extension function that gl.xml aliases to an implemented core function
resolves to that core function (SGL_ALIAS); EXTRA_ALIASES adds the
extension names gl.xml does not alias. A name listed here that softgl does
not define fails the link (the table takes each function's address).

usage: gen_entry_points.py KHRONOS_DIR VERTEX_VARIANT_NAMES.inc OUT.inc
"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'format', 'gen'))
import glapi  # noqa: E402

# Features of the model softgl does not implement (GLSL, multisampled
# framebuffers and textures, assembly programs). Replaying a
# trace that calls them on soft reports the calls as missing.
NOT_IMPLEMENTED = {
    'GL_VERSION_2_0', 'GL_VERSION_2_1', 'GL_VERSION_3_0', 'GL_VERSION_3_1', 'GL_EXT_framebuffer_multisample',
    'GL_ARB_texture_multisample', 'GL_ARB_texture_storage_multisample', 'GL_ARB_vertex_program',
    'GL_ARB_fragment_program',
}
# Functions of those features softgl implements all the same.
IMPLEMENTED_ANYWAY = {
    'glStencilFuncSeparate', 'glStencilOpSeparate', 'glStencilMaskSeparate',  # GL 2.0 two-sided stencil
    'glBlendEquationSeparate',  # GL 2.0 / EXT_blend_equation_separate
    'glDrawBuffers',  # one draw buffer (GL_MAX_DRAW_BUFFERS 1)
    'glGetStringi',  # GL 3.0's enumeration of the extension list (main/get.cpp)
}
# GL 2.0/2.1's program API (main/shader_objects.cpp: GLSL 1.10/1.20, the
# shader/ stage). GL_VERSION stays 1.5 (the rest of 2.0/2.1 is missing);
# the ARB_shader_objects/vertex_shader/fragment_shader names gl.xml aliases
# to these resolve to them.
IMPLEMENTED_ANYWAY |= {
    'glAttachShader', 'glBindAttribLocation', 'glCompileShader', 'glCreateProgram', 'glCreateShader',
    'glDeleteProgram', 'glDeleteShader', 'glDetachShader', 'glDisableVertexAttribArray', 'glEnableVertexAttribArray',
    'glGetActiveAttrib', 'glGetActiveUniform', 'glGetAttachedShaders', 'glGetAttribLocation', 'glGetProgramiv',
    'glGetProgramInfoLog', 'glGetShaderiv', 'glGetShaderInfoLog', 'glGetShaderSource', 'glGetUniformLocation',
    'glGetUniformfv', 'glGetUniformiv', 'glGetVertexAttribdv', 'glGetVertexAttribfv', 'glGetVertexAttribiv',
    'glGetVertexAttribPointerv', 'glIsProgram', 'glIsShader', 'glLinkProgram', 'glShaderSource', 'glUseProgram',
    'glValidateProgram', 'glVertexAttribPointer',
    'glUniformMatrix2fv', 'glUniformMatrix3fv', 'glUniformMatrix4fv',
    'glUniformMatrix2x3fv', 'glUniformMatrix3x2fv', 'glUniformMatrix2x4fv', 'glUniformMatrix4x2fv',
    'glUniformMatrix3x4fv', 'glUniformMatrix4x3fv',
}
IMPLEMENTED_ANYWAY |= {'glUniform%d%s' % (n, t) for n in (1, 2, 3, 4) for t in ('f', 'i', 'fv', 'iv')}
IMPLEMENTED_ANYWAY |= {'glVertexAttrib%d%s' % (n, t) for n in (1, 2, 3, 4) for t in ('d', 'dv', 'f', 'fv', 's', 'sv')}
IMPLEMENTED_ANYWAY |= {'glVertexAttrib4' + t for t in ('Nbv', 'Niv', 'Nsv', 'Nub', 'Nubv', 'Nuiv', 'Nusv', 'bv', 'iv',
                                                        'ubv', 'uiv', 'usv')}
# Extension names of implemented functions that gl.xml does not alias:
# EXT_texture_object's (its names differ from GL 1.1's only in sharing the
# default textures, which softgl's objects do too) and ARB_multisample's.
EXTRA_ALIASES = {
    'glGenTexturesEXT': 'glGenTextures', 'glDeleteTexturesEXT': 'glDeleteTextures',
    'glIsTextureEXT': 'glIsTexture', 'glAreTexturesResidentEXT': 'glAreTexturesResident',
    'glSampleCoverageARB': 'glSampleCoverage',
}


def main():
    khronos, variant_names, out = sys.argv[1], sys.argv[2], sys.argv[3]
    model = glapi.load(khronos)
    with open(variant_names) as f:
        variants = set(re.findall(r'SGL_(?:ENTRY|ALIAS)\((\w+)', f.read()))
    gl = {fn.name: fn for fn in model.functions if fn.api == 'gl'}

    def implemented(fn):
        return fn.name in IMPLEMENTED_ANYWAY or fn.feature not in NOT_IMPLEMENTED

    entries, aliases = [], []
    for fn in gl.values():
        if fn.name in variants or not implemented(fn) or fn.name in EXTRA_ALIASES:
            continue
        core = gl.get(fn.alias) if fn.alias else None
        if core is not None and implemented(core):
            aliases.append((fn.name, core.name))
        else:
            entries.append(fn.name)
    for name in IMPLEMENTED_ANYWAY:
        if name not in gl:
            raise SystemExit('gen_entry_points.py: %s is not in the API model' % name)
    for name, core in EXTRA_ALIASES.items():
        if core not in gl or not implemented(gl[core]):
            raise SystemExit('gen_entry_points.py: alias %s of %s, which softgl does not implement' % (name, core))
        aliases.append((name, core))

    lines = ['// Generated by pipeline/gen/gen_entry_points.py from the API model. Do not edit.',
             '// SGL_ENTRY(name): a function softgl defines; SGL_ALIAS(name, core): an',
             '// extension name resolving to the core function.']
    lines += ['SGL_ENTRY(%s)' % n for n in sorted(entries)]
    lines += ['SGL_ALIAS(%s, %s)' % a for a in sorted(aliases)]
    text = '\n'.join(lines) + '\n'
    old = None
    if os.path.exists(out):
        with open(out) as f:
            old = f.read()
    if old != text:
        with open(out, 'w') as f:
            f.write(text)


if __name__ == '__main__':
    main()
