#version 460
// One mip level of a generated map from the level above: each texel is the bilinear tap of the
// level above at the texel's centre, what a linear vkCmdBlitImage or glGenerateMipmap gives
// (the mean of the 2x2 texels it covers where the size halves; a dimension of 1 stays 1).
#extension GL_GOOGLE_include_directive : require
#include "map_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = BINDING_MIP_SOURCE) uniform sampler2DArray sourceLevel;
layout(set = 0, binding = BINDING_MIP_TARGET, MAP_FORMAT) uniform writeonly image2DArray targetLevel;

void main() {
    const ivec3 size = imageSize(targetLevel);
    const ivec3 texel = ivec3(gl_GlobalInvocationID);
    if (texel.x >= size.x || texel.y >= size.y) return;
    const vec2 centre = (vec2(texel.xy) + 0.5) / vec2(size.xy);
    imageStore(targetLevel, texel, textureLod(sourceLevel, vec3(centre, float(texel.z)), 0.0));
}
