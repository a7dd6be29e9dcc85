#include "scene/specimen_source.h"

#include <cstdio>

namespace hotpress::scene
{
  dem::Specimen make_specimen(const Scene &scene, const bool quiet, dem::GeneratorReport *report)
  {
    const auto &sp = scene.specimen;
    const auto &m  = scene.powder.material;
    switch (sp.source)
      {
        case SpecimenSource::file: return dem::read_specimen(sp.file);
        case SpecimenSource::generate:
          {
            dem::GeneratorParameters g = sp.generation;
            g.seed                     = scene.run.seed;
            return dem::generate_specimen(
              g, sp.size_distribution(), m, scene.dem.dem, report,
              [quiet](const std::string &phase, double f) {
                if (!quiet)
                  std::printf("  generating specimen: %-12s %5.1f %%\n", phase.c_str(), 100 * f),
                    std::fflush(stdout);
              });
          }
        case SpecimenSource::two_particles:
          {
            // two equal spheres on the x axis, overlapping by 'initial overlap' at
            // the temperature the run starts at (radii grow with T from r0)
            const auto  &s = scene.process.schedule;
            const double T0 = s.kind == coupling::ScheduleKind::isothermal ? s.isothermal_temperature
                                                                : s.room_temperature;
            const double r0 = 0.5 * sp.particle_diameter;
            const double r  = r0 * m.radius_scale(T0);
            const double d  = 2.0 * r - sp.initial_overlap;
            dem::Specimen out;
            out.x = {-0.5 * d, 0.5 * d}, out.y = {0.0, 0.0}, out.z = {0.0, 0.0};
            out.radius = {r0, r0};
            out.provenance.push_back("two equal spheres, diameter " +
                                     std::to_string(sp.particle_diameter * 1e6) + " um, overlap " +
                                     std::to_string(sp.initial_overlap * 1e6) + " um");
            return out;
          }
        case SpecimenSource::single_particle:
          {
            dem::Specimen out;
            out.x = {0.0}, out.y = {0.0}, out.z = {0.0};
            out.radius = {0.5 * sp.particle_diameter};
            out.provenance.push_back("one sphere");
            return out;
          }
      }
    throw std::logic_error("specimen source");
  }
} // namespace hotpress::scene
