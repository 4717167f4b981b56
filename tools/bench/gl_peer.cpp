// The OpenGL fixed-function peer (issue 10): the same scene drawn by Mesa's legacy GL through
// OSMesa (llvmpipe), following tests/texgen/texgen_osmesa_test.cpp's state setup (glTexGen,
// GL_NORMALIZE, the texture matrix, glTexEnv), with vertex buffer objects, one GL light per
// scene light for lit materials, and textures uploaded once. Generated maps (built by Obscura's
// compute passes) are stood in for by textures of the same size and format class: the frame cost
// of sampling does not depend on the texels. Timed: glClear + draws + glFinish, no readback.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <chrono>
#include <cstring>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "bench.h"
#include "scene/gltf_loader.h"

namespace obscura::bench {
namespace {

using Clock = std::chrono::steady_clock;
using scene::TexgenMode;

GLint glTexgenMode(TexgenMode m) {
    switch (m) {
    case TexgenMode::ObjectLinear: return GL_OBJECT_LINEAR;
    case TexgenMode::EyeLinear: return GL_EYE_LINEAR;
    case TexgenMode::SphereMap: return GL_SPHERE_MAP;
    case TexgenMode::ReflectionMap: return GL_REFLECTION_MAP;
    case TexgenMode::NormalMap: return GL_NORMAL_MAP;
    case TexgenMode::None: break;
    }
    return 0;
}
GLenum glTexEnvMode(scene::Combine c) {
    switch (c) {
    case scene::Combine::Modulate: return GL_MODULATE;
    case scene::Combine::Replace: return GL_REPLACE;
    case scene::Combine::Decal: return GL_DECAL;
    case scene::Combine::Add: return GL_ADD;
    }
    return GL_MODULATE;
}

GLuint upload2D(const scene::Image* img, uint32_t w, uint32_t h, bool mips) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, mips ? GL_TRUE : GL_FALSE);
    std::vector<uint8_t> grey;
    if (!img) grey.assign(size_t(w) * h * 4, 200);
    if (img && img->isHdr())
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, GLsizei(img->width), GLsizei(img->height), 0, GL_RGBA, GL_FLOAT, img->rgba32f.data());
    else
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, GLsizei(img ? img->width : w), GLsizei(img ? img->height : h), 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, img ? img->rgba8.data() : grey.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mips ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return tex;
}

GLuint uploadCube(const scene::Scene& s, const std::array<int, 6>* faces, uint32_t size) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    std::vector<uint8_t> grey(size_t(size) * size * 4, 200);
    for (int f = 0; f < 6; ++f) {
        const scene::Image* img = faces ? &s.images[size_t((*faces)[size_t(f)])] : nullptr;
        glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGBA8, GLsizei(img ? img->width : size),
                     GLsizei(img ? img->height : size), 0, GL_RGBA, GL_UNSIGNED_BYTE, img ? img->rgba8.data() : grey.data());
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    return tex;
}

struct GlScene {
    struct Draw {
        GLuint vbo = 0, ibo = 0;
        GLsizei count = 0;
        int material = -1;
        glm::dmat4 world{1};
    };
    std::vector<Draw> draws;
    std::map<int, std::pair<GLuint, GLenum>> textures; // material -> texture, target
};

void setupTextures(const scene::Scene& s, GlScene& g) {
    for (int mi = 0; mi < int(s.materials.size()); ++mi) {
        const auto& m = s.materials[size_t(mi)];
        if (!m.texgen) continue;
        const auto& src = m.texgen->source;
        const auto* env = s.environment ? &*s.environment : nullptr;
        if (src.kind == scene::TextureSourceKind::Texture2D) {
            const auto& t = s.textures[size_t(src.texture)];
            const bool mips = t.sampler < 0 || (s.samplers[size_t(t.sampler)].minFilter != 9729 && s.samplers[size_t(t.sampler)].minFilter != 9728);
            g.textures[mi] = {upload2D(&s.images[size_t(t.image)], 0, 0, mips), GL_TEXTURE_2D};
        } else if (src.kind == scene::TextureSourceKind::Cube) {
            g.textures[mi] = {uploadCube(s, &src.faces, 0), GL_TEXTURE_CUBE_MAP};
        } else if (src.generated == scene::GeneratedMap::CubeMap) {
            g.textures[mi] = {uploadCube(s, nullptr, uint32_t(env ? env->cubeMapSize : 256)), GL_TEXTURE_CUBE_MAP};
        } else {
            const uint32_t size = env ? uint32_t(src.generated == scene::GeneratedMap::SphereMap ? env->sphereMapSize
                                                 : src.generated == scene::GeneratedMap::PhongMap  ? env->phongMapSize
                                                                                                  : env->stripesSize)
                                      : 256;
            const bool stripes = src.generated == scene::GeneratedMap::Stripes;
            g.textures[mi] = {upload2D(nullptr, std::max(size, 1u), stripes ? 1 : std::max(size, 1u), true), GL_TEXTURE_2D};
        }
    }
    for (const auto& inst : s.instances)
        for (const auto& p : s.meshes[size_t(inst.mesh)].primitives) {
            GlScene::Draw d;
            glGenBuffers(1, &d.vbo);
            glBindBuffer(GL_ARRAY_BUFFER, d.vbo);
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(p.vertices.size() * sizeof(scene::Vertex)), p.vertices.data(), GL_STATIC_DRAW);
            glGenBuffers(1, &d.ibo);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.ibo);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(p.indices.size() * 4), p.indices.data(), GL_STATIC_DRAW);
            d.count = GLsizei(p.indices.size());
            d.material = p.material;
            d.world = glm::dmat4(inst.world);
            g.draws.push_back(d);
        }
}

void drawFrame(const scene::Scene& s, const GlScene& g, const ViewSetup& view, float aspect) {
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_CULL_FACE);
    glEnable(GL_NORMALIZE);
    glDisable(GL_DITHER);
    glMatrixMode(GL_PROJECTION);
    const scene::Camera cam = s.cameras.empty() ? scene::Camera{} : s.cameras[0];
    const glm::mat4 projection = glm::perspectiveRH_NO(cam.yfov, aspect, cam.znear, cam.zfar > 0 ? cam.zfar : 1000.0f);
    glLoadMatrixf(glm::value_ptr(projection));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(glm::value_ptr(view.view));
    for (size_t i = 0; i < s.lights.size() && i < 8; ++i) {
        const auto& l = s.lights[i];
        const GLenum light = GLenum(GL_LIGHT0 + i);
        const glm::vec4 pos = l.type == scene::Light::Type::Directional ? glm::vec4(-l.direction, 0) : glm::vec4(l.position, 1);
        const glm::vec4 color(l.color * std::min(l.intensity, 1.0f), 1);
        glLightfv(light, GL_POSITION, glm::value_ptr(pos));
        glLightfv(light, GL_DIFFUSE, glm::value_ptr(color));
        glLightfv(light, GL_SPECULAR, glm::value_ptr(color));
        glEnable(light);
    }
    if (s.lights.empty()) {
        glLoadIdentity();
        const GLfloat headlight[4] = {0, 0, 1, 0};
        glLightfv(GL_LIGHT0, GL_POSITION, headlight);
        glEnable(GL_LIGHT0);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    const GLenum enables[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
    for (const auto& d : g.draws) {
        const scene::Material& m = scene::materialOf(s, d.material);
        if (m.unlit) glDisable(GL_LIGHTING);
        else {
            glEnable(GL_LIGHTING);
            const glm::vec4 kd(glm::vec3(m.baseColorFactor) * (1.0f - m.metallic), 1), ks(0.04f, 0.04f, 0.04f, 1);
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, glm::value_ptr(kd));
            glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, glm::value_ptr(ks));
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32.0f);
        }
        if (m.doubleSided) glDisable(GL_CULL_FACE);
        else glEnable(GL_CULL_FACE);
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_CUBE_MAP);
        for (GLenum e : enables) glDisable(e);
        const auto tex = g.textures.find(d.material);
        glm::dmat4 modelView = view.view * d.world;
        if (m.texgen && tex != g.textures.end()) {
            const auto& tg = *m.texgen;
            glBindTexture(tex->second.second, tex->second.first);
            glEnable(tex->second.second);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(glTexEnvMode(tg.combine)));
            glMatrixMode(GL_MODELVIEW);
            if (tg.eyePlaneSpace == scene::EyePlaneSpace::World) glLoadMatrixd(glm::value_ptr(view.view));
            else glLoadIdentity();
            for (int c = 0; c < 4; ++c) {
                const auto& tc = tg.coords[size_t(c)];
                if (tc.mode == TexgenMode::None) continue;
                glTexGeni(coords[c], GL_TEXTURE_GEN_MODE, glTexgenMode(tc.mode));
                const GLdouble plane[4] = {tc.plane.x, tc.plane.y, tc.plane.z, tc.plane.w};
                if (tc.mode == TexgenMode::ObjectLinear) glTexGendv(coords[c], GL_OBJECT_PLANE, plane);
                if (tc.mode == TexgenMode::EyeLinear) glTexGendv(coords[c], GL_EYE_PLANE, plane);
                glEnable(enables[c]);
            }
            glm::dmat4 textureMatrix = tg.textureMatrix;
            if (tex->second.second == GL_TEXTURE_CUBE_MAP) textureMatrix = textureMatrix * glm::dmat4(glm::dmat3(glm::inverse(view.view)));
            glMatrixMode(GL_TEXTURE);
            glLoadMatrixd(glm::value_ptr(textureMatrix));
        }
        glMatrixMode(GL_MODELVIEW);
        glLoadMatrixd(glm::value_ptr(modelView));
        glColor4fv(glm::value_ptr(m.baseColorFactor));
        glBindBuffer(GL_ARRAY_BUFFER, d.vbo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.ibo);
        glVertexPointer(3, GL_FLOAT, sizeof(scene::Vertex), reinterpret_cast<void*>(offsetof(scene::Vertex, position)));
        glNormalPointer(GL_FLOAT, sizeof(scene::Vertex), reinterpret_cast<void*>(offsetof(scene::Vertex, normal)));
        glTexCoordPointer(2, GL_FLOAT, sizeof(scene::Vertex), reinterpret_cast<void*>(offsetof(scene::Vertex, uv0)));
        glDrawElements(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr);
    }
    glFinish();
}

struct Context {
    OSMesaContext ctx = nullptr;
    std::vector<uint8_t> buffer;
    Context(uint32_t w, uint32_t h) : buffer(size_t(w) * h * 4) {
        ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
        if (ctx && !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, GLsizei(w), GLsizei(h))) {
            OSMesaDestroyContext(ctx);
            ctx = nullptr;
        }
        if (ctx) glViewport(0, 0, GLsizei(w), GLsizei(h));
    }
    ~Context() {
        if (ctx) OSMesaDestroyContext(ctx);
    }
};

} // namespace

bool GlPeer::available() { return true; }

Spread GlPeer::frameTimes(const scene::Scene& s, const ViewSetup& view, uint32_t w, uint32_t h, int warmup, int runs,
                          std::string& note) {
    Context c(w, h);
    if (!c.ctx) {
        note = "OSMesa context creation failed";
        return {};
    }
    GlScene g;
    setupTextures(s, g);
    const float aspect = float(w) / float(h);
    for (int i = 0; i < warmup; ++i) drawFrame(s, g, view, aspect);
    std::vector<double> times;
    for (int i = 0; i < runs; ++i) {
        const auto t = Clock::now();
        drawFrame(s, g, view, aspect);
        times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t).count());
    }
    note = std::string("GL ") + reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    for (const auto& d : g.draws) {
        glDeleteBuffers(1, &d.vbo);
        glDeleteBuffers(1, &d.ibo);
    }
    for (const auto& [m, t] : g.textures) glDeleteTextures(1, &t.first);
    return spreadOf(times);
}

int runGlChild(const std::string& scenePath, uint32_t size) {
    const auto start = Clock::now();
    const scene::Scene s = scene::loadScene(scenePath, {});
    Context c(size, size);
    if (!c.ctx) return 3;
    GlScene g;
    setupTextures(s, g);
    const ViewSetup view = cameraView(s, -1, 1.0f);
    drawFrame(s, g, view, 1.0f);
    std::printf("{\"total_ms\": %.3f}\n", std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    return 0;
}

} // namespace obscura::bench
