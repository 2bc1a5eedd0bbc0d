"""The gltape API model: parsed once from Khronos' gl.xml and glx.xml.

Usage:
    import glapi
    model = glapi.load('/usr/share/khronos-api')
    for fn in model.functions: print(fn.name, [p.kind for p in fn.params])

Every generator of the project (format table, capture wrappers, replay
dispatch) imports this module, so the API is described once.  The scope is
given by FEATURES/EXTENSIONS below (and single commands of later versions,
GL_EXTRA_COMMANDS); sizes the XML leaves as COMPSIZE(...) come
from param_sizes.txt beside this file; EGL (no XML here) from egl_functions.txt.
"""
import os
import re
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))

GL_FEATURES = ['GL_VERSION_1_0', 'GL_VERSION_1_1', 'GL_VERSION_1_2',
               'GL_VERSION_1_3', 'GL_VERSION_1_4', 'GL_VERSION_1_5',
               # Shaders: GL 1.x programs (piglit's GL 1.x tests, freeglut)
               # compile GLSL on every current driver, and GL 2.1 adds only
               # non-square uniform matrices and pixel buffer enums.
               'GL_VERSION_2_0', 'GL_VERSION_2_1']
GL_EXTENSIONS = [
    'GL_ARB_multitexture', 'GL_ARB_transpose_matrix', 'GL_ARB_texture_compression',
    'GL_ARB_point_parameters', 'GL_ARB_window_pos', 'GL_ARB_vertex_buffer_object',
    'GL_ARB_occlusion_query', 'GL_EXT_texture_object', 'GL_EXT_vertex_array',
    'GL_EXT_compiled_vertex_array', 'GL_EXT_draw_range_elements', 'GL_EXT_texture3D',
    'GL_EXT_blend_color', 'GL_EXT_blend_minmax', 'GL_EXT_blend_subtract',
    'GL_EXT_blend_func_separate', 'GL_EXT_fog_coord', 'GL_EXT_secondary_color',
    'GL_EXT_multi_draw_arrays', 'GL_EXT_framebuffer_object',
    # What GL 1.x programs reach on today's drivers beyond GL 1.5: framebuffer
    # objects under their core names (ARB_framebuffer_object, GL 3.0 core but
    # offered by every compatibility context), blits, multisample
    # renderbuffers, packed depth/stencil, and the texture and stencil
    # extensions older games and piglit's GL 1.x tests use. Most add only
    # enums: they name values in `gltape dump` and give pname counts.
    'GL_ARB_framebuffer_object', 'GL_EXT_framebuffer_blit', 'GL_EXT_framebuffer_multisample',
    'GL_EXT_packed_depth_stencil', 'GL_ARB_texture_rectangle', 'GL_EXT_texture_filter_anisotropic',
    'GL_SGIS_generate_mipmap', 'GL_EXT_texture_lod_bias', 'GL_EXT_stencil_two_side',
    'GL_ATI_separate_stencil', 'GL_ARB_point_sprite', 'GL_EXT_texture_sRGB', 'GL_EXT_abgr',
    'GL_EXT_texture_swizzle', 'GL_ARB_texture_compression_rgtc', 'GL_EXT_texture_compression_s3tc',
    # Immutable texture storage and multisample textures: piglit's GL 1.x
    # tests make their textures and framebuffers with them where offered
    # (no pointer parameters: nothing to size).
    'GL_ARB_texture_storage', 'GL_ARB_texture_multisample',
    # Writes into a part of a buffer object (piglit's pixel-buffer tests,
    # streaming vertex buffers): what the program wrote through the mapping
    # is recorded at glFlushMappedBufferRange / glUnmapBuffer (capture/README.md).
    'GL_ARB_map_buffer_range',
    # What piglit's GL 1.x tests (through their framework) also reach where
    # offered: multisample texture storage, sampler objects (a bound sampler
    # overrides its unit's texture parameters), float depth textures (enums).
    'GL_ARB_texture_storage_multisample', 'GL_ARB_sampler_objects', 'GL_ARB_depth_buffer_float',
    # Assembly vertex and fragment programs: the shaders of GL 1.x-era games
    # (and of piglit's texgen); recorded and replayed on system GL, listed as
    # lacking on soft.
    'GL_ARB_vertex_program', 'GL_ARB_fragment_program',
    # The flat-shading vertex (piglit's clipflat, line-flat-clip-color),
    # image copies between textures (tex3d-maxsize) and IBM's glMultiDraw*
    # with a mode per draw (dlist-multidrawarrays): offered by Mesa's
    # compatibility contexts and used where offered.
    'GL_ARB_provoking_vertex', 'GL_EXT_provoking_vertex', 'GL_ARB_copy_image', 'GL_IBM_multimode_draw_arrays',
]
# Single commands and enums of later GL versions, without the rest of their
# version: GL 1.x programs (and the libraries they link, GLUT, SDL, GLFW,
# piglit's framework) call these on every current driver, mostly to list
# extensions the GL 3.0 way. Taking all of GL 3.0 would bring in shaders,
# vertex attributes and integer textures no GL 1.x replay can use.
GL_EXTRA_COMMANDS = [
    ('glGetStringi', 'GL_VERSION_3_0'),   # glGetStringi(GL_EXTENSIONS, i): extension probes
    # a buffer bound to an indexed target (uniform blocks of GLSL 1.40,
    # transform feedback): without them a program's uniform block has no
    # buffer on replay (piglit's rasterpos; Mesa then crashes in glRasterPos)
    ('glBindBufferBase', 'GL_VERSION_3_0'), ('glBindBufferRange', 'GL_VERSION_3_0'),
    # and the block's binding point (its index is the linker's: the same on
    # the Mesa that recorded it, passed as recorded)
    ('glGetUniformBlockIndex', 'GL_VERSION_3_1'), ('glUniformBlockBinding', 'GL_VERSION_3_1'),
]
GL_EXTRA_ENUMS = [
    'GL_NUM_EXTENSIONS', 'GL_MAJOR_VERSION', 'GL_MINOR_VERSION',  # GL 3.0, asked with the above
    'GL_CONTEXT_FLAGS',                                            # GL 3.0, asked by GLFW/SDL
    'GL_CONTEXT_PROFILE_MASK',                                     # GL 3.2, asked by GLFW/SDL
]
# Twins to resolve when a backend lacks a function (the replay's entry-point
# resolution, Function::fallback). ARB_framebuffer_object's core names and
# EXT_framebuffer_object's are the same operations, but gl.xml aliases only
# those whose semantics are identical. glBindFramebuffer/glBindRenderbuffer
# differ slightly (ARB_framebuffer_object's require names from glGen*,
# EXT_framebuffer_object's accept any unused name), so gl.xml gives them no
# <alias> and they are listed here: a program's core call binds a generated
# name, which the EXT function binds the same way. GL_DRAW_FRAMEBUFFER and
# GL_READ_FRAMEBUFFER targets are not EXT_framebuffer_object's: a backend
# without them says so with a GL error. The other core names reach their EXT
# twins through gl.xml's aliases (load() fills `fallback` from them too).
FALLBACKS = {
    'glBindFramebuffer': 'glBindFramebufferEXT',
    'glBindRenderbuffer': 'glBindRenderbufferEXT',
}
GLX_FEATURES = ['GLX_VERSION_1_0', 'GLX_VERSION_1_1', 'GLX_VERSION_1_2',
                'GLX_VERSION_1_3', 'GLX_VERSION_1_4']
GLX_EXTENSIONS = ['GLX_ARB_get_proc_address', 'GLX_ARB_create_context',
                  'GLX_EXT_swap_control', 'GLX_MESA_swap_control', 'GLX_SGI_swap_control']

# How a C type is stored in a trace.  Kinds are shared with format/include/gltape/api_model.h.
KINDS = ['void', 'bool', 'i8', 'u8', 'i16', 'u16', 'i32', 'u32', 'i64', 'u64',
         'f32', 'f64', 'enum', 'bitfield', 'handle', 'string', 'array', 'opaque']

SCALAR_KIND = {
    'GLenum': 'enum', 'GLbitfield': 'bitfield', 'GLboolean': 'bool',
    'GLbyte': 'i8', 'GLubyte': 'u8', 'GLchar': 'i8', 'GLcharARB': 'i8',
    'GLshort': 'i16', 'GLushort': 'u16',
    'GLint': 'i32', 'GLsizei': 'i32', 'GLuint': 'u32', 'GLfixed': 'i32',
    'GLfloat': 'f32', 'GLclampf': 'f32', 'GLdouble': 'f64', 'GLclampd': 'f64',
    'GLintptr': 'i64', 'GLsizeiptr': 'i64', 'GLintptrARB': 'i64', 'GLsizeiptrARB': 'i64',
    'GLint64': 'i64', 'GLuint64': 'u64',
    # GLX / X11
    'Bool': 'i32', 'int': 'i32', 'unsigned int': 'u32', 'long': 'i64', 'unsigned long': 'u64',
    'GLXDrawable': 'u64', 'GLXPixmap': 'u64', 'GLXWindow': 'u64', 'GLXPbuffer': 'u64',
    'GLXContextID': 'u64', 'Window': 'u64', 'Pixmap': 'u64', 'Font': 'u64', 'Colormap': 'u64',
    'GLXContext': 'handle', 'GLXFBConfig': 'handle', '__GLXextFuncPtr': 'handle',
    # EGL
    'EGLBoolean': 'u32', 'EGLint': 'i32', 'EGLenum': 'u32', 'EGLAttrib': 'i64',
    'EGLDisplay': 'handle', 'EGLConfig': 'handle', 'EGLContext': 'handle', 'EGLSurface': 'handle',
    'EGLNativeDisplayType': 'handle', 'EGLNativeWindowType': 'u64', 'EGLNativePixmapType': 'u64',
    '__eglMustCastToProperFunctionPointerType': 'handle',
}
ELEM_SIZE = {'bool': 1, 'i8': 1, 'u8': 1, 'i16': 2, 'u16': 2, 'i32': 4, 'u32': 4,
             'i64': 8, 'u64': 8, 'f32': 4, 'f64': 8, 'enum': 4, 'bitfield': 4, 'handle': 8}


class Param:
    def __init__(self, name, ctype, base, pointer_depth, is_const, group, length):
        self.name = name
        self.ctype = ctype          # full C declaration type, e.g. 'const GLfloat *'
        self.base = base            # base type name, e.g. 'GLfloat'
        self.pointer_depth = pointer_depth
        self.is_const = is_const
        self.group = group or ''
        self.len = length or ''
        self.kind = None            # one of KINDS
        self.elem = 'void'          # element kind for arrays
        self.output = False         # non-const pointer the implementation writes
        self.size_rule = 'none'     # see param_sizes.txt
        self.size_args = []         # parameter indices the rule reads
        self.size_value = 0         # count for 'fixed', factor for 'param'

    def decl(self):
        t = self.ctype
        return t + ('' if t.endswith('*') else ' ') + self.name


class Function:
    def __init__(self, name, api, ret_ctype, ret_base, params, alias):
        self.name = name
        self.api = api            # 'gl', 'glx', 'egl'
        self.ret_ctype = ret_ctype
        self.ret_base = ret_base
        self.params = params
        self.alias = alias        # the core function this extension one aliases, or ''
        self.ret_kind = 'void'
        self.stable_id = fnv1a32(name)
        self.feature = ''
        self.fallback = ''        # twin to resolve when a backend lacks this one (FALLBACKS, aliases)

    def decl_params(self):
        return ', '.join(p.decl() for p in self.params) or 'void'

    def call_args(self):
        return ', '.join(p.name for p in self.params)


def fnv1a32(s):
    h = 0x811c9dc5
    for c in s.encode():
        h ^= c
        h = (h * 0x01000193) & 0xffffffff
    return h


def _text(elem):
    return ''.join(elem.itertext())


def _parse_decl(elem):
    """Return (name, full C type, base type, pointer depth, const?) of <proto>/<param>."""
    name = elem.find('name').text
    pt = elem.find('ptype')
    full = _text(elem)
    ctype = full[:full.rfind(name)].strip()
    ctype = re.sub(r'\s+', ' ', ctype).replace(' *', '*').replace('*', ' *').replace('* ', '*').strip()
    ctype = re.sub(r'\s*\*', ' *', ctype).replace(' * *', ' **').replace('* const', '*const')
    base = pt.text if pt is not None else re.sub(r'\bconst\b|\*', '', ctype).strip()
    depth = ctype.count('*')
    is_const = ctype.startswith('const')
    return name, ctype, base, depth, is_const


def _classify_scalar(base):
    if base in SCALAR_KIND:
        return SCALAR_KIND[base]
    raise KeyError('no kind for C type %r' % base)


def _classify(p, fname):
    if p.pointer_depth == 0:
        p.kind = _classify_scalar(p.base)
        return
    # (a GLchar name of no given length, e.g. glGetUniformBlockIndex's, is a
    # NUL-terminated string too; glPolygonStipple's GLubyte mask is not)
    if p.base in ('GLchar', 'GLcharARB', 'char', 'GLubyte') and p.is_const and p.pointer_depth == 1 \
            and (p.len in ('', 'COMPSIZE(name)') or (p.len == 'COMPSIZE()' and p.base != 'GLubyte')):
        p.kind = 'string'
        return
    if p.base in ('Display', 'XVisualInfo', 'XID', 'GLXFBConfigSGIX') or \
            (p.base == 'void' and fname.startswith(('glX', 'egl'))):
        p.kind = 'handle'
        return
    p.kind = 'array'
    p.output = not p.is_const
    if p.base in ('void', 'GLvoid'):
        p.elem = 'u8'
    elif p.pointer_depth > 1:
        p.elem = 'handle'
    else:
        p.elem = _classify_scalar(p.base)


def _load_sizes():
    table = {}
    with open(os.path.join(HERE, 'param_sizes.txt')) as f:
        for line in f:
            line = line.split('#', 1)[0].split()
            if not line:
                continue
            fn, param, rule = line[0], line[1], line[2]
            table[(fn, param)] = (rule, line[3:])
    return table


def _assign_size(fn, p, sizes):
    names = [q.name for q in fn.params]
    rule = sizes.get((fn.name, p.name))
    if rule is None and p.alias_of is not None:
        rule = sizes.get((p.alias_of, p.name))
    if rule is not None:
        p.size_rule, args = rule
        p.size_args = []
        for a in args:
            if a.isdigit():
                p.size_value = int(a)
            else:
                if a not in names:
                    raise ValueError('%s: size rule names unknown param %s' % (fn.name, a))
                p.size_args.append(names.index(a))
        return
    length = p.len
    if re.fullmatch(r'\d+', length):
        p.size_rule, p.size_value = 'fixed', int(length)
        return
    m = re.fullmatch(r'(\w+)(?:\s*\*\s*(\d+))?', length)
    if m and m.group(1) in names:
        p.size_rule = 'param'
        p.size_args = [names.index(m.group(1))]
        p.size_value = int(m.group(2) or 1)
        return
    p.size_rule = 'unknown'


class Model:
    def __init__(self):
        self.functions = []
        self.enums = []           # (name, value, groups)
        self.by_name = {}


def load(khronos_dir):
    model = Model()
    sizes = _load_sizes()
    _load_gl(model, os.path.join(khronos_dir, 'gl.xml'))
    _load_glx(model, os.path.join(khronos_dir, 'glx.xml'))
    _load_egl(model)
    for fn in model.functions:
        for p in fn.params:
            p.alias_of = fn.alias or None
            if p.kind == 'array':
                _assign_size(fn, p, sizes)
                if p.size_rule == 'shader_source':
                    p.elem = 'i8'  # recorded as the characters, not the pointers
    ids = {}
    for fn in model.functions:
        if fn.stable_id in ids:
            raise ValueError('stable id collision: %s %s' % (fn.name, ids[fn.stable_id]))
        ids[fn.stable_id] = fn.name
        model.by_name[fn.name] = fn
    _assign_fallbacks(model)
    return model


def _signature(fn):
    return (fn.ret_kind, [(p.kind, p.elem) for p in fn.params])


def _assign_fallbacks(model):
    """fn.fallback: FALLBACKS' twin, else the first extension function of the
    model that gl.xml aliases to fn (an extension name of the same operation)."""
    for name, twin in FALLBACKS.items():
        fn, tw = model.by_name.get(name), model.by_name.get(twin)
        if fn is None or tw is None:
            raise ValueError('FALLBACKS: %s -> %s, not both in the model' % (name, twin))
        if _signature(fn) != _signature(tw):
            raise ValueError('FALLBACKS: %s and %s differ in their parameters' % (name, twin))
        fn.fallback = twin
    for fn in model.functions:
        core = model.by_name.get(fn.alias) if fn.alias else None
        if core is not None and not core.fallback:
            core.fallback = fn.name


def _commands(root):
    out = {}
    for cmd in root.find('commands').findall('command'):
        proto = cmd.find('proto')
        name, ctype, base, depth, is_const = _parse_decl(proto)
        params = []
        for pe in cmd.findall('param'):
            pname, pctype, pbase, pdepth, pconst = _parse_decl(pe)
            params.append(Param(pname, pctype, pbase, pdepth, pconst, pe.get('group'), pe.get('len')))
        alias = cmd.find('alias')
        out[name] = (ctype, base, depth, params, alias.get('name') if alias is not None else '')
    return out


def _required(root, api, features, extensions, extra=()):
    """(command, feature or extension) of the scope, in gl.xml order; `extra`
    lists single (command, feature) pairs taken from outside the scope."""
    names = []
    seen = set()
    for feat in root.iter('feature'):
        if feat.get('api') == api and feat.get('name') in features:
            for req in feat.findall('require'):
                for c in req.findall('command'):
                    if c.get('name') not in seen:
                        seen.add(c.get('name')); names.append((c.get('name'), feat.get('name')))
    exts = {e.get('name'): e for e in root.iter('extension')}
    for ename in extensions:
        e = exts[ename]
        for req in e.findall('require'):
            if req.get('api') not in (None, api):
                continue
            for c in req.findall('command'):
                if c.get('name') not in seen:
                    seen.add(c.get('name')); names.append((c.get('name'), ename))
    for name, feature in extra:
        if name in seen:
            raise ValueError('%s is already in the scope: remove it from the extra commands' % name)
        owner = [f for f in root.iter('feature') if f.get('api') == api and f.get('name') == feature and
                 any(c.get('name') == name for c in f.iter('command'))]
        if not owner:
            raise ValueError('%s is not a command of %s' % (name, feature))
        seen.add(name); names.append((name, feature))
    return names


def _add(model, api, cmds, names):
    for name, feature in names:
        ctype, base, depth, params, alias = cmds[name]
        fn = Function(name, api, ctype, base, params, alias)
        fn.feature = feature
        for p in params:
            _classify(p, name)
        if ctype == 'void':
            fn.ret_kind = 'void'
        elif depth:
            fn.ret_kind = 'string' if base in ('GLubyte', 'char') else 'handle'
        else:
            fn.ret_kind = _classify_scalar(base)
        model.functions.append(fn)


def _load_gl(model, path):
    root = ET.parse(path).getroot()
    cmds = _commands(root)
    _add(model, 'gl', cmds, _required(root, 'gl', GL_FEATURES, GL_EXTENSIONS, GL_EXTRA_COMMANDS))
    wanted = set(GL_EXTRA_ENUMS)
    for feat in root.iter('feature'):
        if feat.get('api') == 'gl' and feat.get('name') in GL_FEATURES:
            for e in feat.iter('enum'):
                wanted.add(e.get('name'))
    for ext in root.iter('extension'):
        if ext.get('name') in GL_EXTENSIONS:
            for req in ext.findall('require'):
                if req.get('api') in (None, 'gl'):
                    for e in req.findall('enum'):
                        wanted.add(e.get('name'))
    found = set()
    for enums in root.iter('enums'):
        for e in enums.findall('enum'):
            n = e.get('name')
            if n in wanted and e.get('api') in (None, 'gl'):
                found.add(n)
                model.enums.append((n, int(e.get('value'), 0), (e.get('group') or '').split(',')))
    missing = set(GL_EXTRA_ENUMS) - found
    if missing:
        raise ValueError('extra enums not in gl.xml: %s' % ', '.join(sorted(missing)))


def _load_glx(model, path):
    root = ET.parse(path).getroot()
    cmds = _commands(root)
    _add(model, 'glx', cmds, _required(root, 'glx', GLX_FEATURES, GLX_EXTENSIONS))


def _load_egl(model):
    """EGL has no XML here: egl_functions.txt lists C prototypes, one a line."""
    with open(os.path.join(HERE, 'egl_functions.txt')) as f:
        for line in f:
            line = line.split('#', 1)[0].strip()
            if not line:
                continue
            m = re.fullmatch(r'(.+?)\s*\b(egl\w+)\s*\((.*)\)\s*;?', line)
            ret, name, args = m.group(1).strip(), m.group(2), m.group(3).strip()
            params = []
            if args and args != 'void':
                for a in args.split(','):
                    a = a.strip()
                    am = re.fullmatch(r'(.+?)\s*(\w+)', a)
                    ctype, pname = am.group(1).strip(), am.group(2)
                    base = re.sub(r'\bconst\b|\*', '', ctype).strip()
                    depth = ctype.count('*')
                    length = ''
                    params.append(Param(pname, ctype, base, depth, ctype.startswith('const'), '', length))
            fn = Function(name, 'egl', ret, re.sub(r'\bconst\b|\*', '', ret).strip(), params, '')
            fn.feature = 'EGL_1_5'
            for p in params:
                _classify(p, name)
            fn.ret_kind = 'void' if ret == 'void' else _classify_scalar(fn.ret_base) if '*' not in ret else 'string'
            model.functions.append(fn)


def reads_unpack_buffer(fn, p):
    """Whether input array p of fn is read from the pixel unpack buffer
    while one is bound (GL 2.1 / ARB_pixel_buffer_object: pixel images,
    bitmaps, compressed images, pixel maps): its pointer is then an offset."""
    if p.output:
        return False
    if p.size_rule in ('image', 'bitmap'):
        return True
    return (fn.name.startswith('glCompressedTex') and p.name == 'data') or \
        (fn.name.startswith('glPixelMap') and p.name == 'values')


def writes_pack_buffer(fn, p):
    """Whether output array p of fn goes to the pixel pack buffer while one
    is bound (glReadPixels, glGetPixelMap*, glGetTexImage): its pointer is then
    an offset."""
    return p.output and p.size_rule in ('pack_image', 'pixel_map', 'tex_image')


def size_expr(fn, p, helpers, unpack, count, arg=lambda name: name, pack=None, pname=None):
    """C++ expression of the bytes array parameter p of fn spans under its
    size rule, or None for a rule these settings do not cover. Shared by the
    capture (bytes to record) and the replay (bytes the recorded data must
    hold): `helpers` is the namespace prefix of the gltape/gl_sizes.h
    functions, `unpack`/`pack` the pixel store expressions, `count(n, k)` the
    expression of n elements of k bytes, `arg` maps a parameter name to the
    local that holds it, `pname` overrides the pname_count function."""
    a = [arg(fn.params[i].name) for i in p.size_args]
    es = ELEM_SIZE.get(p.elem, 1)
    r = p.size_rule
    if r == 'fixed':
        return '%d' % (p.size_value * es)
    if r == 'param':
        return count(a[0], p.size_value * es)
    if r == 'pname':
        return '%s(%s) * %d' % (pname or helpers + 'pname_count', a[0], es)
    if r == 'image':
        return '%simage_bytes(%s, %s, %s)' % (helpers, unpack, ', '.join(a + ['1'] * (5 - len(a))),
                                             'true' if len(a) == 5 else 'false')
    if r == 'pack_image' and pack:
        return '%simage_bytes(%s, %s, %s, %s, %s, 1)' % ((helpers, pack) + tuple(a))
    if r == 'bitmap':
        if a:
            return '%sbitmap_bytes(%s, %s, %s)' % ((helpers, unpack) + tuple(a))
        return '%sbitmap_bytes(%s, %d, %d)' % (helpers, unpack, p.size_value, p.size_value)
    if r == 'strided':
        return '%sstrided_bytes(%s, %s, %d)' % (helpers, a[0], a[1], es)
    if r == 'call_lists':
        return '%scall_lists_bytes(%s, %s)' % ((helpers,) + tuple(a))
    if r == 'map1':
        return '%smap1_count(%s, %s, %s) * %d' % (helpers, a[0], a[1], a[2], es)
    if r == 'map2':
        return '%smap2_count(%s, %s, %s, %s, %s) * %d' % (helpers, a[0], a[1], a[2], a[3], a[4], es)
    return None
