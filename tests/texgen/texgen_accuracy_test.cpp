// The GLSL texgen include (shaders/texgen.glsl, run by shaders/texgen_probe.comp on the test
// device) against the double-precision CPU reference (tools/cpu_reference/texgen_reference.h).
//
// Error bounds, per output, with the reference evaluated on the exact float32 inputs the
// shader received (docs/texgen-accuracy.md):
//   OBJECT_LINEAR, EYE_LINEAR     |g - g_ref| <= 4e-7 * sum_i |p_i x_i|   (relative to the terms,
//                                 about 3 float ulps; a dot product's rounding is relative to them)
//   REFLECTION_MAP, NORMAL_MAP    |g - g_ref| <= 1e-6                     (unit-range outputs)
//   SPHERE_MAP                    |g - g_ref| <= 1e-6 * max(1, 1/m)       (s = rx/m + 1/2 has
//                                 condition 1/m: float rounding of r of ~1e-7 moves s by ~1e-7/m)
//   not generated                 exact (TEXCOORD_0, 0, 1)
//   texture matrix                |T g - (T g)_ref| <= 4e-7 * sum_j |T_ij g_j|, on the shader's g
//   projective divide             |p - p_ref| <= 1.2e-7 * |p_ref| (1 ulp), on the shader's (s,t,r,q)
//   cube lookup direction         exact (a sign flip), on the shader's (s,t,r,q)
// and no NaN or Inf in any output, for every input here (random and adversarial).
#include <cfloat>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "effects/effect_scenes.h"
#include "effects/grid_reference.h"
#include "support/test_gpu.h"
#include "texgen/texgen_probe.h"
#include "texgen_reference.h"

namespace obscura::test {
namespace {

using texgen::TexgenMode;
using texgen::TexgenModes;

constexpr double kLinearRelative = 4e-7;
constexpr double kUnitAbsolute = 1e-6;
constexpr double kDivideRelative = 1.2e-7;
constexpr size_t kRandomCount = 100000;

struct Named {
    std::string name;
    ProbeVertex vertex;
};

// Worst error of one comparison, as a share of its bound (<= 1 passes).
struct Worst {
    double ratio = 0, error = 0;
    std::string where;
    void note(double err, double bound, const std::string& what) {
        const double r = bound > 0 ? err / bound : (err > 0 ? std::numeric_limits<double>::infinity() : 0.0);
        if (r > ratio || (std::isnan(err) && where.empty())) {
            ratio = std::isnan(err) ? std::numeric_limits<double>::infinity() : r;
            error = err;
            where = what;
        }
    }
};

struct Comparison {
    Worst generated[4], transformed, projected;
    size_t nonFinite = 0, failures = 0;
    std::string firstFailure;
    std::string report() const {
        std::ostringstream s;
        const char* coords = "strq";
        for (int c = 0; c < 4; ++c)
            s << "  " << coords[c] << ": worst error " << generated[c].error << " (" << generated[c].ratio * 100
              << "% of bound)\n";
        s << "  texture matrix: worst " << transformed.error << " (" << transformed.ratio * 100 << "% of bound)\n";
        s << "  projective divide: worst " << projected.error << " (" << projected.ratio * 100 << "% of bound)\n";
        s << "  non-finite outputs: " << nonFinite << ", failures: " << failures;
        if (!firstFailure.empty()) s << "\n  first failure: " << firstFailure;
        return s.str();
    }
};

std::string show(glm::vec4 v) {
    std::ostringstream s;
    s.precision(9);
    s << "(" << v.x << ", " << v.y << ", " << v.z << ", " << v.w << ")";
    return s.str();
}

// Bound on one generated coordinate (see the file comment).
double generatedBound(TexgenMode mode, int c, const texgen::TexgenVertex& v, const glm::dvec4& plane) {
    switch (mode) {
    case TexgenMode::ObjectLinear:
    case TexgenMode::EyeLinear: {
        const glm::dvec4 x = mode == TexgenMode::ObjectLinear ? v.objectPosition : v.eyePosition;
        return kLinearRelative *
               (std::fabs(plane.x * x.x) + std::fabs(plane.y * x.y) + std::fabs(plane.z * x.z) + std::fabs(plane.w * x.w));
    }
    case TexgenMode::SphereMap: {
        const double m =
            texgen::sphereMapM(texgen::reflection(texgen::eyeDirection(v.eyePosition), texgen::unitNormal(v.eyeNormal)));
        return kUnitAbsolute * std::max(1.0, 1.0 / m);
    }
    case TexgenMode::ReflectionMap:
    case TexgenMode::NormalMap: return kUnitAbsolute;
    case TexgenMode::None: break;
    }
    (void)c;
    return 0.0;
}

Comparison compare(const TexgenModes& modes, const std::vector<Named>& inputs, const std::vector<ProbeResult>& out) {
    Comparison cmp;
    for (size_t i = 0; i < inputs.size(); ++i) {
        const ProbeVertex& pv = inputs[i].vertex;
        const ProbeResult& r = out[i];
        const texgen::TexgenVertex v = referenceVertex(pv);
        const texgen::TexgenPlanes planes = referencePlanes(pv);
        bool ok = true;
        std::string why;
        for (glm::vec4 o : {r.generated, r.transformed, r.projected, r.cubeDirection})
            for (int c = 0; c < 4; ++c)
                if (!std::isfinite(o[c])) {
                    ok = false;
                    why = "non-finite output";
                    cmp.nonFinite++;
                }
        const glm::dvec4 ref = texgen::generate(modes, planes, v);
        for (int c = 0; c < 4; ++c) {
            const TexgenMode mode = modes.mode[size_t(c)];
            const double err = std::fabs(double(r.generated[c]) - ref[c]);
            const double bound = generatedBound(mode, c, v, planes[size_t(c)]);
            cmp.generated[c].note(err, bound, inputs[i].name);
            if (!(err <= bound)) {
                ok = false;
                why = "coordinate " + std::to_string(c) + " off the reference " + std::to_string(ref[c]) + " by " +
                      std::to_string(err) + " (bound " + std::to_string(bound) + ")";
            }
        }
        // The texture matrix and the divide, each on the shader's own previous result.
        const glm::dmat4 T(pv.textureMatrix);
        const glm::dvec4 g(r.generated);
        const glm::dvec4 tRef = T * g;
        for (int row = 0; row < 4; ++row) {
            double terms = 0;
            for (int col = 0; col < 4; ++col) terms += std::fabs(T[col][row] * g[col]);
            const double err = std::fabs(double(r.transformed[row]) - tRef[row]);
            const double bound = kLinearRelative * terms;
            cmp.transformed.note(err, bound, inputs[i].name);
            if (!(err <= bound)) {
                ok = false;
                why = "texture matrix row " + std::to_string(row) + " off by " + std::to_string(err);
            }
        }
        const glm::dvec2 pRef = texgen::project(glm::dvec4(r.transformed));
        for (int c = 0; c < 2; ++c) {
            const double err = std::fabs(double(r.projected[c]) - pRef[c]);
            const double bound = kDivideRelative * std::fabs(pRef[c]);
            cmp.projected.note(err, bound, inputs[i].name);
            if (!(err <= bound)) {
                ok = false;
                why = "projective divide off by " + std::to_string(err) + " (reference " + std::to_string(pRef[c]) + ")";
            }
        }
        if (r.projected.z != 0.0f || r.projected.w != 0.0f) ok = false;
        if (glm::dvec3(r.cubeDirection) != texgen::cubeDirection(glm::dvec4(r.transformed)) || r.cubeDirection.w != 0.0f) {
            ok = false;
            why = "cube direction " + show(r.cubeDirection) + " is not the sign-corrected (s,t,r)";
        }
        if (!ok) {
            if (cmp.failures == 0)
                cmp.firstFailure = inputs[i].name + ": " + why + "; generated " + show(r.generated) + " transformed " +
                                   show(r.transformed) + " projected " + show(r.projected);
            cmp.failures++;
        }
    }
    return cmp;
}

// ---- inputs ----

glm::vec4 randomPlane(std::mt19937_64& rng) {
    std::uniform_real_distribution<float> u(-10.0f, 10.0f);
    return {u(rng), u(rng), u(rng), u(rng)};
}

ProbeVertex randomVertex(std::mt19937_64& rng) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), pos(-10.0f, 10.0f), expo(-3.0f, 3.0f), w(0.25f, 4.0f);
    std::uniform_int_distribution<int> pick(0, 99);
    ProbeVertex v;
    v.objectPosition = {pos(rng), pos(rng), pos(rng), pick(rng) < 80 ? 1.0f : w(rng)};
    v.eyePosition = {pos(rng), pos(rng), pos(rng), pick(rng) < 80 ? 1.0f : w(rng)};
    glm::vec3 n;
    do n = {u(rng), u(rng), u(rng)};
    while (glm::dot(n, n) > 1.0f || glm::dot(n, n) < 1e-4f);
    n = glm::normalize(n) * std::pow(10.0f, expo(rng)); // non-normalised, lengths 1e-3 .. 1e3
    if (pick(rng) < 5) {
        // Near-grazing: the normal almost perpendicular to the eye direction, so the reflection
        // comes close to (0, 0, -1) and the sphere map near its rim.
        const glm::vec3 e = glm::normalize(glm::vec3(v.eyePosition));
        n = glm::normalize(n - e * glm::dot(n, e)) + e * (u(rng) * 0.01f);
    }
    v.eyeNormal = glm::vec4(n, 0.0f);
    v.texcoord = {u(rng), u(rng), 0, 0};
    for (auto& p : v.planes) p = randomPlane(rng);
    if (pick(rng) < 70) {
        std::uniform_real_distribution<float> t(-2.0f, 2.0f);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) v.textureMatrix[c][r] = t(rng);
    }
    return v;
}

std::vector<Named> randomInputs(uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<Named> out(kRandomCount);
    for (size_t i = 0; i < kRandomCount; ++i) out[i] = {"random #" + std::to_string(i), randomVertex(rng)};
    return out;
}

ProbeVertex baseVertex() {
    ProbeVertex v;
    v.objectPosition = {0.3f, -0.2f, 0.5f, 1.0f};
    v.eyePosition = {0.3f, -0.2f, -4.0f, 1.0f};
    v.eyeNormal = {0.2f, 0.3f, 0.9f, 0.0f};
    v.texcoord = {0.25f, 0.75f, 0, 0};
    v.planes[0] = {1, 0, 0, 0};
    v.planes[1] = {0, 1, 0, 0};
    v.planes[2] = {0, 0, 1, 0};
    v.planes[3] = {0, 0, 0, 1};
    return v;
}

ProbeVertex withEyeAndNormal(glm::vec4 eye, glm::vec3 normal) {
    ProbeVertex v = baseVertex();
    v.eyePosition = eye;
    v.eyeNormal = glm::vec4(normal, 0.0f);
    return v;
}

const float kDenormal = 1e-40f;
const float kInf = std::numeric_limits<float>::infinity();

// u = (0, 0, -1) and a normal tilted out of the xy plane by eps, at azimuth phi: the
// reflection is about 2 eps away from (0, 0, -1).
ProbeVertex nearlyStraightAhead(float eps, float phi) {
    return withEyeAndNormal({0, 0, -5, 1}, {std::cos(phi), std::sin(phi), eps});
}

std::vector<Named> sphereLimitInputs() {
    std::vector<Named> out;
    out.push_back({"reflection exactly (0,0,-1), n = (1,0,0)", withEyeAndNormal({0, 0, -5, 1}, {1, 0, 0})});
    out.push_back({"reflection exactly (0,0,-1), n = (0.6,0.8,0)", withEyeAndNormal({0, 0, -5, 1}, {0.6f, 0.8f, 0})});
    out.push_back({"reflection exactly (0,0,-1), n = (0,-2,0)", withEyeAndNormal({0, 0, -0.5f, 1}, {0, -2, 0})});
    for (float eps : {1e-2f, 1e-3f, 1e-4f, 1e-5f, 1e-6f, 1e-7f, 1e-8f, 1e-12f, 1e-20f})
        for (float phi : {0.0f, 0.7f, 2.0f, 3.14159f, 4.5f})
            out.push_back({"reflection nearly (0,0,-1), eps " + std::to_string(eps) + " phi " + std::to_string(phi),
                           nearlyStraightAhead(eps, phi)});
    // Oblique: the normal halfway between u and (0,0,-1) reflects u onto (0,0,-1) (up to rounding).
    for (glm::vec3 e : {glm::vec3(1, 2, -3), glm::vec3(-4, 0.5f, -1), glm::vec3(0.1f, -0.1f, -10)}) {
        const glm::vec3 u = glm::normalize(e);
        out.push_back({"oblique reflection onto (0,0,-1)", withEyeAndNormal(glm::vec4(e, 1), u - glm::vec3(0, 0, -1))});
    }
    return out;
}

std::vector<Named> adversarialInputs() {
    std::vector<Named> out = sphereLimitInputs();
    auto add = [&](const std::string& name, ProbeVertex v) { out.push_back({name, v}); };
    add("zero normal", withEyeAndNormal({0.3f, -0.2f, -4, 1}, {0, 0, 0}));
    add("negative zero normal", withEyeAndNormal({0.3f, -0.2f, -4, 1}, {-0.0f, -0.0f, -0.0f}));
    add("denormal normal", withEyeAndNormal({0.3f, -0.2f, -4, 1}, {kDenormal, 0, 0}));
    add("denormal normal, all components", withEyeAndNormal({1, 2, -4, 1}, {kDenormal, -kDenormal, 3 * kDenormal}));
    add("tiny normal", withEyeAndNormal({1, 2, -4, 1}, {1e-37f, 2e-37f, -1e-37f}));
    add("huge normal", withEyeAndNormal({1, 2, -4, 1}, {1e37f, 1e38f, -3e38f}));
    add("infinite normal", withEyeAndNormal({1, 2, -4, 1}, {kInf, 0, 0}));
    add("non-normalised normal (length 5000)", withEyeAndNormal({1, 2, -4, 1}, {0, 3e3f, 4e3f}));
    add("non-normalised normal (length 0.005)", withEyeAndNormal({1, 2, -4, 1}, {3e-3f, 0, -4e-3f}));
    add("vertex at the eye", withEyeAndNormal({0, 0, 0, 1}, {0.2f, 0.3f, 0.9f}));
    add("vertex at the eye, w = 0", withEyeAndNormal({0, 0, 0, 0}, {0.2f, 0.3f, 0.9f}));
    add("vertex at the eye, normal (0,0,1)", withEyeAndNormal({0, 0, 0, 1}, {0, 0, 1}));
    add("vertex 1e-30 from the eye", withEyeAndNormal({1e-30f, 0, -1e-30f, 1}, {0, 0, 1}));
    add("vertex a denormal from the eye", withEyeAndNormal({kDenormal, 0, 0, 1}, {0, 0, 1}));
    add("vertex at infinity (w = 0)", withEyeAndNormal({1, 2, -3, 0}, {0, 0, 1}));
    add("vertex with w = -2", withEyeAndNormal({1, 2, -3, -2}, {0, 1, 1}));
    add("vertex 1e5 from the origin", withEyeAndNormal({1e5f, -1e5f, -1e5f, 1}, {0.3f, -0.4f, 0.5f}));
    {
        ProbeVertex v = baseVertex();
        v.objectPosition = {1e5f, -1e5f, 3e4f, 1};
        v.eyePosition = {-1e5f, 2e5f, -1e5f, 1};
        for (auto& p : v.planes) p = {1e30f, -1e30f, 3e29f, 1e30f};
        add("huge plane coefficients, positions 1e5 from the origin", v);
        for (auto& p : v.planes) p = {1e30f, 1e30f, 0, -2e35f};
        add("huge plane coefficients, cancelling", v);
    }
    for (float q : {0.0f, -0.0f, 1e-25f, -1e-25f, 1e-20f, 1e-19f, kDenormal}) {
        ProbeVertex v = baseVertex();
        for (int c = 0; c < 4; ++c) v.textureMatrix[c][3] = 0.0f;
        v.textureMatrix[3][3] = q; // q = q_matrix * generated q (1 when q is not generated)
        add("q -> 0 after the texture matrix, q33 = " + std::to_string(q), v);
    }
    {
        ProbeVertex v = baseVertex();
        v.textureMatrix = glm::mat4(0.0f); // every coordinate 0: 0/0 in GL
        add("zero texture matrix", v);
        v.textureMatrix = glm::mat4(1e30f);
        v.textureMatrix[3][3] = 1e-30f;
        add("texture matrix with huge s, t and tiny q", v);
    }
    return out;
}

// ---- the mode sets: one variant per mode, plus mixed sets as materials use them ----

TexgenModes modes(TexgenMode s, TexgenMode t, TexgenMode r, TexgenMode q) { return {{s, t, r, q}}; }

struct ModeCase {
    std::string name;
    TexgenModes modes;
};

void PrintTo(const ModeCase& c, std::ostream* os) { *os << c.name; }

std::vector<ModeCase> modeCases() {
    using M = TexgenMode;
    return {
        {"NotGenerated", modes(M::None, M::None, M::None, M::None)},
        {"ObjectLinear", modes(M::ObjectLinear, M::ObjectLinear, M::ObjectLinear, M::ObjectLinear)},
        {"EyeLinear", modes(M::EyeLinear, M::EyeLinear, M::EyeLinear, M::EyeLinear)},
        {"SphereMap", modes(M::SphereMap, M::SphereMap, M::None, M::None)},
        {"ReflectionMap", modes(M::ReflectionMap, M::ReflectionMap, M::ReflectionMap, M::None)},
        {"NormalMap", modes(M::NormalMap, M::NormalMap, M::NormalMap, M::None)},
        {"MixedSphereNormalEye", modes(M::SphereMap, M::SphereMap, M::NormalMap, M::EyeLinear)},
        {"MixedObjectEyeReflection", modes(M::ObjectLinear, M::EyeLinear, M::ReflectionMap, M::ObjectLinear)},
    };
}

class TexgenGlsl : public GpuTest, public ::testing::WithParamInterface<ModeCase> {
protected:
    std::vector<ProbeResult> run(const TexgenModes& m, const std::vector<Named>& inputs) {
        std::vector<ProbeVertex> vertices;
        for (const auto& n : inputs) vertices.push_back(n.vertex);
        auto out = runTexgenProbe(context(), compiler(), m, vertices);
        EXPECT_EQ(out.size(), inputs.size());
        return out;
    }
    // Runs the probe on `inputs` and expects every output within the reference's bound.
    void expectMatchesReference(const std::vector<Named>& inputs, const char* what) {
        const ModeCase& mc = GetParam();
        const auto out = run(mc.modes, inputs);
        ASSERT_EQ(out.size(), inputs.size());
        const Comparison cmp = compare(mc.modes, inputs, out);
        std::cout << "[texgen accuracy] " << describe(mc.modes) << ", " << inputs.size() << " " << what << " inputs:\n"
                  << cmp.report() << "\n";
        EXPECT_EQ(cmp.nonFinite, 0u);
        EXPECT_EQ(cmp.failures, 0u) << cmp.report();
    }
};

TEST_P(TexgenGlsl, MatchesReferenceOnRandomInputs) {
    expectMatchesReference(randomInputs(0x7e59e4 + std::hash<std::string>{}(GetParam().name)), "random");
}

TEST_P(TexgenGlsl, MatchesReferenceOnAdversarialInputs) { expectMatchesReference(adversarialInputs(), "adversarial"); }

INSTANTIATE_TEST_SUITE_P(Modes, TexgenGlsl, ::testing::ValuesIn(modeCases()),
                         [](const ::testing::TestParamInfo<ModeCase>& info) { return info.param.name; });

// ---- hard cases, one behaviour each ----

class TexgenHardCases : public TexgenGlsl {
protected:
    ProbeResult runOne(const TexgenModes& m, const ProbeVertex& v) { return run(m, {{"one", v}}).at(0); }
};

const TexgenModes kSphere = modes(TexgenMode::SphereMap, TexgenMode::SphereMap, TexgenMode::None, TexgenMode::None);
const TexgenModes kReflection =
    modes(TexgenMode::ReflectionMap, TexgenMode::ReflectionMap, TexgenMode::ReflectionMap, TexgenMode::None);
const TexgenModes kNormal = modes(TexgenMode::NormalMap, TexgenMode::NormalMap, TexgenMode::NormalMap, TexgenMode::None);
const TexgenModes kObject =
    modes(TexgenMode::ObjectLinear, TexgenMode::ObjectLinear, TexgenMode::ObjectLinear, TexgenMode::ObjectLinear);
const TexgenModes kEye = modes(TexgenMode::EyeLinear, TexgenMode::EyeLinear, TexgenMode::EyeLinear, TexgenMode::EyeLinear);

TEST_F(TexgenHardCases, SphereMapReflectionExactlyStraightAheadTakesRimPointAlongPlusS) {
    // r = (0, 0, -1) exactly: m = 0 and rx = ry = 0, so no direction is left; the limit taken
    // is the rim point (1, 1/2) (every rim point stands for r = (0,0,-1)).
    for (glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(0.6f, 0.8f, 0), glm::vec3(0, -2, 0)}) {
        const ProbeResult r = runOne(kSphere, withEyeAndNormal({0, 0, -5, 1}, n));
        EXPECT_EQ(r.generated.x, 1.0f);
        EXPECT_EQ(r.generated.y, 0.5f);
    }
}

TEST_F(TexgenHardCases, SphereMapReflectionNearlyStraightAheadStaysOnTheRim) {
    // As r -> (0,0,-1), (s,t) tends to the rim |(s,t) - 1/2| = 1/2 (GL divides by m -> 0 there).
    const auto inputs = sphereLimitInputs();
    const auto out = run(kSphere, inputs);
    for (size_t i = 0; i < inputs.size(); ++i) {
        const glm::vec2 st(out[i].generated);
        ASSERT_TRUE(std::isfinite(st.x) && std::isfinite(st.y)) << inputs[i].name;
        EXPECT_GE(st.x, 0.0f) << inputs[i].name;
        EXPECT_LE(st.x, 1.0f) << inputs[i].name;
        EXPECT_GE(st.y, 0.0f) << inputs[i].name;
        EXPECT_LE(st.y, 1.0f) << inputs[i].name;
        // eps up to 1e-2 tilts r by up to 0.02 rad: radius sqrt((1 - rz)/8) >= 0.49997.
        EXPECT_NEAR(glm::length(st - glm::vec2(0.5f)), 0.5f, 1e-4f) << inputs[i].name;
    }
    // Where the direction (rx, ry) is still resolved in float (eps >= 1e-3), it is the reference's.
    for (float phi : {0.0f, 0.7f, 2.0f, 4.5f}) {
        const ProbeVertex v = nearlyStraightAhead(1e-3f, phi);
        const glm::dvec4 ref = texgen::generate(kSphere, referencePlanes(v), referenceVertex(v));
        const ProbeResult r = runOne(kSphere, v);
        EXPECT_NEAR(r.generated.x, ref.x, 1e-3) << "phi " << phi;
        EXPECT_NEAR(r.generated.y, ref.y, 1e-3) << "phi " << phi;
        EXPECT_NEAR(r.generated.x, 0.5 + 0.5 * std::cos(phi), 2e-3) << "phi " << phi;
        EXPECT_NEAR(r.generated.y, 0.5 + 0.5 * std::sin(phi), 2e-3) << "phi " << phi;
    }
}

TEST_F(TexgenHardCases, ZeroNormalFallsBackToFacingTheEye) {
    for (glm::vec3 n : {glm::vec3(0), glm::vec3(-0.0f)}) {
        const ProbeVertex v = withEyeAndNormal({0.3f, -0.2f, -4, 1}, n);
        EXPECT_EQ(glm::vec3(runOne(kNormal, v).generated), glm::vec3(0, 0, 1));
        // The reflection then mirrors u in the z = 0 plane: (ux, uy, -uz).
        const glm::vec3 u = glm::vec3(texgen::eyeDirection(glm::dvec4(v.eyePosition)));
        const glm::vec3 r(runOne(kReflection, v).generated);
        EXPECT_NEAR(r.x, u.x, 1e-6);
        EXPECT_NEAR(r.y, u.y, 1e-6);
        EXPECT_NEAR(r.z, -u.z, 1e-6);
    }
}

TEST_F(TexgenHardCases, DenormalNormalFallsBackLikeZero) {
    // A normal made only of float denormals has no usable direction on a device that flushes
    // denormals; safeNormalize compares with FLT_MIN so every device (lavapipe keeps
    // denormals) takes the fallback (0,0,1) (common_math.glsl).
    for (glm::vec3 n : {glm::vec3(kDenormal, 0, 0), glm::vec3(kDenormal, -kDenormal, 3 * kDenormal)})
        EXPECT_EQ(glm::vec3(runOne(kNormal, withEyeAndNormal({1, 2, -4, 1}, n)).generated), glm::vec3(0, 0, 1));
}

TEST_F(TexgenHardCases, TinyAndHugeNormalsKeepTheirDirection) {
    // Scaling by the largest component before normalising keeps 1e-37 and 3e38 normalisable.
    for (glm::vec3 n : {glm::vec3(1e-37f, 2e-37f, -1e-37f), glm::vec3(1e37f, 1e38f, -3e38f), glm::vec3(kInf, 0, 0)}) {
        const glm::vec3 got(runOne(kNormal, withEyeAndNormal({1, 2, -4, 1}, n)).generated);
        const glm::dvec3 want = texgen::unitNormal(glm::dvec3(n));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], kUnitAbsolute) << "component " << c;
    }
    // An infinite normal has no direction: the fallback.
    EXPECT_EQ(glm::vec3(runOne(kNormal, withEyeAndNormal({1, 2, -4, 1}, {kInf, 0, 0})).generated), glm::vec3(0, 0, 1));
}

TEST_F(TexgenHardCases, NanNormalFallsBackLikeZero) {
    // A NaN component has no direction, whichever component it is and whatever the others are:
    // safeNormalize tests the largest component's exponent bits, which are all ones for NaN as
    // for Inf (common_math.glsl), so the result is the fallback (0,0,1), never NaN.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (glm::vec3 n : {glm::vec3(nan, 0, 0), glm::vec3(0.3f, nan, -0.5f), glm::vec3(1e-37f, 0, -nan), glm::vec3(nan)})
        EXPECT_EQ(glm::vec3(runOne(kNormal, withEyeAndNormal({1, 2, -4, 1}, n)).generated), glm::vec3(0, 0, 1));
}

TEST_F(TexgenHardCases, NonNormalisedNormalsGiveTheUnitNormalsResult) {
    // GL normalises n' (GL_NORMALIZE); a scaled normal must give the same coordinates.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<Named> unit, scaled;
    for (int i = 0; i < 1000; ++i) {
        const glm::vec4 eye(u(rng) * 5, u(rng) * 5, -3 + u(rng), 1);
        const glm::vec3 n = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 0.01f));
        const float scale = std::pow(10.0f, 4.0f * u(rng));
        unit.push_back({"unit", withEyeAndNormal(eye, n)});
        scaled.push_back({"scaled by " + std::to_string(scale), withEyeAndNormal(eye, n * scale)});
    }
    for (const TexgenModes& m : {kSphere, kReflection, kNormal}) {
        const auto a = run(m, unit), b = run(m, scaled);
        for (size_t i = 0; i < a.size(); ++i)
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(a[i].generated[c], b[i].generated[c], 2 * kUnitAbsolute) << scaled[i].name << " " << describe(m);
    }
}

TEST_F(TexgenHardCases, VertexAtTheEyeLooksDownMinusZ) {
    // |e| = 0: u is taken as the view direction (0,0,-1); with n = (0,0,1), r = (0,0,1) and the
    // sphere map gives the disc centre.
    for (glm::vec4 e : {glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 0, 0), glm::vec4(kDenormal, 0, 0, 1)}) {
        const ProbeVertex v = withEyeAndNormal(e, {0, 0, 1});
        EXPECT_EQ(glm::vec3(runOne(kReflection, v).generated), glm::vec3(0, 0, 1));
        const ProbeResult s = runOne(kSphere, v);
        EXPECT_EQ(s.generated.x, 0.5f);
        EXPECT_EQ(s.generated.y, 0.5f);
    }
    // Close to the eye but not at it, the direction is kept.
    const glm::vec3 r(runOne(kReflection, withEyeAndNormal({1e-30f, 0, 0, 1}, {0, 0, 1})).generated);
    EXPECT_EQ(r, glm::vec3(1, 0, 0));
}

TEST_F(TexgenHardCases, ProjectiveDivideStaysFiniteAsQGoesToZero) {
    // q -> 0 after the texture matrix: q is held at +-1e-20 (sign kept, +0 and -0 positive) and
    // s/q, t/q clamped to +-1e6, so the lookup stays finite (GL divides by zero).
    struct Case {
        float q;
        glm::vec2 expect;
    };
    // baseVertex with NotGenerated: (s,t) = (0.25, 0.75).
    for (Case c : {Case{0.0f, {1e6f, 1e6f}}, Case{-0.0f, {1e6f, 1e6f}}, Case{-1e-25f, {-1e6f, -1e6f}}, Case{1e-7f, {1e6f, 1e6f}},
                   Case{0.5f, {0.5f, 1.5f}}}) {
        ProbeVertex v = baseVertex();
        for (int col = 0; col < 4; ++col) v.textureMatrix[col][3] = 0.0f;
        v.textureMatrix[3][3] = c.q;
        const ProbeResult r = runOne(modes(TexgenMode::None, TexgenMode::None, TexgenMode::None, TexgenMode::None), v);
        EXPECT_EQ(r.transformed.w, c.q);
        EXPECT_FLOAT_EQ(r.projected.x, c.expect.x) << "q " << c.q;
        EXPECT_FLOAT_EQ(r.projected.y, c.expect.y) << "q " << c.q;
    }
    // Zero numerator and zero q: 0 / 1e-20 = 0, not NaN.
    ProbeVertex v = baseVertex();
    v.textureMatrix = glm::mat4(0.0f);
    const ProbeResult r = runOne(modes(TexgenMode::None, TexgenMode::None, TexgenMode::None, TexgenMode::None), v);
    EXPECT_EQ(glm::vec2(r.projected), glm::vec2(0.0f));
}

TEST_F(TexgenHardCases, CubeLookupDirectionFollowsTheSignOfQ) {
    // GL samples a cube map in direction (s,t,r)/q: a negative q reverses it (Mesa's fixed
    // function does; checked against OSMesa in ReflectionMapCubeNegativeQ). q = 0 keeps (s,t,r).
    for (float q : {1.0f, 0.25f, 0.0f, -0.0f, -1e-30f, -3.0f}) {
        ProbeVertex v = baseVertex();
        v.textureMatrix[3][3] = q;    // q = q33 * 1, (s,t,r) = TEXCOORD_0's (0.25, 0.75) and r = 0
        v.textureMatrix[3][2] = 0.5f; // r = 0.5
        const ProbeResult r = runOne(modes(TexgenMode::None, TexgenMode::None, TexgenMode::None, TexgenMode::None), v);
        const glm::vec3 want = q < 0.0f ? -glm::vec3(0.25f, 0.75f, 0.5f) : glm::vec3(0.25f, 0.75f, 0.5f);
        EXPECT_EQ(glm::vec3(r.cubeDirection), want) << "q " << q;
    }
}

TEST_F(TexgenHardCases, HugePlaneCoefficientsStayFiniteAndRelativelyExact) {
    ProbeVertex v = baseVertex();
    v.objectPosition = {1e5f, -1e5f, 3e4f, 1};
    v.eyePosition = {-1e5f, 2e5f, -1e5f, 1};
    for (auto& p : v.planes) p = {1e30f, -1e30f, 3e29f, 1e30f};
    for (const TexgenModes& m : {kObject, kEye}) {
        const ProbeResult r = runOne(m, v);
        const glm::dvec4 ref = texgen::generate(m, referencePlanes(v), referenceVertex(v));
        for (int c = 0; c < 4; ++c) {
            ASSERT_TRUE(std::isfinite(r.generated[c]));
            EXPECT_LE(std::fabs(r.generated[c] - ref[c]), kLinearRelative * std::fabs(ref[c]) * 2) << describe(m);
        }
        // The divide clamps the 1e35-sized quotient: s/q with q = 1e35 too is about 1.
        EXPECT_TRUE(std::isfinite(r.projected.x) && std::isfinite(r.projected.y));
    }
}

TEST_F(TexgenHardCases, EyeLinearFarFromOriginKeepsPrecisionNearTheCamera) {
    // Geometry and camera 1e5 units from the world origin, a world-fixed eye plane
    // s = x_world - 1e5. The renderer composes modelView in double and transforms the plane
    // p V^-1 in double (render/material_bindings.cpp), so the shader only sees small eye-space numbers: s is
    // exact to ~1e-6 of the local size. A float32 world-space evaluation would lose 1e5 * 6e-8
    // = 0.006 (an ulp at 1e5 is 0.0078).
    const glm::dvec3 cameraPos(1e5 + 0.25, -2e5 + 0.5, 3e5 + 4.0);
    const glm::dmat4 view = glm::lookAt(cameraPos, cameraPos + glm::dvec3(0.1, -0.2, -4.0), glm::dvec3(0, 1, 0));
    const glm::dmat4 model = glm::translate(glm::dmat4(1), glm::dvec3(1e5, -2e5, 3e5));
    const glm::dmat4 modelView = view * model;
    const glm::dvec4 worldPlane(1, 0, 0, -1e5);
    const glm::dvec4 eyePlane = texgen::eyePlane(worldPlane, view); // eyePlaneSpace "world"
    std::vector<Named> inputs;
    std::vector<double> exact;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const glm::mat4 mvFloat(modelView);
    for (int i = 0; i < 1000; ++i) {
        const glm::vec4 obj(float(u(rng)), float(u(rng)), float(u(rng)), 1.0f);
        ProbeVertex v = baseVertex();
        v.objectPosition = obj;
        v.eyePosition = mvFloat * obj; // as mesh.vert does, in float
        for (auto& p : v.planes) p = glm::vec4(eyePlane);
        inputs.push_back({"point " + std::to_string(i), v});
        exact.push_back(glm::dot(worldPlane, model * glm::dvec4(obj)));
    }
    const auto out = run(kEye, inputs);
    double worst = 0;
    for (size_t i = 0; i < out.size(); ++i) worst = std::max(worst, std::fabs(out[i].generated.x - exact[i]));
    std::cout << "[texgen accuracy] eye-linear 1e5 from the origin: worst |s - s_exact| = " << worst << "\n";
    EXPECT_LT(worst, 2e-5);
}

TEST_F(TexgenHardCases, EyeLinearWorldPlaneFarFromOriginThroughTheRenderer) {
    // The renderer's own path: a world-fixed eye plane (eyePlaneSpace "world", p V^-1 formed by
    // MaterialBindings from the scene's camera) on a quad and camera 1e5 from the origin. The plane
    // s = x_world - 1e5 + 0.3 runs -0.2..0.8 across the quad (its offset -99999.7 is not a float:
    // formed in float32 the plane would be off by up to half an ulp of 1e5, 0.004 in s, far
    // beyond the bound; a plane like -99999.5 would hide that); the texture is a float ramp whose
    // texel i holds (i + 0.5) / W, so LINEAR filtering returns s itself and the red channel
    // (REPLACE, legacy colour, float target) reads s back. Reference: the pixel ray meets the
    // quad (tests/effects/grid_reference.h), s from its exact world x. Bound: the filter's
    // weights (8 fractional bits in lavapipe: 1/256 of a texel, 1/(256 W) in s) plus float
    // rounding of s (1e-5); a float32 world-space evaluation would be off by an ulp of 1e5,
    // 0.0078, and the plane formed without V^-1 by 1e5.
    constexpr uint32_t kRamp = 256, kImage = 96;
    scene::Material m;
    m.unlit = true;
    scene::TexgenExtension tg;
    tg.coords[0] = {TexgenMode::EyeLinear, glm::dvec4(1, 0, 0, -1e5 + 0.3)};
    tg.coords[1] = {TexgenMode::EyeLinear, glm::dvec4(0, 0, 0, 0.5)};
    tg.eyePlaneSpace = scene::EyePlaneSpace::World;
    tg.combine = scene::Combine::Replace;
    tg.source.kind = scene::TextureSourceKind::Texture2D;
    tg.source.texture = 0;
    m.texgen = tg;
    scene::Scene s = singlePrimitiveScene(grid(4), m);
    scene::Image ramp;
    ramp.width = kRamp;
    ramp.height = 1;
    for (uint32_t i = 0; i < kRamp; ++i) ramp.rgba32f.insert(ramp.rgba32f.end(), {(i + 0.5f) / kRamp, 0.5f, 0.0f, 1.0f});
    s.images.push_back(ramp);
    s.samplers.push_back({9729, 9729, 33071, 33071}); // LINEAR, LINEAR (level 0), clamp
    s.textures.push_back({0, 0});
    const glm::vec3 far(1e5f, -2e5f, 3e5f); // exact in float
    s.instances[0].world = glm::translate(glm::mat4(1), far);
    s.cameras[0].world = glm::translate(glm::mat4(1), far + glm::vec3(0, 0, 2));
    s.cameras[0].type = scene::Camera::Type::Perspective;
    s.boundsMin += far;
    s.boundsMax += far;
    RenderSettings settings;
    settings.width = settings.height = kImage;
    settings.color = ColorMode::Legacy;
    settings.floatTarget = true;
    const Rendered r = render(s, settings);
    const double rampEdge = 0.5 / kRamp; // clamp-to-edge flattens the ramp beyond the outer texel centres
    auto shade = [&](const GridPoint& g) -> ColorRange {
        const double sv = std::clamp(g.uv.x - 0.2, rampEdge, 1.0 - rampEdge); // x_world - 1e5 + 0.5 = u
        return glm::dvec3(sv, 0.5, 0.0);
    };
    const double bound = 1.0 / (256.0 * kRamp) + 1e-5;
    const IntervalCheck check = checkAgainstGrid(r.floatImage, s, 4, 1.5 / kImage, shade, [&](double, double) { return bound; });
    std::cout << "[texgen accuracy] eye-linear world plane 1e5 from the origin, through the renderer: " << check.describe()
              << "\n";
    EXPECT_GT(check.checked, 2000u);
    EXPECT_TRUE(check.passed()) << check.describe();
}

TEST_F(TexgenHardCases, HandDerivedGl21AnswersForTheEyeDirectionReflectionWAndOrthographicViews) {
    // GL 2.1 2.12.4 worked by hand. u is the unit vector from the eye to the vertex (the point
    // (xe, ye, ze) / we), r = u - 2 n'(n'.u), m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2).
    struct Case {
        const char* what;
        glm::vec4 eye;
        glm::vec3 normal;
        glm::dvec3 r;  // REFLECTION_MAP (s, t, r)
        glm::dvec2 st; // SPHERE_MAP (s, t)
    };
    const double k650 = std::sqrt(650.0);
    const double h = std::sqrt(0.5), mOrtho = 2.0 * std::sqrt(0.5 + (1.0 + h) * (1.0 + h));
    const Case cases[] = {
        // e = (3, 4, -12): u = (3, 4, -12) / 13; n = +z: r = (3, 4, 12) / 13, m = 2 sqrt(650) / 13.
        {"u = (3,4,-12)/13, n = +z",
         {3, 4, -12, 1},
         {0, 0, 1},
         {3 / 13.0, 4 / 13.0, 12 / 13.0},
         {0.5 + 3 / (2 * k650), 0.5 + 4 / (2 * k650)}},
        // The same point with w = 2 and w = -2: the direction is that of (x, y, z) / w.
        {"w = 2", {6, 8, -24, 2}, {0, 0, 1}, {3 / 13.0, 4 / 13.0, 12 / 13.0}, {0.5 + 3 / (2 * k650), 0.5 + 4 / (2 * k650)}},
        {"w = -2", {-6, -8, 24, -2}, {0, 0, 1}, {3 / 13.0, 4 / 13.0, 12 / 13.0}, {0.5 + 3 / (2 * k650), 0.5 + 4 / (2 * k650)}},
        // Straight ahead, n = (0, 0.6, 0.8): n.u = -0.8, r = (0, 0.96, 0.28), m = 3.2: (s, t) = (0.5, 0.8).
        // (Inputs exact in float, so the double reference can be held to 1e-12.)
        {"u = -z, n = (0,0.6,0.8) given as (0,6,8)", {0, 0, -5, 1}, {0, 6, 8}, {0, 0.96, 0.28}, {0.5, 0.8}},
        // The same normal unnormalised (GL_NORMALIZE): the same answer.
        {"n = (0,3,4) unnormalised", {0, 0, -5, 1}, {0, 3, 4}, {0, 0.96, 0.28}, {0.5, 0.8}},
        // An orthographic view changes nothing in texgen (GL uses the eye position, not the
        // projection): a vertex off the axis, at (1, 0, -1), has u = (1, 0, -1)/sqrt 2, not -z;
        // n = +z: r = (1, 0, 1)/sqrt 2, m = 2 sqrt(1/2 + (1 + 1/sqrt 2)^2).
        {"off-axis vertex as an orthographic camera sees it", {1, 0, -1, 1}, {0, 0, 1}, {h, 0, h}, {0.5 + h / mOrtho, 0.5}},
        // Normal towards the viewer along u: r = -u.
        {"n = -u", {0, 3, -4, 1}, {0, -3, 4}, {0, -0.6, 0.8}, {0.5, 0.5 - 0.6 / (2 * std::sqrt(0.36 + 1.8 * 1.8))}},
    };
    for (const Case& c : cases) {
        const ProbeVertex v = withEyeAndNormal(c.eye, c.normal);
        // The CPU reference against the hand answer (double: 1e-12), then the GLSL (float: the bounds above).
        const glm::dvec4 refR = texgen::generate(kReflection, referencePlanes(v), referenceVertex(v));
        const glm::dvec4 refS = texgen::generate(kSphere, referencePlanes(v), referenceVertex(v));
        const glm::dvec3 u = texgen::eyeDirection(glm::dvec4(v.eyePosition));
        const glm::dvec3 p = glm::dvec3(c.eye) / double(c.eye.w);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(u[k], p[k] / glm::length(p), 1e-12) << c.what << ": eye direction " << k;
            EXPECT_NEAR(refR[k], c.r[k], 1e-12) << c.what << ": reference reflection " << k;
        }
        EXPECT_NEAR(refS.x, c.st.x, 1e-12) << c.what << ": reference sphere s";
        EXPECT_NEAR(refS.y, c.st.y, 1e-12) << c.what << ": reference sphere t";
        const ProbeResult gr = runOne(kReflection, v), gs = runOne(kSphere, v);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(gr.generated[k], c.r[k], kUnitAbsolute) << c.what << ": GLSL reflection " << k;
        EXPECT_NEAR(gs.generated.x, c.st.x, kUnitAbsolute) << c.what << ": GLSL sphere s";
        EXPECT_NEAR(gs.generated.y, c.st.y, kUnitAbsolute) << c.what << ": GLSL sphere t";
    }
}

// ---- the comparison itself can fail ----

TEST(TexgenComparison, FlagsResultsJustOutsideTheBoundAndPassesThoseInside) {
    // Results built from the reference and moved by 0.5x or 2x the bound of each output:
    // the first set must pass, the second must fail on every input.
    std::mt19937_64 rng(17);
    for (const ModeCase& mc : modeCases()) {
        if (mc.name == "NotGenerated") continue; // exact: no bound to scale
        std::vector<Named> inputs;
        for (int i = 0; i < 200; ++i) {
            ProbeVertex v = randomVertex(rng);
            v.textureMatrix = glm::mat4(1);
            inputs.push_back({"input " + std::to_string(i), v});
        }
        for (double factor : {0.5, 2.0}) {
            std::vector<ProbeResult> fake(inputs.size());
            for (size_t i = 0; i < inputs.size(); ++i) {
                const texgen::TexgenVertex v = referenceVertex(inputs[i].vertex);
                const texgen::TexgenPlanes planes = referencePlanes(inputs[i].vertex);
                const glm::dvec4 ref = texgen::generate(mc.modes, planes, v);
                glm::dvec4 moved = ref;
                for (int c = 0; c < 4; ++c)
                    moved[c] += factor * generatedBound(mc.modes.mode[size_t(c)], c, v, planes[size_t(c)]);
                fake[i].generated = glm::vec4(moved);
                fake[i].transformed = fake[i].generated;
                fake[i].projected = glm::vec4(glm::vec2(texgen::project(glm::dvec4(fake[i].transformed))), 0, 0);
                fake[i].cubeDirection = glm::vec4(glm::vec3(texgen::cubeDirection(glm::dvec4(fake[i].transformed))), 0);
            }
            const Comparison cmp = compare(mc.modes, inputs, fake);
            // (rounding the moved value to float changes it by under 0.15x the bound)
            if (factor < 1)
                EXPECT_EQ(cmp.failures, 0u) << mc.name << "\n" << cmp.report();
            else
                EXPECT_EQ(cmp.failures, inputs.size()) << mc.name << "\n" << cmp.report();
        }
    }
}

// ---- the reference itself ----

TEST(TexgenReference, EyePlaneIsPlaneTimesInverseModelview) {
    // GL 2.1 2.12.4: the stored eye plane p' = p M^-1 gives p' . (M x) = p . x for every x.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 200; ++i) {
        glm::dmat4 m = glm::rotate(glm::dmat4(1), 3.0 * u(rng), glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)) + 0.01));
        m = glm::translate(m, glm::dvec3(u(rng), u(rng), u(rng)) * 10.0);
        m = glm::scale(m, glm::dvec3(1.5 + u(rng), 1.5 + u(rng), 1.5 + u(rng)));
        const glm::dvec4 p(u(rng), u(rng), u(rng), u(rng));
        const glm::dvec4 x(u(rng), u(rng), u(rng), 1.0);
        EXPECT_NEAR(glm::dot(texgen::eyePlane(p, m), m * x), glm::dot(p, x), 1e-12);
    }
}

TEST(TexgenReference, NonInvertibleEyePlaneModelviewIsRejected) {
    glm::dmat4 m(1.0);
    m[2] = glm::dvec4(0.0); // z collapsed
    EXPECT_THROW(texgen::eyePlane({1, 0, 0, 0}, m), std::domain_error);
}

TEST(TexgenReference, SphereMapMatchesTheGlFormulaAwayFromTheLimit) {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 10000; ++i) {
        const glm::dvec3 r = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)) + glm::dvec3(0, 0, 0.001));
        const double m = 2.0 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1) * (r.z + 1));
        if (m < 1e-3) continue;
        const glm::dvec2 st = texgen::sphereMap(r);
        EXPECT_NEAR(st.x, r.x / m + 0.5, 1e-15);
        EXPECT_NEAR(st.y, r.y / m + 0.5, 1e-15);
    }
    EXPECT_EQ(texgen::sphereMap({0, 0, -1}), glm::dvec2(1.0, 0.5));
    EXPECT_EQ(texgen::sphereMap({0, 0, 1}), glm::dvec2(0.5, 0.5));
}

} // namespace
} // namespace obscura::test
