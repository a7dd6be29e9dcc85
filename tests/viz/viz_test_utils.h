#pragma once
// Small builders shared by the viz tests.

#include "dem/engine/dem_system.h"
#include "dem/specimen/specimen.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace hotpress::viz::testing
{
  /// A fresh, empty directory under the build tree for one test (each test
  /// its own name: CTest runs them in parallel processes).
  inline std::string scratch_dir(const std::string &name)
  {
    namespace fs = std::filesystem;
    const fs::path d = fs::path(HOTPRESS_BINARY_DIR) / "tests" / "viz" / "scratch" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d.string();
  }

  /// The shipped small specimen (1751 particles in a 29 um die), loaded and
  /// pressed for a few steps so that contacts carry forces.
  inline std::unique_ptr<dem::DemSystem> small_pressed_system(const double temperature_K = 293.15,
                                                              const unsigned steps = 20)
  {
    const dem::Specimen s =
      dem::read_specimen(std::string(HOTPRESS_SOURCE_DIR) + "/inputs/specimens/small.csv");
    dem::DemParameters p;
    p.integration.threads = 1;
    auto sys = std::make_unique<dem::DemSystem>(s, material::PowderMaterial{}, p);
    const double dt = sys->stable_time_step();
    for (unsigned k = 0; k < steps; ++k)
      {
        // after the first neighbour build: DemSystem allocates its sintering
        // state in set_temperature() only for the contacts it has then
        if (k == 1)
          sys->set_temperature(temperature_K);
        sys->walls().v_top = -2e-9 / dt; // the upper punch moves down 2 nm a step
        sys->step(dt);
      }
    return sys;
  }

  /// The first eight bytes of every PNG file.
  inline bool has_png_signature(const std::string &file)
  {
    std::FILE *f = std::fopen(file.c_str(), "rb");
    if (!f)
      return false;
    unsigned char b[8] = {};
    const bool    read = std::fread(b, 1, 8, f) == 8;
    std::fclose(f);
    const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    return read && std::equal(b, b + 8, sig);
  }
} // namespace hotpress::viz::testing
