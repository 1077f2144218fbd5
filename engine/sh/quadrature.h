// Gauss-Legendre nodes and weights on [-1, 1]: with a uniform azimuth grid, a product rule that
// integrates band-limited functions on the sphere exactly (up to rounding).
#pragma once

#include <vector>

namespace phantom::sh {

struct GaussLegendre {
    std::vector<double> nodes;
    std::vector<double> weights;
};

// n points: exact for polynomials of degree up to 2 n - 1.
GaussLegendre gaussLegendre(int n);

}  // namespace phantom::sh
