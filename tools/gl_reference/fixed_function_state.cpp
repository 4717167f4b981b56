#include "fixed_function_state.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

namespace obscura::gl_reference {
namespace {

constexpr float kGlobalAmbient = 0.1f; // La
constexpr float kGlMaxShininess = 128.0f;

GLint glTexgenMode(scene::TexgenMode m) {
    switch (m) {
    case scene::TexgenMode::ObjectLinear: return GL_OBJECT_LINEAR;
    case scene::TexgenMode::EyeLinear: return GL_EYE_LINEAR;
    case scene::TexgenMode::SphereMap: return GL_SPHERE_MAP;
    case scene::TexgenMode::ReflectionMap: return GL_REFLECTION_MAP;
    case scene::TexgenMode::NormalMap: return GL_NORMAL_MAP;
    case scene::TexgenMode::None: break;
    }
    return 0;
}

const GLenum kCoords[4] = {GL_S, GL_T, GL_R, GL_Q};
const GLenum kGenEnables[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};

} // namespace

unsigned glTexEnvMode(scene::Combine c) {
    switch (c) {
    case scene::Combine::Modulate: return GL_MODULATE;
    case scene::Combine::Replace: return GL_REPLACE;
    case scene::Combine::Decal: return GL_DECAL;
    case scene::Combine::Add: return GL_ADD;
    }
    return GL_MODULATE;
}

void setLights(const std::vector<scene::Light>& lights, const glm::dmat4& view) {
    const GLfloat black[4] = {0, 0, 0, 1};
    const GLfloat globalAmbient[4] = {kGlobalAmbient, kGlobalAmbient, kGlobalAmbient, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, globalAmbient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glMatrixMode(GL_MODELVIEW);
    const size_t count = std::min(lights.size(), kMaxGlLights);
    for (size_t i = 0; i < kMaxGlLights; ++i) {
        const GLenum light = GLenum(GL_LIGHT0 + i);
        if (i >= std::max<size_t>(count, 1)) {
            glDisable(light);
            continue;
        }
        glLightfv(light, GL_AMBIENT, black);
        if (lights.empty()) { // the headlight: eye space, white
            glLoadIdentity();
            const GLfloat headlight[4] = {0, 0, 1, 0}, white[4] = {1, 1, 1, 1};
            glLightfv(light, GL_POSITION, headlight);
            glLightfv(light, GL_DIFFUSE, white);
            glLightfv(light, GL_SPECULAR, white);
            glLightf(light, GL_SPOT_CUTOFF, 180.0f);
            glLightf(light, GL_CONSTANT_ATTENUATION, 1.0f);
            glLightf(light, GL_QUADRATIC_ATTENUATION, 0.0f);
            glEnable(light);
            continue;
        }
        const scene::Light& l = lights[i];
        glLoadMatrixd(glm::value_ptr(view));
        const glm::vec4 color(l.color * l.intensity, 1.0f);
        glLightfv(light, GL_DIFFUSE, glm::value_ptr(color));
        glLightfv(light, GL_SPECULAR, glm::value_ptr(color));
        const bool directional = l.type == scene::Light::Type::Directional;
        const glm::vec4 position = directional ? glm::vec4(-l.direction, 0.0f) : glm::vec4(l.position, 1.0f);
        glLightfv(light, GL_POSITION, glm::value_ptr(position));
        // Point and spot: 1/d^2 (constant 0, linear 0, quadratic 1); range has no GL meaning.
        glLightf(light, GL_CONSTANT_ATTENUATION, directional ? 1.0f : 0.0f);
        glLightf(light, GL_LINEAR_ATTENUATION, 0.0f);
        glLightf(light, GL_QUADRATIC_ATTENUATION, directional ? 0.0f : 1.0f);
        if (l.type == scene::Light::Type::Spot) {
            glLightfv(light, GL_SPOT_DIRECTION, glm::value_ptr(l.direction));
            glLightf(light, GL_SPOT_CUTOFF, glm::degrees(std::clamp(l.outerConeAngle, 0.0f, 1.5707964f)));
            glLightf(light, GL_SPOT_EXPONENT, 0.0f);
        } else {
            glLightf(light, GL_SPOT_CUTOFF, 180.0f);
        }
        glEnable(light);
    }
}

GlMaterial glMaterialOf(const scene::Material& m, const glm::vec4& vertexColor) {
    const glm::vec4 base = m.baseColorFactor * vertexColor;
    const glm::vec3 rgb(base);
    const float a = m.roughness * m.roughness;
    const float n = a > 0 ? std::clamp(2.0f / (a * a) - 2.0f, 1.0f, 1e4f) : 1e4f;
    GlMaterial g;
    g.ambient = glm::vec4(rgb, base.a);
    g.diffuse = glm::vec4(rgb * (1.0f - m.metallic), base.a); // GL's lit alpha is the diffuse alpha
    g.specular = glm::vec4(glm::mix(glm::vec3(0.04f), rgb, m.metallic), base.a);
    g.emission = glm::vec4(m.emissive(), base.a);
    g.shininess = std::min(n, kGlMaxShininess);
    return g;
}

void setMaterial(const GlMaterial& m) {
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, glm::value_ptr(m.ambient));
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, glm::value_ptr(m.diffuse));
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, glm::value_ptr(m.specular));
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, glm::value_ptr(m.emission));
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

void setLightingFor(const scene::Material& m) {
    if (m.unlit || m.textureShading) { // the table's colour replaces lighting
        glDisable(GL_LIGHTING);
        return;
    }
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, m.doubleSided ? GL_TRUE : GL_FALSE);
}

void setTexgen(const scene::TexgenExtension& tg, const glm::dmat4& eyePlaneModelview) {
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(glm::value_ptr(eyePlaneModelview));
    for (int c = 0; c < 4; ++c) {
        const scene::TexgenCoordinate& tc = tg.coords[size_t(c)];
        if (tc.mode == scene::TexgenMode::None) {
            glDisable(kGenEnables[c]);
            continue;
        }
        glTexGeni(kCoords[c], GL_TEXTURE_GEN_MODE, glTexgenMode(tc.mode));
        const GLdouble plane[4] = {tc.plane.x, tc.plane.y, tc.plane.z, tc.plane.w};
        if (tc.mode == scene::TexgenMode::ObjectLinear) glTexGendv(kCoords[c], GL_OBJECT_PLANE, plane);
        if (tc.mode == scene::TexgenMode::EyeLinear) glTexGendv(kCoords[c], GL_EYE_PLANE, plane);
        glEnable(kGenEnables[c]);
    }
}

void disableTexgen() {
    for (GLenum e : kGenEnables) glDisable(e);
}

} // namespace obscura::gl_reference
