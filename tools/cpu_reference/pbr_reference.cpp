#include "pbr_reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "map_reference.h"

namespace obscura::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;

// a = roughness^2, kept >= 1e-4 as the renderer documents (shaders/ggx.glsl): at 0 the
// distribution is a delta.
double alphaOf(double roughness) { return std::max(roughness * roughness, 1e-4); }

double distribution(double NdotH, double a) {
    const double a2 = a * a, f = NdotH * NdotH * (a2 - 1) + 1;
    return a2 / (kPi * f * f);
}

double visibility(double NdotL, double NdotV, double a) {
    const double a2 = a * a;
    return 1 / ((std::abs(NdotL) + std::sqrt(a2 + (1 - a2) * NdotL * NdotL)) *
                (std::abs(NdotV) + std::sqrt(a2 + (1 - a2) * NdotV * NdotV)));
}

glm::dvec3 fresnel(glm::dvec3 F0, double VdotH) { return F0 + (1.0 - F0) * std::pow(1 - std::abs(VdotH), 5.0); }

glm::dvec3 f0Of(const PbrSurface& s) { return glm::mix(glm::dvec3(0.04), s.base, s.metallic); }
glm::dvec3 diffuseColourOf(const PbrSurface& s) { return s.base * (1 - s.metallic); }

// Columns: two unit tangents and n.
glm::dmat3 frameAround(glm::dvec3 n) {
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 t = glm::normalize(glm::cross(helper, n));
    return glm::dmat3(t, glm::cross(n, t), n);
}

// Stratified cell centres of an n x n grid over [0, 1)^2.
template <class F> void forEachCell(int n, F&& f) {
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) f((i + 0.5) / n, (j + 0.5) / n);
}

glm::dvec3 cosineDirection(double u, double v) {
    const double r = std::sqrt(v), phi = 2 * kPi * u;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(1 - v, 0.0))};
}

// A half vector about z with density D(h) cos(theta_h).
glm::dvec3 ggxHalfVector(double u, double v, double a) {
    const double a2 = a * a;
    const double cosTheta = std::sqrt((1 - v) / (1 + (a2 - 1) * v));
    const double sinTheta = std::sqrt(std::max(1 - cosTheta * cosTheta, 0.0)), phi = 2 * kPi * u;
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

// Integral over the disc of g(l) (L_disc - L_smooth(l)) dl, uniform in solid angle.
template <class G> glm::dvec3 overDisc(const Environment& env, int n, G&& g) {
    if (env.discCos > 1) return glm::dvec3(0);
    const glm::dmat3 frame = frameAround(env.discDirection);
    const double solidAngle = 2 * kPi * (1 - env.discCos) / (double(n) * n);
    glm::dvec3 sum(0);
    forEachCell(n, [&](double u, double v) {
        const double cosTheta = 1 - v * (1 - env.discCos), sinTheta = std::sqrt(std::max(1 - cosTheta * cosTheta, 0.0));
        const glm::dvec3 l = frame * glm::dvec3(sinTheta * std::cos(2 * kPi * u), sinTheta * std::sin(2 * kPi * u), cosTheta);
        sum += g(l) * (env.discRadiance - env.smooth(l));
    });
    return sum * solidAngle;
}

} // namespace

glm::dvec3 Environment::radiance(glm::dvec3 d) const { return glm::dot(d, discDirection) >= discCos ? discRadiance : smooth(d); }

Environment skyEnvironment(glm::dvec3 sunDirection) {
    // The sky without its sun: the contract's formula for d.y >= 0 and d.y < 0.
    const glm::dvec3 Z(0.10, 0.30, 0.80), H(0.70, 0.80, 0.95), G(0.30, 0.25, 0.20);
    Environment env;
    env.smooth = [=](glm::dvec3 d) { return d.y >= 0 ? H + (Z - H) * std::sqrt(d.y) : H + (G - H) * std::min(1.0, -8 * d.y); };
    env.discDirection = glm::normalize(sunDirection);
    env.discCos = std::cos(2 * kPi / 180);
    env.discRadiance = glm::dvec3(10, 9.5, 8);
    // The renderer's analytic sky is the same function (map_reference.h is its CPU twin); the
    // check below catches a drift between this reading of the contract and that one.
    const glm::dvec3 probe(0.3, 0.5, -0.81);
    if (glm::length(env.radiance(glm::normalize(probe)) - skyColor(glm::normalize(probe), env.discDirection)) > 1e-12)
        throw std::logic_error("pbr_reference: the sky differs from map_reference's");
    return env;
}

Environment uniformEnvironment(glm::dvec3 radiance) {
    Environment env;
    env.smooth = [=](glm::dvec3) { return radiance; };
    return env;
}

glm::dvec3 pbrReflected(const PbrSurface& s, glm::dvec3 N, glm::dvec3 V, glm::dvec3 L) {
    const double NdotL = glm::dot(N, L);
    if (NdotL <= 0) return glm::dvec3(0);
    const double a = alphaOf(s.roughness);
    const glm::dvec3 H = glm::normalize(L + V);
    const glm::dvec3 F = fresnel(f0Of(s), glm::dot(V, H));
    const glm::dvec3 f = (1.0 - F) * diffuseColourOf(s) / kPi +
                         F * (distribution(std::clamp(glm::dot(N, H), 0.0, 1.0), a) * visibility(NdotL, glm::dot(N, V), a));
    return f * NdotL;
}

glm::dvec3 integrateImageBasedLight(const PbrSurface& s, glm::dvec3 N, glm::dvec3 V, const Environment& env,
                                    const Quadrature& q) {
    const glm::dmat3 frame = frameAround(N);
    const double a = alphaOf(s.roughness), NdotV = glm::dot(N, V);
    const glm::dvec3 F0 = f0Of(s), cDiff = diffuseColourOf(s);
    const double cells = double(q.grid) * q.grid;
    glm::dvec3 diffuse(0), specular(0);
    // Diffuse lobe, l drawn with density cos / pi: the estimator is (1 - F) c_diff L.
    forEachCell(q.grid, [&](double u, double v) {
        const glm::dvec3 l = frame * cosineDirection(u, v);
        const glm::dvec3 H = glm::normalize(l + V);
        diffuse += (1.0 - fresnel(F0, glm::dot(V, H))) * cDiff * env.smooth(l);
    });
    // Specular lobe, h drawn with density D(h) (N.h): the estimator is F Vis (N.l) 4 (V.h) / (N.h) L.
    forEachCell(q.grid, [&](double u, double v) {
        const glm::dvec3 h = frame * ggxHalfVector(u, v, a);
        const double VdotH = glm::dot(V, h);
        const glm::dvec3 l = 2 * VdotH * h - V;
        const double NdotL = glm::dot(N, l), NdotH = glm::dot(N, h);
        if (NdotL <= 0 || VdotH <= 0) return;
        specular += fresnel(F0, VdotH) * (visibility(NdotL, NdotV, a) * NdotL * 4 * VdotH / NdotH) * env.smooth(l);
    });
    const glm::dvec3 disc = overDisc(env, q.discGrid, [&](glm::dvec3 l) { return pbrReflected(s, N, V, l); });
    return (diffuse + specular) / cells + disc;
}

glm::dvec3 prefilteredRadiance(glm::dvec3 R, double roughness, const Environment& env, const Quadrature& q) {
    // Karis' prefilter with N = V = R: the radiance weighted by (N.l) times l's density D(h) / 4.
    const glm::dmat3 frame = frameAround(R);
    const double a = alphaOf(roughness), cells = double(q.grid) * q.grid;
    glm::dvec3 weighted(0);
    double weight = 0;
    forEachCell(q.grid, [&](double u, double v) {
        const glm::dvec3 h = ggxHalfVector(u, v, a);
        const double NdotL = 2 * h.z * h.z - 1;
        if (NdotL <= 0) return;
        const glm::dvec3 l = frame * glm::dvec3(2 * h.z * h.x, 2 * h.z * h.y, NdotL);
        weighted += env.smooth(l) * NdotL;
        weight += NdotL;
    });
    const glm::dvec3 disc = overDisc(env, q.discGrid, [&](glm::dvec3 l) {
        const double NdotL = glm::dot(R, l);
        if (NdotL <= 0) return 0.0;
        const glm::dvec3 h = glm::normalize(l + R);
        return NdotL * distribution(glm::dot(R, h), a) / 4;
    });
    return (weighted / cells + disc) / (weight / cells);
}

glm::dvec3 irradianceOverPi(glm::dvec3 N, const Environment& env, const Quadrature& q) {
    const glm::dmat3 frame = frameAround(N);
    glm::dvec3 sum(0);
    forEachCell(q.grid, [&](double u, double v) { sum += env.smooth(frame * cosineDirection(u, v)); });
    const glm::dvec3 disc = overDisc(env, q.discGrid, [&](glm::dvec3 l) { return std::max(glm::dot(N, l), 0.0) / kPi; });
    return sum / (double(q.grid) * q.grid) + disc;
}

glm::dvec2 brdfScaleBias(double NdotV, double roughness, int grid) {
    const double a = alphaOf(roughness);
    const glm::dvec3 V(std::sqrt(std::max(1 - NdotV * NdotV, 0.0)), 0, NdotV);
    glm::dvec2 sum(0);
    forEachCell(grid, [&](double u, double v) {
        const glm::dvec3 h = ggxHalfVector(u, v, a);
        const double VdotH = glm::dot(V, h);
        const glm::dvec3 l = 2 * VdotH * h - V;
        if (l.z <= 0 || VdotH <= 0) return;
        const double w = visibility(l.z, NdotV, a) * l.z * 4 * VdotH / h.z, Fc = std::pow(1 - VdotH, 5.0);
        sum += glm::dvec2((1 - Fc) * w, Fc * w);
    });
    return sum / (double(grid) * grid);
}

glm::dvec3 splitSumImageBasedLight(const PbrSurface& s, glm::dvec3 N, glm::dvec3 V, const Environment& env, const Quadrature& q) {
    const double NdotV = std::clamp(glm::dot(N, V), 0.0, 1.0);
    const glm::dvec3 R = 2 * glm::dot(N, V) * N - V;
    const glm::dvec2 ab = brdfScaleBias(NdotV, s.roughness, q.grid);
    return prefilteredRadiance(R, s.roughness, env, q) * (f0Of(s) * ab.x + ab.y) +
           diffuseColourOf(s) * irradianceOverPi(N, env, q);
}

glm::dvec3 directionalAlbedo(const PbrSurface& s, double NdotV, const Quadrature& q) {
    const glm::dvec3 N(0, 0, 1), V(std::sqrt(std::max(1 - NdotV * NdotV, 0.0)), 0, NdotV);
    return integrateImageBasedLight(s, N, V, uniformEnvironment(glm::dvec3(1)), q);
}

} // namespace obscura::reference
