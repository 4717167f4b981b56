#pragma once
// OpenGL 2.1's texture-coordinate generation modes (glTexGen), as OBSCURA_texgen names them.

namespace obscura::scene {

enum class TexgenMode { None, ObjectLinear, EyeLinear, SphereMap, ReflectionMap, NormalMap };
const char* toString(TexgenMode mode);

} // namespace obscura::scene
