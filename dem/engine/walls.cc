// The prescribed motion of the punch faces over a step.
//
// This file is compiled with -ffp-contract=off (dem/CMakeLists.txt): the
// update z + v dt rounds the product v dt and then the sum, as it did when
// the callers (compiled without -march=native) advanced the faces
// themselves. A fused multiply-add would round once and change the runs'
// histories in the last bit.

#include "dem/engine/walls.h"

namespace hotpress::dem
{
  void DieWalls::advance(const double dt)
  {
    z_bottom += v_bottom * dt;
    z_top += v_top * dt;
  }
} // namespace hotpress::dem
