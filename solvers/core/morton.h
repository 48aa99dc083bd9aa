// Z-order (Morton) codes of integer cell coordinates (Ihmsen et al. 2011, CGF 30(1), Sec. 4).
// Cells close in 3D get close codes, so particles sorted by the code of their cell lie close in
// memory and the neighbour loops touch few cache lines.
#pragma once

#include <cstdint>

namespace wake {

// Interleaves the low 21 bits of x, y, z as ...z1y1x1z0y0x0. Coordinates must be < 2^21.
std::uint64_t mortonCode(std::uint32_t x, std::uint32_t y, std::uint32_t z);

}  // namespace wake
