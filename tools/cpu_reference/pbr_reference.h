#pragma once
// The pbr lighting mode's truth in double precision, written from the contract
// (docs/scene-format.md, "pbr": glTF 2.0 Appendix B) and not from the shaders: the BRDF, the
// punctual lights in closed form, and the image-based light as the BRDF integrated over the
// environment numerically. Also the split-sum approximation evaluated exactly (its integrals
// taken numerically, no maps), so that a test can state the approximation's own error apart from
// the error of the maps that the compute passes build.
#include <functional>

#include <glm/glm.hpp>

namespace obscura::reference {

struct PbrSurface {
    glm::dvec3 base{1};
    double metallic = 1, roughness = 1;
};

// f(l, v) (N.l) for unit N, V, L; 0 where N.L <= 0.
glm::dvec3 pbrReflected(const PbrSurface& s, glm::dvec3 N, glm::dvec3 V, glm::dvec3 L);

// An environment as the integrals see it: a smooth radiance function of the world direction and,
// optionally, a disc (the analytic sky's sun) of constant radiance that replaces it inside a cone.
// The disc is integrated on its own, so its hard edge needs no hemisphere samples.
struct Environment {
    std::function<glm::dvec3(glm::dvec3)> smooth;
    glm::dvec3 discDirection{0, 1, 0};
    double discCos = 2; // > 1: no disc
    glm::dvec3 discRadiance{0};
    glm::dvec3 radiance(glm::dvec3 d) const;
};
// The analytic sky of docs/scene-format.md, its sun the disc.
Environment skyEnvironment(glm::dvec3 sunDirection);
Environment uniformEnvironment(glm::dvec3 radiance);

// How finely the integrals are taken: `grid` x `grid` stratified samples for each hemisphere
// estimator, `discGrid` x `discGrid` over the disc.
struct Quadrature {
    int grid = 128;
    int discGrid = 32;
};

// The truth: integral over the hemisphere of f(l, v) L(l) (N.l) dl. Two estimators added, each
// importance-sampled on its own term (cosine-weighted for the diffuse lobe, the GGX distribution
// for the specular one), plus the disc.
glm::dvec3 integrateImageBasedLight(const PbrSurface& s, glm::dvec3 N, glm::dvec3 V, const Environment& env,
                                    const Quadrature& q = {});

// The split-sum approximation with its three parts exact:
//   prefiltered(R, roughness) (F0 A + B) + c_diff E(N) / pi,
// prefiltered with the GGX lobe about R (N = V = R), A and B the BRDF's scale and bias at N.V.
glm::dvec3 splitSumImageBasedLight(const PbrSurface& s, glm::dvec3 N, glm::dvec3 V, const Environment& env,
                                   const Quadrature& q = {});
// Its parts, exposed for the tests of the maps.
glm::dvec3 prefilteredRadiance(glm::dvec3 R, double roughness, const Environment& env, const Quadrature& q = {});
glm::dvec3 irradianceOverPi(glm::dvec3 N, const Environment& env, const Quadrature& q = {});
glm::dvec2 brdfScaleBias(double NdotV, double roughness, int grid = 256);

// The specular and diffuse directional albedo, integral of f(l, v) (N.l) dl: the white furnace
// test's answer (an environment of radiance 1 reflects exactly this).
glm::dvec3 directionalAlbedo(const PbrSurface& s, double NdotV, const Quadrature& q = {});

} // namespace obscura::reference
