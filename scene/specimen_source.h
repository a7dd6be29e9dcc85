#pragma once
// Where a run's particles come from (subsection Specimen): a specimen file,
// a freshly generated specimen, or the analytic two- and one-particle set-ups.

#include "scene/scene.h"
#include "dem/specimen/specimen.h"

namespace hotpress::scene
{
  /// The specimen of the scene (radii at the room temperature). Generation
  /// reports progress on stdout unless @p quiet. Throws std::runtime_error.
  dem::Specimen make_specimen(const Scene &scene, bool quiet, dem::GeneratorReport *report = nullptr);
} // namespace hotpress::scene
