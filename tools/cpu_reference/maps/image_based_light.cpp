// The pbr lighting mode's filtered maps have no texel twin GL could be given: their truth is the
// BRDF integrated over the environment (pbr_reference.h), which tests/lighting compares with.
#include "map_reference.h"

namespace obscura::reference {

const MapReference kSpecularEnvironmentReference = {.without = "belongs to the pbr lighting mode, which GL does not draw"};
const MapReference kIrradianceReference = {.without = "belongs to the pbr lighting mode, which GL does not draw"};
const MapReference kBrdfTableReference = {.without = "belongs to the pbr lighting mode, which GL does not draw"};

} // namespace obscura::reference
