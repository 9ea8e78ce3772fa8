// texgraph's headless renderer: OpenGL ES 3 on Mesa's surfaceless EGL platform.
//
// A thin, checked wrapper over the GL calls the Device interface needs. Everything
// that can be decided in TypeScript (shapes, cameras, tiling, uniform conversion,
// PNG encoding) is; this file only owns GL objects and validates every argument so
// that bad input becomes a JavaScript exception, never an abort.
#include <napi.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

constexpr GLuint kPosition = 0, kNormal = 1, kUv = 2, kTangent = 3;

struct Mesh {
  GLuint vao = 0;
  std::vector<GLuint> buffers;
  size_t vertices = 0, indices = 0;
};

// A framebuffer with one or more colour attachments (multiple render targets: a shader
// writes all of a texture set's values in one draw), each RGBA8 or RGBA32F.
struct Target {
  GLuint fbo = 0, depth = 0;
  std::vector<GLuint> colors;
  std::vector<bool> isFloat;
  GLsizei width = 0, height = 0;
};

std::string EglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error 0x" + std::to_string(e);
  }
}

bool HasToken(const char* list, const char* token) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(token);
  for (const char* p = list; (p = std::strstr(p, token)) != nullptr; p += n) {
    const bool startOk = p == list || p[-1] == ' ';
    const bool endOk = p[n] == '\0' || p[n] == ' ';
    if (startOk && endOk) return true;
  }
  return false;
}

class Context : public Napi::ObjectWrap<Context> {
 public:
  static Napi::Function Define(Napi::Env env) {
    return DefineClass(env, "Context",
                       {
                           InstanceMethod<&Context::Info>("info"),
                           InstanceMethod<&Context::CreateProgram>("createProgram"),
                           InstanceMethod<&Context::DeleteProgram>("deleteProgram"),
                           InstanceMethod<&Context::UniformLocation>("uniformLocation"),
                           InstanceMethod<&Context::UseProgram>("useProgram"),
                           InstanceMethod<&Context::Uniform>("uniform"),
                           InstanceMethod<&Context::CreateMesh>("createMesh"),
                           InstanceMethod<&Context::DeleteMesh>("deleteMesh"),
                           InstanceMethod<&Context::DrawMesh>("drawMesh"),
                           InstanceMethod<&Context::CreateTarget>("createTarget"),
                           InstanceMethod<&Context::DeleteTarget>("deleteTarget"),
                           InstanceMethod<&Context::BindTarget>("bindTarget"),
                           InstanceMethod<&Context::Viewport>("viewport"),
                           InstanceMethod<&Context::Clear>("clear"),
                           InstanceMethod<&Context::DepthTest>("depthTest"),
                           InstanceMethod<&Context::Finish>("finish"),
                           InstanceMethod<&Context::ReadPixels>("readPixels"),
                           InstanceMethod<&Context::Dispose>("dispose"),
                       });
  }

  explicit Context(const Napi::CallbackInfo& info) : Napi::ObjectWrap<Context>(info) {
    Napi::Env env = info.Env();
    std::string error = Open();
    if (!error.empty()) {
      Close();
      throw Napi::Error::New(env, error);
    }
  }

  ~Context() override { Close(); }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  bool colorBufferFloat_ = false;
  std::map<GLuint, Mesh> meshes_;
  std::map<GLuint, Target> targets_;
  std::map<GLuint, bool> programs_;

  // Returns an empty string on success, else what failed and how to fix it.
  std::string Open() {
    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!HasToken(clientExts, "EGL_MESA_platform_surfaceless")) {
      return "EGL: the surfaceless Mesa platform (EGL_MESA_platform_surfaceless) is not available; "
             "install Mesa's EGL (Debian: libegl-mesa0 libgl1-mesa-dri)";
    }
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (getPlatformDisplay == nullptr) return "EGL: eglGetPlatformDisplayEXT is missing";
    display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) return "EGL: no surfaceless display (" + EglErrorName(eglGetError()) + ")";
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) {
      display_ = EGL_NO_DISPLAY;
      return "EGL: eglInitialize failed (" + EglErrorName(eglGetError()) + "); is Mesa's DRI driver installed?";
    }
    const char* exts = eglQueryString(display_, EGL_EXTENSIONS);
    if (!HasToken(exts, "EGL_KHR_no_config_context") && !HasToken(exts, "EGL_MESA_configless_context")) {
      return "EGL: the display does not support contexts without a config (EGL_KHR_no_config_context)";
    }
    if (!HasToken(exts, "EGL_KHR_surfaceless_context")) {
      return "EGL: the display does not support surfaceless contexts (EGL_KHR_surfaceless_context)";
    }
    if (!eglBindAPI(EGL_OPENGL_ES_API)) return "EGL: OpenGL ES is not available (" + EglErrorName(eglGetError()) + ")";
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (context_ == EGL_NO_CONTEXT) return "EGL: cannot create an OpenGL ES 3 context (" + EglErrorName(eglGetError()) + ")";
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      return "EGL: eglMakeCurrent failed (" + EglErrorName(eglGetError()) + ")";
    }
    const char* glExts = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    colorBufferFloat_ = HasToken(glExts, "GL_EXT_color_buffer_float");
    return "";
  }

  void Close() {
    if (display_ == EGL_NO_DISPLAY) return;
    if (context_ != EGL_NO_CONTEXT) {
      if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
        for (auto& [id, mesh] : meshes_) FreeMesh(mesh);
        for (auto& [id, target] : targets_) FreeTarget(target);
        for (auto& [id, unused] : programs_) glDeleteProgram(id);
      }
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display_, context_);
      context_ = EGL_NO_CONTEXT;
    }
    meshes_.clear();
    targets_.clear();
    programs_.clear();
    // The display is shared by every context of the process: terminating it would
    // invalidate other live contexts, so it is left initialised.
    display_ = EGL_NO_DISPLAY;
  }

  static void FreeMesh(Mesh& mesh) {
    glDeleteVertexArrays(1, &mesh.vao);
    glDeleteBuffers(static_cast<GLsizei>(mesh.buffers.size()), mesh.buffers.data());
  }

  static void FreeTarget(Target& t) {
    glDeleteFramebuffers(1, &t.fbo);
    if (!t.colors.empty()) glDeleteRenderbuffers(static_cast<GLsizei>(t.colors.size()), t.colors.data());
    if (t.depth != 0) glDeleteRenderbuffers(1, &t.depth);
  }

  // Makes this context current (several may exist in one process) or throws.
  void Current(Napi::Env env) {
    if (context_ == EGL_NO_CONTEXT) throw Napi::Error::New(env, "texgraph: the GL context was disposed");
    if (eglGetCurrentContext() != context_ && !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw Napi::Error::New(env, "EGL: eglMakeCurrent failed (" + EglErrorName(eglGetError()) + ")");
    }
  }

  static void CheckGl(Napi::Env env, const char* what) {
    GLenum e = glGetError();
    if (e == GL_NO_ERROR) return;
    while (glGetError() != GL_NO_ERROR) {
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04x", e);
    throw Napi::Error::New(env, std::string("GL error ") + hex + " in " + what);
  }

  static double Number(const Napi::CallbackInfo& info, size_t i, const char* name) {
    if (i >= info.Length() || !info[i].IsNumber()) {
      throw Napi::TypeError::New(info.Env(), std::string("texgraph: argument '") + name + "' must be a number");
    }
    return info[i].As<Napi::Number>().DoubleValue();
  }

  static GLint Int(const Napi::CallbackInfo& info, size_t i, const char* name, double lo, double hi) {
    double v = Number(info, i, name);
    if (!(v >= lo && v <= hi) || v != static_cast<double>(static_cast<long long>(v))) {
      throw Napi::RangeError::New(info.Env(), std::string("texgraph: argument '") + name + "' must be an integer in [" +
                                                  std::to_string(static_cast<long long>(lo)) + ", " +
                                                  std::to_string(static_cast<long long>(hi)) + "]");
    }
    return static_cast<GLint>(v);
  }

  static std::string String(const Napi::CallbackInfo& info, size_t i, const char* name) {
    if (i >= info.Length() || !info[i].IsString()) {
      throw Napi::TypeError::New(info.Env(), std::string("texgraph: argument '") + name + "' must be a string");
    }
    return info[i].As<Napi::String>().Utf8Value();
  }

  template <typename T>
  static Napi::TypedArrayOf<T> Array(const Napi::CallbackInfo& info, size_t i, const char* name, napi_typedarray_type type) {
    if (i >= info.Length() || !info[i].IsTypedArray() || info[i].As<Napi::TypedArray>().TypedArrayType() != type) {
      throw Napi::TypeError::New(info.Env(), std::string("texgraph: argument '") + name + "' has the wrong array type");
    }
    return info[i].As<Napi::TypedArrayOf<T>>();
  }

  Napi::Value Info(const Napi::CallbackInfo& info) {
    Napi::Env env = info.Env();
    Current(env);
    auto str = [](GLenum name) {
      const char* s = reinterpret_cast<const char*>(glGetString(name));
      return std::string(s != nullptr ? s : "");
    };
    GLint maxTexture = 0, maxRenderbuffer = 0, maxViewport[2] = {0, 0};
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
    Napi::Object o = Napi::Object::New(env);
    o.Set("vendor", str(GL_VENDOR));
    o.Set("renderer", str(GL_RENDERER));
    o.Set("version", str(GL_VERSION));
    o.Set("glslVersion", str(GL_SHADING_LANGUAGE_VERSION));
    o.Set("extensions", str(GL_EXTENSIONS));
    o.Set("eglVersion", std::string(eglQueryString(display_, EGL_VERSION)));
    o.Set("maxTextureSize", maxTexture);
    o.Set("maxRenderbufferSize", maxRenderbuffer);
    o.Set("maxViewportWidth", maxViewport[0]);
    o.Set("maxViewportHeight", maxViewport[1]);
    o.Set("colorBufferFloat", colorBufferFloat_);
    return o;
  }

  // Returns the shader or 0, filling `log` with the driver's info log on failure.
  static GLuint Compile(GLenum stage, const std::string& source, std::string& log) {
    GLuint shader = glCreateShader(stage);
    const char* src = source.c_str();
    const GLint len = static_cast<GLint>(source.size());
    glShaderSource(shader, 1, &src, &len);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return shader;
    GLint n = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &n);
    log.assign(n > 0 ? n : 0, '\0');
    if (n > 0) glGetShaderInfoLog(shader, n, nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    glDeleteShader(shader);
    return 0;
  }

  static Napi::Value Failure(Napi::Env env, const char* stage, const std::string& log) {
    Napi::Object o = Napi::Object::New(env);
    o.Set("stage", stage);
    o.Set("log", log);
    return o;
  }

  // createProgram(vs, fs): the program id, or { stage, log } when a stage fails.
  Napi::Value CreateProgram(const Napi::CallbackInfo& info) {
    Napi::Env env = info.Env();
    std::string vs = String(info, 0, "vertexSource");
    std::string fs = String(info, 1, "fragmentSource");
    Current(env);
    std::string log;
    GLuint v = Compile(GL_VERTEX_SHADER, vs, log);
    if (v == 0) return Failure(env, "vertex", log);
    GLuint f = Compile(GL_FRAGMENT_SHADER, fs, log);
    if (f == 0) {
      glDeleteShader(v);
      return Failure(env, "fragment", log);
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    // Fixed attribute slots, so one mesh layout serves every program.
    glBindAttribLocation(p, kPosition, "a_position");
    glBindAttribLocation(p, kNormal, "a_normal");
    glBindAttribLocation(p, kUv, "a_uv");
    glBindAttribLocation(p, kTangent, "a_tangent");
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = GL_FALSE;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
      GLint n = 0;
      glGetProgramiv(p, GL_INFO_LOG_LENGTH, &n);
      log.assign(n > 0 ? n : 0, '\0');
      if (n > 0) glGetProgramInfoLog(p, n, nullptr, log.data());
      log.resize(std::strlen(log.c_str()));
      glDeleteProgram(p);
      return Failure(env, "link", log);
    }
    CheckGl(env, "createProgram");
    programs_[p] = true;
    return Napi::Number::New(env, p);
  }

  GLuint ProgramArg(const Napi::CallbackInfo& info, size_t i) {
    GLuint id = static_cast<GLuint>(Int(info, i, "program", 0, 4294967295.0));
    if (id != 0 && programs_.count(id) == 0) throw Napi::Error::New(info.Env(), "texgraph: unknown or deleted program");
    return id;
  }

  Napi::Value DeleteProgram(const Napi::CallbackInfo& info) {
    Current(info.Env());
    GLuint id = ProgramArg(info, 0);
    if (id != 0) {
      glDeleteProgram(id);
      programs_.erase(id);
    }
    return info.Env().Undefined();
  }

  Napi::Value UniformLocation(const Napi::CallbackInfo& info) {
    Current(info.Env());
    GLuint id = ProgramArg(info, 0);
    std::string name = String(info, 1, "name");
    return Napi::Number::New(info.Env(), id == 0 ? -1 : glGetUniformLocation(id, name.c_str()));
  }

  Napi::Value UseProgram(const Napi::CallbackInfo& info) {
    Current(info.Env());
    glUseProgram(ProgramArg(info, 0));
    CheckGl(info.Env(), "useProgram");
    return info.Env().Undefined();
  }

  // uniform(location, kind, values, count) on the program in use. Kinds: 0..3 float
  // vectors of 1..4 components, 4 int, 5 mat3, 6 mat4. `count` array elements.
  Napi::Value Uniform(const Napi::CallbackInfo& info) {
    Napi::Env env = info.Env();
    Current(env);
    GLint loc = Int(info, 0, "location", -1, 2147483647.0);
    GLint kind = Int(info, 1, "kind", 0, 6);
    GLint count = Int(info, 3, "count", 1, 65536);
    static const int kWidth[] = {1, 2, 3, 4, 1, 9, 16};
    const size_t need = static_cast<size_t>(kWidth[kind]) * count;
    if (kind == 4) {
      auto a = Array<int32_t>(info, 2, "values", napi_int32_array);
      if (a.ElementLength() < need) throw Napi::RangeError::New(env, "texgraph: uniform value array is too short");
      if (loc >= 0) glUniform1iv(loc, count, a.Data());
    } else {
      auto a = Array<float>(info, 2, "values", napi_float32_array);
      if (a.ElementLength() < need) throw Napi::RangeError::New(env, "texgraph: uniform value array is too short");
      if (loc >= 0) {
        switch (kind) {
          case 0: glUniform1fv(loc, count, a.Data()); break;
          case 1: glUniform2fv(loc, count, a.Data()); break;
          case 2: glUniform3fv(loc, count, a.Data()); break;
          case 3: glUniform4fv(loc, count, a.Data()); break;
          case 5: glUniformMatrix3fv(loc, count, GL_FALSE, a.Data()); break;
          default: glUniformMatrix4fv(loc, count, GL_FALSE, a.Data()); break;
        }
      }
    }
    CheckGl(env, "uniform (does the value's type match the GLSL declaration?)");
    return env.Undefined();
  }

  // createMesh(positions, normals, uvs, indices | null, tangents | null): a vertex array id.
  // Without tangents a_tangent reads the generic attribute, (0, 0, 0, 1) unless set.
  Napi::Value CreateMesh(const Napi::CallbackInfo& info) {
    Napi::Env env = info.Env();
    auto pos = Array<float>(info, 0, "positions", napi_float32_array);
    auto nrm = Array<float>(info, 1, "normals", napi_float32_array);
    auto uv = Array<float>(info, 2, "uvs", napi_float32_array);
    const size_t n = pos.ElementLength() / 3;
    if (pos.ElementLength() % 3 != 0 || nrm.ElementLength() != n * 3 || uv.ElementLength() != n * 2) {
      throw Napi::RangeError::New(env, "texgraph: mesh arrays disagree (need 3 position, 3 normal and 2 uv floats per vertex)");
    }
    bool indexed = info.Length() > 3 && !info[3].IsNull() && !info[3].IsUndefined();
    Napi::TypedArrayOf<uint32_t> idx;
    if (indexed) {
      idx = Array<uint32_t>(info, 3, "indices", napi_uint32_array);
      for (size_t i = 0; i < idx.ElementLength(); i++) {
        if (idx[i] >= n) throw Napi::RangeError::New(env, "texgraph: mesh index out of range");
      }
    }
    bool tangents = info.Length() > 4 && !info[4].IsNull() && !info[4].IsUndefined();
    Napi::TypedArrayOf<float> tan;
    if (tangents) {
      tan = Array<float>(info, 4, "tangents", napi_float32_array);
      if (tan.ElementLength() != n * 4) throw Napi::RangeError::New(env, "texgraph: mesh arrays disagree (need 4 tangent floats per vertex)");
    }
    Current(env);
    Mesh mesh;
    mesh.vertices = n;
    mesh.indices = indexed ? idx.ElementLength() : 0;
    glGenVertexArrays(1, &mesh.vao);
    glBindVertexArray(mesh.vao);
    auto attrib = [&](GLuint slot, const float* data, size_t floats, GLint size) {
      GLuint b = 0;
      glGenBuffers(1, &b);
      mesh.buffers.push_back(b);
      glBindBuffer(GL_ARRAY_BUFFER, b);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(floats * sizeof(float)), data, GL_STATIC_DRAW);
      glEnableVertexAttribArray(slot);
      glVertexAttribPointer(slot, size, GL_FLOAT, GL_FALSE, 0, nullptr);
    };
    attrib(kPosition, pos.Data(), pos.ElementLength(), 3);
    attrib(kNormal, nrm.Data(), nrm.ElementLength(), 3);
    attrib(kUv, uv.Data(), uv.ElementLength(), 2);
    if (tangents) attrib(kTangent, tan.Data(), tan.ElementLength(), 4);
    if (indexed) {
      GLuint b = 0;
      glGenBuffers(1, &b);
      mesh.buffers.push_back(b);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.ElementLength() * 4), idx.Data(), GL_STATIC_DRAW);
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
      FreeMesh(mesh);
      throw Napi::Error::New(env, "texgraph: cannot create the mesh (out of memory?)");
    }
    meshes_[mesh.vao] = mesh;
    return Napi::Number::New(env, mesh.vao);
  }

  Napi::Value DeleteMesh(const Napi::CallbackInfo& info) {
    Current(info.Env());
    GLuint id = static_cast<GLuint>(Int(info, 0, "mesh", 0, 4294967295.0));
    auto it = meshes_.find(id);
    if (it != meshes_.end()) {
      FreeMesh(it->second);
      meshes_.erase(it);
    }
    return info.Env().Undefined();
  }

  // drawMesh(mesh, mode, count, indexed): mode 0 triangles, 1 points. The caller
  // knows the counts; GL itself bounds-checks nothing, so they are checked here.
  Napi::Value DrawMesh(const Napi::CallbackInfo& info) {
    Napi::Env env = info.Env();
    Current(env);
    GLuint id = static_cast<GLuint>(Int(info, 0, "mesh", 0, 4294967295.0));
    GLint mode = Int(info, 1, "mode", 0, 1);
    GLint count = Int(info, 2, "count", 0, 2147483647.0);
    bool indexed = info.Length() > 3 && info[3].ToBoolean().Value();
    auto it = meshes_.find(id);
    if (it == meshes_.end()) throw Napi::Error::New(env, "texgraph: unknown or deleted mesh");
    const Mesh& mesh = it->second;
    if (static_cast<size_t>(count) > (indexed ? mesh.indices : mesh.vertices)) {
      throw Napi::RangeError::New(env, indexed ? "texgraph: index count exceeds the mesh's indices"
                                               : "texgraph: vertex count exceeds the mesh's vertices");
    }
    glBindVertexArray(id);
    if (indexed) {
      glDrawElements(mode == 0 ? GL_TRIANGLES : GL_POINTS, count, GL_UNSIGNED_INT, nullptr);
    } else {
      glDrawArrays(mode == 0 ? GL_TRIANGLES : GL_POINTS, 0, count);
    }
    glBindVertexArray(0);
    CheckGl(env, "draw");
    return env.Undefined();
  }

  // createTarget(width, height, formats, depth): formats a number or an array of them, one
  // per colour attachment (0 RGBA8, 1 RGBA32F); attachment i is fragment output location i.
  Napi::Value CreateTarget(const Napi::CallbackInfo& info) {
    Napi::Env env = info.Env();
    Current(env);
    GLint maxSize = 0, maxBuffers = 0, maxAttachments = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_DRAW_BUFFERS, &maxBuffers);
    glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &maxAttachments);
    GLint w = Int(info, 0, "width", 1, 2147483647.0);
    GLint h = Int(info, 1, "height", 1, 2147483647.0);
    std::vector<bool> formats;
    if (info.Length() > 2 && info[2].IsArray()) {
      Napi::Array list = info[2].As<Napi::Array>();
      for (uint32_t i = 0; i < list.Length(); i++) {
        Napi::Value v = list.Get(i);
        if (!v.IsNumber() || (v.As<Napi::Number>().Int32Value() != 0 && v.As<Napi::Number>().Int32Value() != 1))
          throw Napi::TypeError::New(env, "texgraph: createTarget formats must be 0 (RGBA8) or 1 (RGBA32F)");
        formats.push_back(v.As<Napi::Number>().Int32Value() == 1);
      }
    } else {
      formats.push_back(Int(info, 2, "format", 0, 1) == 1);
    }
    const GLint count = static_cast<GLint>(formats.size());
    if (count < 1 || count > std::min(maxBuffers, maxAttachments)) {
      throw Napi::RangeError::New(env, "texgraph: a target needs 1 to " + std::to_string(std::min(maxBuffers, maxAttachments)) +
                                           " colour attachments (GL_MAX_DRAW_BUFFERS), got " + std::to_string(count));
    }
    bool depth = info.Length() > 3 && info[3].ToBoolean().Value();
    if (w > maxSize || h > maxSize) {
      throw Napi::RangeError::New(env, "texgraph: target " + std::to_string(w) + "x" + std::to_string(h) +
                                           " exceeds GL_MAX_RENDERBUFFER_SIZE " + std::to_string(maxSize) +
                                           "; render in tiles");
    }
    for (bool f : formats)
      if (f && !colorBufferFloat_)
        throw Napi::Error::New(env, "texgraph: RGBA32F targets need GL_EXT_color_buffer_float, which this driver lacks");
    Target t;
    t.width = w;
    t.height = h;
    t.isFloat = formats;
    t.colors.resize(count);
    glGenFramebuffers(1, &t.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glGenRenderbuffers(count, t.colors.data());
    std::vector<GLenum> buffers;
    for (GLint i = 0; i < count; i++) {
      glBindRenderbuffer(GL_RENDERBUFFER, t.colors[i]);
      glRenderbufferStorage(GL_RENDERBUFFER, formats[i] ? GL_RGBA32F : GL_RGBA8, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_RENDERBUFFER, t.colors[i]);
      buffers.push_back(GL_COLOR_ATTACHMENT0 + i);
    }
    glDrawBuffers(count, buffers.data());
    if (depth) {
      glGenRenderbuffers(1, &t.depth);
      glBindRenderbuffer(GL_RENDERBUFFER, t.depth);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
    }
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    GLenum e = glGetError();
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE || e != GL_NO_ERROR) {
      FreeTarget(t);
      while (glGetError() != GL_NO_ERROR) {
      }
      throw Napi::Error::New(env, "texgraph: cannot create a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer of " +
                                      std::to_string(count) + " attachment(s) (out of memory?)");
    }
    targets_[t.fbo] = t;
    return Napi::Number::New(env, t.fbo);
  }

  Napi::Value DeleteTarget(const Napi::CallbackInfo& info) {
    Current(info.Env());
    GLuint id = static_cast<GLuint>(Int(info, 0, "target", 0, 4294967295.0));
    auto it = targets_.find(id);
    if (it != targets_.end()) {
      FreeTarget(it->second);
      targets_.erase(it);
    }
    return info.Env().Undefined();
  }

  const Target& TargetArg(const Napi::CallbackInfo& info, size_t i) {
    GLuint id = static_cast<GLuint>(Int(info, i, "target", 1, 4294967295.0));
    auto it = targets_.find(id);
    if (it == targets_.end()) throw Napi::Error::New(info.Env(), "texgraph: unknown or deleted target");
    return it->second;
  }

  Napi::Value BindTarget(const Napi::CallbackInfo& info) {
    Current(info.Env());
    glBindFramebuffer(GL_FRAMEBUFFER, TargetArg(info, 0).fbo);
    return info.Env().Undefined();
  }

  Napi::Value Viewport(const Napi::CallbackInfo& info) {
    Current(info.Env());
    glViewport(Int(info, 0, "x", -1e9, 1e9), Int(info, 1, "y", -1e9, 1e9), Int(info, 2, "width", 0, 1e9),
               Int(info, 3, "height", 0, 1e9));
    CheckGl(info.Env(), "viewport");
    return info.Env().Undefined();
  }

  Napi::Value Clear(const Napi::CallbackInfo& info) {
    Current(info.Env());
    glClearColor(static_cast<GLfloat>(Number(info, 0, "r")), static_cast<GLfloat>(Number(info, 1, "g")),
                 static_cast<GLfloat>(Number(info, 2, "b")), static_cast<GLfloat>(Number(info, 3, "a")));
    glClearDepthf(1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    return info.Env().Undefined();
  }

  Napi::Value DepthTest(const Napi::CallbackInfo& info) {
    Current(info.Env());
    if (info.Length() > 0 && info[0].ToBoolean().Value()) {
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
    } else {
      glDisable(GL_DEPTH_TEST);
    }
    return info.Env().Undefined();
  }

  Napi::Value Finish(const Napi::CallbackInfo& info) {
    Current(info.Env());
    glFinish();
    return info.Env().Undefined();
  }

  // readPixels(target, x, y, w, h, dest, rowLength, attachment): copies the rectangle of colour
  // attachment `attachment` (0 when absent) into `dest` (Uint8Array for RGBA8, Float32Array for
  // RGBA32F), `rowLength` pixels per row, so tiles can land side by side in one strip. Rows
  // come bottom-to-top, as GL gives them.
  Napi::Value ReadPixels(const Napi::CallbackInfo& info) {
    Napi::Env env = info.Env();
    Current(env);
    const Target& t = TargetArg(info, 0);
    GLint x = Int(info, 1, "x", 0, t.width - 1), y = Int(info, 2, "y", 0, t.height - 1);
    GLint w = Int(info, 3, "width", 1, t.width - x), h = Int(info, 4, "height", 1, t.height - y);
    GLint rowLength = Int(info, 6, "rowLength", w, 1 << 30);
    const GLint last = static_cast<GLint>(t.colors.size()) - 1;
    const GLint attachment = info.Length() > 7 && !info[7].IsUndefined() ? Int(info, 7, "attachment", 0, last) : 0;
    const bool isFloat = t.isFloat[attachment];
    const size_t need = (static_cast<size_t>(h - 1) * rowLength + w) * 4;
    void* data = nullptr;
    if (isFloat) {
      auto a = Array<float>(info, 5, "dest", napi_float32_array);
      if (a.ElementLength() < need) throw Napi::RangeError::New(env, "texgraph: readPixels destination is too small");
      data = a.Data();
    } else {
      auto a = Array<uint8_t>(info, 5, "dest", napi_uint8_array);
      if (a.ElementLength() < need) throw Napi::RangeError::New(env, "texgraph: readPixels destination is too small");
      data = a.Data();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0 + attachment);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, rowLength == w ? 0 : rowLength);
    glReadPixels(x, y, w, h, GL_RGBA, isFloat ? GL_FLOAT : GL_UNSIGNED_BYTE, data);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    CheckGl(env, "readPixels");
    return env.Undefined();
  }

  Napi::Value Dispose(const Napi::CallbackInfo& info) {
    Close();
    return info.Env().Undefined();
  }
};

Napi::Object Init(Napi::Env env, Napi::Object exports) {
  exports.Set("Context", Context::Define(env));
  return exports;
}

}  // namespace

NODE_API_MODULE(texgraph, Init)
