#pragma once
// Reads glTF accessors of every component type glTF allows (normalized or not, strided or
// tightly packed, sparse or dense) into float or index arrays, with every range checked
// against its buffer view and buffer.
#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace obscura::scene {

// Returns count * components floats. Normalized integers map to [0,1] or [-1,1] as glTF
// says; other integers convert to their value. `what` names the attribute for errors.
std::vector<float> readAccessorFloats(const tinygltf::Model& model, int accessor, int components, const std::string& what);
// Index data (unsigned byte, short or int); values are not checked against a vertex count.
std::vector<uint32_t> readAccessorIndices(const tinygltf::Model& model, int accessor, const std::string& what);
// Bytes of one component of a glTF componentType (1, 2 or 4); 0 for an unknown type.
int componentSize(int componentType);
// Components of a glTF accessor type (TINYGLTF_TYPE_*): 1 SCALAR, 2..4 VECn, 4, 9, 16 MATn;
// 0 for an unknown type.
int typeComponents(int type);

// Number of components of the accessor's type (1 SCALAR .. 16 MAT4); throws if unknown.
int accessorComponents(const tinygltf::Model& model, int accessor, const std::string& what);

} // namespace obscura::scene
