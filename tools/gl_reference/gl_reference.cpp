#include "gl_reference.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstddef>
#include <cstdio>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "fixed_function_state.h"
#include "gl_textures.h"
#include "osmesa_context.h"
#include "map_reference.h"
#include "render/maps/map_kind.h"
#include "texture_shading.h"

namespace obscura::gl_reference {
namespace {

// KHR_texture_transform's 3x3 on (u, v, 1) as GL's texture matrix on (s, t, r, q).
glm::mat4 textureMatrixOf(const glm::mat3& uv) {
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(uv[0][0], uv[0][1], 0, 0);
    m[1] = glm::vec4(uv[1][0], uv[1][1], 0, 0);
    m[3] = glm::vec4(uv[2][0], uv[2][1], 0, 1);
    return m;
}

} // namespace

glm::dmat4 glProjection(const ViewSetup& view) {
    return glm::inverse(glm::dmat4(glToVulkanClip())) * glm::dmat4(view.projection);
}

struct FixedFunctionGl::Impl {
    const scene::Scene& scene;
    Options options;
    OsMesaContext context;
    struct MaterialTextures {
        GlTexture base, table, texgen; // texture units in this order, those present
    };
    static constexpr int kUnits = 3;
    std::vector<MaterialTextures> textures; // per material, index + 1 (0: the default material)
    struct Draw {
        const scene::Primitive* primitive = nullptr;
        glm::dmat4 world{1};
        unsigned vertexBuffer = 0, colorBuffer = 0, indexBuffer = 0;
        GLsizei count = 0;
    };
    std::vector<Draw> draws;

    Impl(const scene::Scene& s, const Options& o) : scene(s), options(o), context(o.width, o.height, o.color == ColorMode::Srgb) {
        uploadTextures();
        uploadGeometry();
    }

    ~Impl() {
        context.makeCurrent();
        for (const auto& d : draws) {
            glDeleteBuffers(1, &d.vertexBuffer);
            glDeleteBuffers(1, &d.colorBuffer);
            glDeleteBuffers(1, &d.indexBuffer);
        }
        for (const auto& t : textures) {
            if (t.base.name) glDeleteTextures(1, &t.base.name);
            if (t.texgen.name) glDeleteTextures(1, &t.texgen.name);
        }
    }

    bool srgb() const { return options.color == ColorMode::Srgb; }

    GlTexture texgenTexture(const scene::TextureSource& src) {
        switch (src.kind) {
        case scene::TextureSourceKind::Texture2D: {
            const scene::Texture& t = scene.textures[size_t(src.texture)];
            return make2D(scene.images[size_t(t.image)], t.sampler >= 0 ? scene.samplers[size_t(t.sampler)] : scene::Sampler{},
                          srgb());
        }
        case scene::TextureSourceKind::Cube: {
            std::array<const scene::Image*, 6> faces{};
            for (size_t f = 0; f < 6; ++f) faces[f] = &scene.images[size_t(src.faces[f])];
            return makeCube(faces, src.cubeSampler >= 0 ? scene.samplers[size_t(src.cubeSampler)] : defaultCubeSampler(), srgb());
        }
        case scene::TextureSourceKind::RayTraced: return rayTracedStandIn();
        case scene::TextureSourceKind::Generated: break;
        }
        const bool cube = mapKindOf(src.generated).shape == MapKind::Shape::Cube;
        const auto given = options.generatedMaps.find(src.generated);
        if (given != options.generatedMaps.end()) {
            const MapImages& m = given->second;
            if (m.images.size() != (cube ? 6u : 1u))
                throw std::invalid_argument(std::string("gl_reference: the image of generated map \"") +
                                            scene::toString(src.generated) + "\" needs " + (cube ? "6 faces" : "1 image"));
            if (!cube) return make2D(m.images[0], m.sampler, srgb());
            std::array<const scene::Image*, 6> faces{};
            for (size_t f = 0; f < 6; ++f) faces[f] = &m.images[f];
            return makeCube(faces, m.sampler, srgb());
        }
        if (options.missingMap == MissingMap::Refuse)
            throw std::invalid_argument(std::string("gl_reference: ") + scene.source.string() + " samples the generated map \"" +
                                        scene::toString(src.generated) +
                                        "\", which GL does not have (give its image in Options::generatedMaps)");
        // As Obscura samples its generated maps: in the kind's shape, size, format and sampler
        // (reference::MapReference), with no texels computed.
        const reference::MapTexels t = reference::mapTexelsOf(scene, src.generated);
        const scene::Sampler sampler = reference::mapReferenceOf(src.generated).glSampler;
        const auto size = uint32_t(t.size);
        if (cube) return makeStandInCube(size, sampler, t.format);
        const bool row = mapKindOf(src.generated).shape == MapKind::Shape::Row;
        return makeStandIn2D(size, row ? 1 : size, sampler, t.format);
    }

    // GL cannot trace a reflection per pixel: for timing, a 256 x 256 texture in its place.
    GlTexture rayTracedStandIn() {
        if (options.missingMap == MissingMap::Refuse)
            throw std::invalid_argument(std::string("gl_reference: ") + scene.source.string() +
                                        " traces its reflections per pixel (\"rayTraced\"), which GL cannot");
        const scene::MapFormat format = scene.environment ? scene.environment->format : scene::MapFormat::RGBA16F;
        return makeStandIn2D(256, 256, reference::MapReference{}.glSampler, format);
    }

    void uploadTextures() {
        textures.resize(scene.materials.size() + 1);
        for (size_t i = 0; i < scene.materials.size(); ++i) {
            const scene::Material& m = scene.materials[i];
            if (m.baseColorTexture) {
                const scene::Texture& t = scene.textures[size_t(m.baseColorTexture.texture)];
                textures[i + 1].base = make2D(scene.images[size_t(t.image)],
                                              t.sampler >= 0 ? scene.samplers[size_t(t.sampler)] : scene::Sampler{}, srgb());
            }
            if (m.textureShading) {
                if (m.textureShading->evaluate == scene::Evaluate::Fragment && options.missingMap == MissingMap::Refuse)
                    throw std::invalid_argument("gl_reference: " + scene.source.string() + ": materials[" + std::to_string(i) +
                                                "] evaluates texture shading per pixel, which GL's fixed function cannot");
                textures[i + 1].table =
                    make2D(shadingTableImage(*m.textureShading), scene::Sampler{9729, 9729, 33071, 33071}, false);
            }
            if (m.texgen) textures[i + 1].texgen = texgenTexture(m.texgen->source);
        }
    }

    void uploadGeometry() {
        for (const auto& inst : scene.instances)
            for (const auto& p : scene.meshes[size_t(inst.mesh)].primitives) {
                Draw d;
                d.primitive = &p;
                d.world = glm::dmat4(inst.world);
                d.count = GLsizei(p.indices.size());
                const scene::Material& m = scene::materialOf(scene, p.material);
                glGenBuffers(1, &d.vertexBuffer);
                glBindBuffer(GL_ARRAY_BUFFER, d.vertexBuffer);
                glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(p.vertices.size() * sizeof(scene::Vertex)), p.vertices.data(),
                             GL_STATIC_DRAW);
                // Unlit: GL's colour is baseColorFactor x vertex colour, per vertex.
                std::vector<glm::vec4> colors;
                for (const auto& v : p.vertices) colors.push_back(m.baseColorFactor * v.color);
                glGenBuffers(1, &d.colorBuffer);
                glBindBuffer(GL_ARRAY_BUFFER, d.colorBuffer);
                glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(colors.size() * sizeof(glm::vec4)), colors.data(), GL_STATIC_DRAW);
                glGenBuffers(1, &d.indexBuffer);
                glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.indexBuffer);
                glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(p.indices.size() * sizeof(uint32_t)), p.indices.data(),
                             GL_STATIC_DRAW);
                draws.push_back(d);
            }
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    }

    // Texture unit `unit` with texture `t` (or off), its texture matrix and environment.
    static void bindUnit(int unit, const GlTexture& t, const glm::dmat4& textureMatrix, GLint env) {
        glActiveTexture(GLenum(GL_TEXTURE0 + unit));
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_CUBE_MAP);
        disableTexgen();
        glMatrixMode(GL_TEXTURE);
        glLoadMatrixd(glm::value_ptr(textureMatrix));
        if (!t.name) return;
        glBindTexture(t.target, t.name);
        glEnable(t.target);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env);
    }

    // Binds the material's textures to units 0, 1, ...; returns the texture-shading table's unit (-1: none).
    int setTexturing(const scene::Material& m, const MaterialTextures& tex) {
        const glm::dmat4 identity(1.0);
        const glm::dmat4& view = options.view.view;
        int unit = 0, tableUnit = -1;
        if (tex.base.name) bindUnit(unit++, tex.base, glm::dmat4(textureMatrixOf(m.baseColorTexture.uvTransform)), GL_MODULATE);
        if (tex.table.name) {
            tableUnit = unit;
            bindUnit(unit++, tex.table, identity, GLint(glTexEnvMode(m.textureShading->combine)));
        }
        if (tex.texgen.name) {
            const scene::TexgenExtension& tg = *m.texgen;
            // The texture matrix; for cube lookups in "world" space (OBSCURA_texgen.cubeSpace) with the
            // inverse view rotation appended, as a GL program sets it by hand; "eye" is GL's own.
            glm::dmat4 textureMatrix = tg.textureMatrix;
            if (tex.texgen.target == GL_TEXTURE_CUBE_MAP && tg.cubeSpace == scene::CubeSpace::World)
                textureMatrix = textureMatrix * glm::dmat4(glm::dmat3(glm::inverse(view)));
            bindUnit(unit, tex.texgen, textureMatrix, GLint(glTexEnvMode(tg.combine)));
            const bool world = (tg.eyePlaneSpace == scene::EyePlaneSpace::World) != options.eyePlanesUnderOtherModelview;
            setTexgen(tg, world ? view : identity);
            ++unit;
        }
        for (; unit < kUnits; ++unit) bindUnit(unit, {}, identity, GL_MODULATE);
        return tableUnit;
    }

    void setVertexArrays(const Draw& d) {
        glBindBuffer(GL_ARRAY_BUFFER, d.vertexBuffer);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glVertexPointer(3, GL_FLOAT, sizeof(scene::Vertex), reinterpret_cast<void*>(offsetof(scene::Vertex, position)));
        glNormalPointer(GL_FLOAT, sizeof(scene::Vertex), reinterpret_cast<void*>(offsetof(scene::Vertex, normal)));
        for (int unit = 0; unit < kUnits; ++unit) { // TEXCOORD_0 on every unit (texgen replaces what it generates)
            glClientActiveTexture(GLenum(GL_TEXTURE0 + unit));
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(2, GL_FLOAT, sizeof(scene::Vertex), reinterpret_cast<void*>(offsetof(scene::Vertex, uv0)));
        }
        glClientActiveTexture(GL_TEXTURE0);
        glBindBuffer(GL_ARRAY_BUFFER, d.colorBuffer);
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(4, GL_FLOAT, 0, nullptr);
    }

    // Vertex by vertex, between glBegin and glEnd, where GL takes only that: lit with vertex
    // colours (kd, ks and ka all follow the vertex colour, so glMaterial changes per vertex),
    // or texture shading (the program computes (s, t) per vertex from the first light).
    void drawVertexByVertex(const Draw& d, const scene::Material& m, int tableUnit) {
        const scene::Primitive& p = *d.primitive;
        const glm::dmat4 modelView = options.view.view * d.world;
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(modelView)));
        const glm::dvec4 light = firstLightInEye(scene.lights, options.view.view);
        const bool lit = !m.unlit && !m.textureShading;
        glBegin(GL_TRIANGLES);
        for (uint32_t i : p.indices) {
            const scene::Vertex& v = p.vertices[i];
            if (lit)
                setMaterial(glMaterialOf(m, v.color));
            else
                glColor4fv(glm::value_ptr(m.baseColorFactor * v.color));
            glNormal3fv(glm::value_ptr(v.normal));
            for (int unit = 0; unit < kUnits; ++unit) {
                glm::vec2 st = v.uv0;
                if (unit == tableUnit)
                    st = textureShadingCoordinates(glm::dvec3(modelView * glm::dvec4(glm::dvec3(v.position), 1.0)),
                                                   normalMatrix * glm::dvec3(v.normal), light, m.textureShading->model);
                glMultiTexCoord2fv(GLenum(GL_TEXTURE0 + unit), glm::value_ptr(st));
            }
            glVertex3fv(glm::value_ptr(v.position));
        }
        glEnd();
    }

    void drawOne(const Draw& d) {
        const scene::Primitive& p = *d.primitive;
        const scene::Material& m = scene::materialOf(scene, p.material);
        const MaterialTextures& tex = textures[size_t(p.material + 1)];
        if (m.doubleSided)
            glDisable(GL_CULL_FACE);
        else
            glEnable(GL_CULL_FACE);
        if (m.alphaMode == scene::AlphaMode::Blend) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        } else {
            glDisable(GL_BLEND);
        }
        if (m.alphaMode == scene::AlphaMode::Mask) {
            glEnable(GL_ALPHA_TEST);
            glAlphaFunc(GL_GEQUAL, m.alphaCutoff);
        } else {
            glDisable(GL_ALPHA_TEST);
        }
        const int tableUnit = setTexturing(m, tex);
        setLightingFor(m);
        glMatrixMode(GL_MODELVIEW);
        const glm::dmat4 modelView = options.view.view * d.world;
        glLoadMatrixd(glm::value_ptr(modelView));
        const bool lit = !m.unlit && !m.textureShading;
        if ((lit && p.hasVertexColors) || m.textureShading) {
            drawVertexByVertex(d, m, tableUnit);
            return;
        }
        if (lit) setMaterial(glMaterialOf(m, glm::vec4(1)));
        setVertexArrays(d);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.indexBuffer);
        glDrawElements(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
    }

    void drawFrame() {
        context.makeCurrent();
        const glm::vec4& c = options.clearColor;
        glClearColor(c.r, c.g, c.b, c.a);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
        glDisable(GL_DITHER);
        glEnable(GL_NORMALIZE);
        glShadeModel(GL_SMOOTH);
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixd(glm::value_ptr(glProjection(options.view)));
        setLights(scene.lights, options.view.view);
        for (const Draw& d : draws) drawOne(d);
        glDisableClientState(GL_COLOR_ARRAY);
        glFinish();
    }
};

FixedFunctionGl::FixedFunctionGl(const scene::Scene& scene, const Options& options)
    : impl_(std::make_unique<Impl>(scene, options)) {}

FixedFunctionGl::~FixedFunctionGl() = default;

void FixedFunctionGl::setView(const ViewSetup& view) { impl_->options.view = view; }

void FixedFunctionGl::draw() {
    impl_->drawFrame();
    lastError_ = glGetError();
}

Rgba8Image FixedFunctionGl::read() const { return impl_->context.read(); }

std::string FixedFunctionGl::rendererName() const {
    impl_->context.makeCurrent();
    const GLubyte* name = glGetString(GL_RENDERER);
    return name ? reinterpret_cast<const char*>(name) : "unknown";
}

size_t FixedFunctionGl::droppedLights() const {
    return impl_->scene.lights.size() > kMaxGlLights ? impl_->scene.lights.size() - kMaxGlLights : 0;
}

Rgba8Image renderWithGl(const scene::Scene& scene, const Options& options) {
    FixedFunctionGl gl(scene, options);
    gl.draw();
    if (gl.glError() != GL_NO_ERROR)
        throw std::runtime_error("gl_reference: GL error 0x" +
                                 [](unsigned e) {
                                     char buf[16];
                                     std::snprintf(buf, sizeof buf, "%04x", e);
                                     return std::string(buf);
                                 }(gl.glError()) +
                                 " drawing " + scene.source.string());
    return gl.read();
}

} // namespace obscura::gl_reference
