#pragma once
// The contouring stripes' own settings (OBSCURA_environment.stripes; scene/maps/contour_stripes.cpp).

namespace obscura::scene {

struct ContourStripesSettings {
    float width = 0.5f; // the black stripe's share of the period
};

} // namespace obscura::scene
