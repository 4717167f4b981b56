#version 460
// Stripe texture for contouring: N x 1, white with one black stripe where (i + 1/2)/N < w,
// each texel the average of k sub-positions (docs/scene-format.md, OBSCURA_environment.stripes).
#extension GL_GOOGLE_include_directive : require
#include "map_common.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = BINDING_MAP_OUTPUT, MAP_FORMAT) uniform writeonly image2D outputMap;
layout(push_constant, std430) uniform Push { ContourStripesParams params; };

void main() {
    const int N = params.sizes.x, k = MAP_SAMPLES;
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(N)) return;
    float white = 0.0;
    for (int a = 0; a < k; ++a) white += ((float(i) + (float(a) + 0.5) / float(k)) / float(N) < params.stripeWidth.x) ? 0.0 : 1.0;
    white /= float(k);
    imageStore(outputMap, ivec2(i, 0), vec4(vec3(white), 1.0));
}
