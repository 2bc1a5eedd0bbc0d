// Linking (GL 2.1 2.15.2): one main per stage, prototypes resolved across
// the stage's shaders, no recursion, uniforms merged by name across stages,
// fragment varyings matched with vertex outputs, attribute locations, and
// the memory layout of each stage.
#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "shader/glsl.h"

namespace sgl::glsl {
namespace {

struct BuiltinName {
  const char* name;
  int slot;
};
const BuiltinName kBuiltins[] = {
    {"gl_Vertex", kVertexIn},
    {"gl_Color", kColorIn},
    {"gl_SecondaryColor", kSecondaryColorIn},
    {"gl_Normal", kNormalIn},
    {"gl_MultiTexCoord0", kMultiTexCoord0In},
    {"gl_MultiTexCoord1", kMultiTexCoord0In + 1},
    {"gl_MultiTexCoord2", kMultiTexCoord0In + 2},
    {"gl_MultiTexCoord3", kMultiTexCoord0In + 3},
    {"gl_MultiTexCoord4", kMultiTexCoord0In + 4},
    {"gl_MultiTexCoord5", kMultiTexCoord0In + 5},
    {"gl_MultiTexCoord6", kMultiTexCoord0In + 6},
    {"gl_MultiTexCoord7", kMultiTexCoord0In + 7},
    {"gl_FogCoord", kFogCoordIn},
    {"gl_Position", kPositionOut},
    {"gl_PointSize", kPointSizeOut},
    {"gl_ClipVertex", kClipVertexOut},
    {"gl_FrontColor", kFrontColorOut},
    {"gl_BackColor", kBackColorOut},
    {"gl_FrontSecondaryColor", kFrontSecondaryOut},
    {"gl_BackSecondaryColor", kBackSecondaryOut},
    {"gl_TexCoord", kTexCoordVar},
    {"gl_FogFragCoord", kFogFragCoordVar},
    {"gl_FragCoord", kFragCoordIn},
    {"gl_FrontFacing", kFrontFacingIn},
    {"gl_FragColor", kFragColorOut},
    {"gl_FragData", kFragDataOut},
    {"gl_FragDepth", kFragDepthOut},
    {"gl_PointCoord", kPointCoordIn},
    {"gl_ClipDistance", kClipDistanceOut},
    {"gl_PrimitiveID", kPrimitiveIdIn},
};

bool same_signature(const Function* a, const Function* b) {
  if (a->name != b->name || a->params.size() != b->params.size()) return false;
  for (size_t i = 0; i < a->params.size(); ++i)
    if (a->params[i]->type != b->params[i]->type) return false;
  return true;
}

// name, name.field, name[i] leaves of a uniform, as glGetActiveUniform lists them
void add_uniform_leaves(const std::string& name, const Type& t, int offset, bool builtin,
                        std::vector<UniformInfo>* out) {
  if (t.base == Base::kStruct) {
    int n = t.array ? t.array : 1;
    for (int i = 0; i < n; ++i) {
      std::string base = t.array ? name + "[" + std::to_string(i) + "]" : name;
      for (const StructField& f : t.st->fields)
        add_uniform_leaves(base + "." + f.name, f.type, offset + i * t.element_size() + f.offset, builtin, out);
    }
    return;
  }
  UniformInfo u;
  u.name = t.array ? name + "[0]" : name;
  u.type = t.element();
  u.array = t.array ? t.array : 1;
  u.offset = offset;
  u.builtin = builtin;
  out->push_back(u);
}

class Linker {
 public:
  explicit Linker(std::string* log) : log_(log) {}
  bool link_stage(ShaderStage stage, const std::vector<std::shared_ptr<Unit>>& units, Executable* exe);
  bool merge_uniforms(Executable* exe);
  bool match_varyings(Executable* exe);
  bool bind_attribs(const std::vector<AttribBinding>& bindings, Executable* exe);

 private:
  bool error(const std::string& m) {
    *log_ += "error: " + m + "\n";
    return false;
  }
  std::string* log_;
  std::map<std::string, std::pair<Type, int>> uniforms_;  // name -> type, offset
  int uniform_size_ = 0;
};

bool Linker::link_stage(ShaderStage stage, const std::vector<std::shared_ptr<Unit>>& units, Executable* exe) {
  const char* sname = stage == ShaderStage::kVertex ? "vertex" : "fragment";
  auto se = std::make_unique<StageExecutable>();
  se->stage = stage;
  se->units = units;
  for (int& o : se->off) o = -1;
  // main
  for (const auto& u : units)
    for (const auto& f : u->functions)
      if (f->name == "main" && f->body) {
        if (se->main) return error(std::string("function `main' defined more than once in the ") + sname + " shaders");
        se->main = f.get();
      }
  if (!se->main) return error(std::string(sname) + " shader lacks `main'");
  // prototypes
  for (const auto& u : units)
    for (const auto& f : u->functions) {
      if (f->body) continue;
      for (const auto& v : units)
        for (const auto& g : v->functions)
          if (g->body && same_signature(f.get(), g.get())) f->definition = g.get();
    }
  std::function<bool(Function*, std::set<Function*>&)> visit = [&](Function* f, std::set<Function*>& path) {
    Function* d = f->definition ? f->definition : f;
    if (!d->body) return error("unresolved reference to function `" + f->name + "'");
    if (path.count(d)) return error("function `" + d->name + "' has static recursion");
    path.insert(d);
    for (Function* c : d->calls)
      if (!visit(c, path)) return false;
    path.erase(d);
    return true;
  };
  std::set<Function*> path;
  if (!visit(se->main, path)) return false;
  for (const auto& u : units) {
    se->uses_derivatives = se->uses_derivatives || u->uses_derivatives;
    se->uses_discard = se->uses_discard || u->uses_discard;
  }
  // memory: globals by name (shared by the stage's shaders), then every other variable
  std::map<std::string, Variable*> globals;
  int mem = 0;
  for (const auto& u : units) {
    std::set<Variable*> is_global(u->globals.begin(), u->globals.end());
    for (Variable* v : u->globals) {
      if (v->storage == Storage::kUniform) continue;
      auto it = globals.find(v->name);
      if (it != globals.end()) {
        if (it->second->type != v->type)
          return error("`" + v->name + "' declared as " + type_name(it->second->type) + " and " + type_name(v->type));
        v->offset = it->second->offset;
        it->second->used = it->second->used || v->used;
        continue;
      }
      globals[v->name] = v;
      v->offset = mem;
      mem += v->type.size();
      se->globals.push_back(v);
    }
    for (const auto& v : u->vars)
      if (!is_global.count(v.get()) && v->storage == Storage::kMemory) {
        v->offset = mem;
        mem += v->type.size();
      }
  }
  se->memory_size = mem;
  for (const BuiltinName& b : kBuiltins) {
    auto it = globals.find(b.name);
    if (it != globals.end() && it->second->builtin) se->off[b.slot] = it->second->offset;
  }
  auto named_and_used = [&](const char* name) {
    auto it = globals.find(name);
    return it != globals.end() && it->second->builtin && it->second->used;
  };
  se->writes_clip_distance = stage == ShaderStage::kVertex && named_and_used("gl_ClipDistance");
  se->reads_primitive_id = stage == ShaderStage::kFragment && named_and_used("gl_PrimitiveID");
  if (stage == ShaderStage::kFragment) {
    auto fd = globals.find("gl_FragDepth");
    se->writes_depth = fd != globals.end() && fd->second->used;
    auto fc = globals.find("gl_FragColor");
    auto fdata = globals.find("gl_FragData");
    if (fc != globals.end() && fc->second->used && fdata != globals.end() && fdata->second->used)
      return error("fragment shader writes to both gl_FragColor and gl_FragData");
    // GLSL 1.30 fragment outputs: one colour buffer (GL_MAX_DRAW_BUFFERS 1)
    std::vector<const Variable*> outs;
    for (const Variable* v : se->globals)
      if (!v->builtin && v->qual == Qualifier::kOut && v->used) outs.push_back(v);
    const bool builtin_written =
        (fc != globals.end() && fc->second->used) || (fdata != globals.end() && fdata->second->used);
    if (!outs.empty() && builtin_written)
      return error("fragment shader writes to both a user-defined out variable (" + outs[0]->name +
                   ") and gl_FragColor or gl_FragData");
    if (outs.size() > 1)
      return error("fragment shader writes " + std::to_string(outs.size()) +
                   " out variables; softgl has one colour buffer (GL_MAX_DRAW_BUFFERS 1)");
    if (!outs.empty()) se->color_output = outs[0]->offset;
    else if (fdata != globals.end() && fdata->second->used) se->color_output = fdata->second->offset;
    else if (fc != globals.end()) se->color_output = fc->second->offset;
  }
  // uniforms of the stage
  for (const auto& u : units)
    for (Variable* v : u->globals) {
      if (v->storage != Storage::kUniform) continue;
      auto it = uniforms_.find(v->name);
      if (it != uniforms_.end()) {
        if (it->second.first != v->type)
          return error("uniform `" + v->name + "' declared as type " + type_name(it->second.first) + " and type " +
                       type_name(v->type));
        v->offset = it->second.second;
        continue;
      }
      bool used = false;
      for (const auto& w : units)
        for (Variable* x : w->globals) used = used || (x->name == v->name && x->used);
      for (int s = 0; s < 2; ++s)
        if (exe->stage[s])
          for (Variable* x : exe->stage[s]->globals) used = used || (x->name == v->name && x->used);
      if (!used) {
        v->offset = 0;
        continue;
      }
      v->offset = uniform_size_;
      uniform_size_ += v->type.size();
      uniforms_[v->name] = {v->type, v->offset};
      add_uniform_leaves(v->name, v->type, v->offset, v->builtin, &exe->uniforms);
      if (v->builtin) exe->state_uniforms.emplace_back(v->name, v->offset);
      exe->uniform_init.resize(size_t(uniform_size_), 0.0f);
      if (!v->const_value.empty())
        std::copy(v->const_value.begin(), v->const_value.end(), exe->uniform_init.begin() + v->offset);
    }
  exe->uniform_init.resize(size_t(uniform_size_), 0.0f);
  exe->uniform_size = uniform_size_;
  exe->stage[int(stage)] = std::move(se);
  return true;
}

// How many of gl_TexCoord's elements a stage reads or writes: one past the
// largest constant index, all of them where a non-constant index or the
// whole array names it.
int texcoords_named(const StageExecutable& se) {
  const Variable* tc = nullptr;
  for (const Variable* g : se.globals)
    if (g->builtin && g->name == "gl_TexCoord") tc = g;
  if (!tc || !tc->used) return 0;
  int n = 0;
  for (const auto& u : se.units) {
    std::set<const Expr*> indexed;
    for (const auto& e : u->exprs) {
      if (e->op != ExprOp::kIndex || e->args.size() != 2 || e->args[0]->op != ExprOp::kVar) continue;
      if (e->args[0]->var->name != "gl_TexCoord") continue;
      indexed.insert(e->args[0]);
      const Expr* idx = e->args[1];
      n = std::max(n, idx->constant && !idx->value.empty() ? int(idx->value[0]) + 1 : kMaxTextureCoords);
    }
    for (const auto& e : u->exprs)
      if (e->op == ExprOp::kVar && e->var->name == "gl_TexCoord" && !indexed.count(e.get())) n = kMaxTextureCoords;
  }
  return std::min(n, kMaxTextureCoords);
}

bool Linker::match_varyings(Executable* exe) {
  StageExecutable* vs = exe->stage[0].get();
  StageExecutable* fs = exe->stage[1].get();
  if (!fs) return true;
  // the user varyings follow the coordinates the fragment stage reads
  int slot = 4 * texcoords_named(*fs);
  int user = 0;
  for (Variable* v : fs->globals) {
    if (v->builtin || v->qual != Qualifier::kVarying || !v->used) continue;
    VaryingSlot s{v->name, v->type.size(), -1, v->offset, slot, v->flat};
    if (vs) {
      for (Variable* w : vs->globals)
        if (w->name == v->name && w->qual == Qualifier::kVarying) {
          if (w->type != v->type)
            return error("varying `" + v->name + "' declared as type " + type_name(w->type) +
                         " in the vertex shader and " + type_name(v->type) + " in the fragment shader");
          if (w->flat != v->flat)
            return error("interpolation qualifier mismatch for varying " + v->name + " (flat in " +
                         (w->flat ? "the vertex" : "the fragment") + " shader only)");
          s.vs_offset = w->offset;
        }
      if (s.vs_offset < 0) return error("fragment shader varying " + v->name + " not written by vertex shader");
    }
    slot += s.size;
    user += s.size;
    exe->flat_varyings = exe->flat_varyings || s.flat;
    exe->varyings.push_back(s);
  }
  if (slot > kMaxVaryingFloats)
    return error("too many varying components (" + std::to_string(user) + " of user varyings and " +
                 std::to_string(slot - user) + " of gl_TexCoord, at most " + std::to_string(kMaxVaryingFloats) + ")");
  exe->varying_floats = slot;
  fs->varyings = exe->varyings;
  if (vs)
    for (const VaryingSlot& s : exe->varyings)
      if (s.vs_offset >= 0) vs->varyings.push_back(s);
  return true;
}

bool Linker::bind_attribs(const std::vector<AttribBinding>& bindings, Executable* exe) {
  StageExecutable* vs = exe->stage[0].get();
  if (!vs) return true;
  bool vertex_used = false;
  for (Variable* v : vs->globals)
    if (v->builtin && v->name == "gl_Vertex" && v->used) vertex_used = true;
  std::vector<bool> taken(kMaxVertexAttribs, false);
  if (vertex_used) taken[0] = true;
  std::vector<Variable*> attribs;
  for (Variable* v : vs->globals)
    if (!v->builtin && v->qual == Qualifier::kAttribute && v->used) attribs.push_back(v);
  std::vector<int> loc(attribs.size(), -1);
  for (size_t i = 0; i < attribs.size(); ++i)
    for (const AttribBinding& b : bindings)
      if (b.name == attribs[i]->name) loc[i] = b.location;
  for (size_t i = 0; i < attribs.size(); ++i) {
    int cols = attribs[i]->type.cols;
    if (loc[i] >= 0) {
      if (loc[i] + cols > kMaxVertexAttribs)
        return error("attribute `" + attribs[i]->name + "' bound beyond the attributes");
      for (int c = 0; c < cols; ++c) taken[size_t(loc[i] + c)] = true;
    }
  }
  for (size_t i = 0; i < attribs.size(); ++i) {
    if (loc[i] >= 0) continue;
    int cols = attribs[i]->type.cols;
    for (int l = 0; l + cols <= kMaxVertexAttribs && loc[i] < 0; ++l) {
      bool free = true;
      for (int c = 0; c < cols; ++c) free = free && !taken[size_t(l + c)];
      if (free) loc[i] = l;
    }
    if (loc[i] < 0) return error("too many vertex attributes");
    for (int c = 0; c < cols; ++c) taken[size_t(loc[i] + c)] = true;
  }
  for (size_t i = 0; i < attribs.size(); ++i)
    exe->attribs.push_back({attribs[i]->name, attribs[i]->type, attribs[i]->offset, loc[i]});
  return true;
}

}  // namespace

std::unique_ptr<Executable> link_glsl(const std::vector<std::shared_ptr<Unit>>& vertex,
                                      const std::vector<std::shared_ptr<Unit>>& fragment,
                                      const std::vector<AttribBinding>& bindings, std::string* log) {
  auto exe = std::make_unique<Executable>();
  Linker l(log);
  if (vertex.empty() && fragment.empty()) {
    *log += "error: no shaders attached to the program\n";
    return nullptr;
  }
  if (!vertex.empty() && !l.link_stage(ShaderStage::kVertex, vertex, exe.get())) return nullptr;
  if (!fragment.empty() && !l.link_stage(ShaderStage::kFragment, fragment, exe.get())) return nullptr;
  if (!l.match_varyings(exe.get())) return nullptr;
  if (!l.bind_attribs(bindings, exe.get())) return nullptr;
  int user = 0;
  for (const UniformInfo& u : exe->uniforms)
    if (!u.builtin) user += u.type.size() * u.array;
  if (user > kMaxUniformComponents) {
    *log += "error: too many uniform components\n";
    return nullptr;
  }
  return exe;
}

}  // namespace sgl::glsl
