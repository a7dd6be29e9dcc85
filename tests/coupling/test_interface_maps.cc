// Unit tests of the interface maps (coupling/interface_maps.h): the wall-load
// accumulator against hand-computed time averages, the load map to the real
// compact's scale, the prescribed loads of tooling-only runs, the interface
// balance, the bore strain interpolation between exchanges, and the three
// rigid bore models.

#include "coupling/interface_maps.h"

#include "fem/graphite_properties.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hotpress::coupling
{
  namespace
  {
    dem::DieWalls walls(const double R)
    {
      dem::DieWalls w;
      w.radius = R;
      return w;
    }
    dem::WallReactions reactions(const double F_die, const double F_fric, const double F_top)
    {
      dem::WallReactions r;
      r.normal_force[dem::die_wall]  = F_die;
      r.normal_force[dem::top_punch] = F_top;
      r.die_axial_friction           = F_fric;
      return r;
    }
  } // namespace

  TEST(InterfaceMaps, BandAreaAndDieRadius)
  {
    EXPECT_DOUBLE_EQ(band_area(2.0, 3.0), 12.0 * M_PI);
    EXPECT_DOUBLE_EQ(die_radius(10e-6, 0.01), 10.1e-6);
    EXPECT_EQ(die_radius(10e-6, 0.0), 10e-6);
  }

  TEST(InterfaceMaps, AccumulatorGivesTimeAveragedWallStresses)
  {
    const double R = 1e-3, H = 2e-3;
    const double band = 2.0 * M_PI * R * H, face = M_PI * R * R;
    WallLoadAccumulator a;
    // two steps of different length and load: the averages weight them by dt
    a.add(walls(R), reactions(band * 10e6, band * 1e6, face * 30e6), H, 1e-3);
    a.add(walls(R), reactions(band * 40e6, band * 4e6, face * 60e6), H, 2e-3);
    EXPECT_DOUBLE_EQ(a.time, 3e-3);
    const PowderLoads l = powder_loads(a, 500.0, 5e-3, H, H);
    EXPECT_NEAR(l.radial_stress, (10e6 * 1e-3 + 40e6 * 2e-3) / 3e-3, 1e-6);
    EXPECT_NEAR(l.wall_shear_stress, (1e6 * 1e-3 + 4e6 * 2e-3) / 3e-3, 1e-7);
    EXPECT_NEAR(l.axial_stress, (30e6 * 1e-3 + 60e6 * 2e-3) / 3e-3, 1e-6);
    EXPECT_DOUBLE_EQ(l.temperature, 500.0);
    a.reset();
    EXPECT_EQ(a.time, 0.0);
    EXPECT_EQ(a.radial, 0.0);
  }

  TEST(InterfaceMaps, EmptyIntervalGivesNoStress)
  {
    const PowderLoads l = powder_loads(WallLoadAccumulator{}, 400.0, 5e-3, 1e-4, 1e-4);
    EXPECT_EQ(l.radial_stress, 0.0);
    EXPECT_EQ(l.wall_shear_stress, 0.0);
    EXPECT_EQ(l.axial_stress, 0.0);
  }

  TEST(InterfaceMaps, LoadsActOnTheRealCompactScaledByTheDemShrinkage)
  {
    // H_real = H_real0 H / H0: the real 5 mm compact shrinks as the DEM specimen does
    EXPECT_DOUBLE_EQ(real_compact_height(5e-3, 90e-6, 100e-6), 5e-3 * (90e-6 / 100e-6));
    EXPECT_DOUBLE_EQ(powder_loads(WallLoadAccumulator{}, 300.0, 5e-3, 80e-6, 100e-6).compact_height, 4e-3);
    // before the specimen has a height, the real compact keeps its own
    EXPECT_DOUBLE_EQ(real_compact_height(5e-3, 0.0, 100e-6), 5e-3);
  }

  TEST(InterfaceMaps, PrescribedLoadsOfToolingOnlyRuns)
  {
    const PowderLoads l = prescribed_powder_loads(1000.0, 30e6, 0.5, 0.2, 5e-3);
    EXPECT_DOUBLE_EQ(l.axial_stress, 30e6);
    EXPECT_DOUBLE_EQ(l.radial_stress, 15e6);    // K0 p
    EXPECT_DOUBLE_EQ(l.wall_shear_stress, 3e6); // mu K0 p
    EXPECT_DOUBLE_EQ(l.compact_height, 5e-3);
    EXPECT_DOUBLE_EQ(l.temperature, 1000.0);
  }

  TEST(InterfaceMaps, InterfaceBalanceError)
  {
    PowderLoads l;
    l.radial_stress = 10e6;
    ToolingState ts;
    EXPECT_EQ(interface_balance_error(l, ts), 0.0); // no band
    ts.band_area              = 1e-4;
    ts.interface_radial_force = 1010.0; // expected 1000 N
    EXPECT_NEAR(interface_balance_error(l, ts), 0.01, 1e-12);
    l.radial_stress = 0.0; // nothing expected: the absolute force
    EXPECT_DOUBLE_EQ(interface_balance_error(l, ts), 1010.0);
  }

  TEST(InterfaceMaps, BoreStrainIsInterpolatedBetweenExchangesAndHeldOutside)
  {
    const BoreStrainInterpolation b{10.0, 1e-3, 40.0, 4e-3};
    EXPECT_DOUBLE_EQ(b.at(10.0), 1e-3);
    EXPECT_DOUBLE_EQ(b.at(20.0), 2e-3);
    EXPECT_DOUBLE_EQ(b.at(40.0), 4e-3);
    EXPECT_DOUBLE_EQ(b.at(5.0), 1e-3);  // held before t0
    EXPECT_DOUBLE_EQ(b.at(99.0), 4e-3); // and after t1
    const BoreStrainInterpolation degenerate{10.0, 1e-3, 10.0, 5e-3};
    EXPECT_DOUBLE_EQ(degenerate.at(10.0), 5e-3);
  }

  TEST(InterfaceMaps, RigidBoreModels)
  {
    const fem::GraphiteProperties g; // mean CTE 1.2e-6 at 20 degC .. 4.7e-6 at 1400 degC
    const double T = 1000.0;
    const RigidDieBore graphite(RigidBoreExpansion::graphite, g, 3e-6, 293.15);
    const RigidDieBore constant(RigidBoreExpansion::constant, g, 3e-6, 293.15);
    const RigidDieBore none(RigidBoreExpansion::none, g, 3e-6, 293.15);
    EXPECT_DOUBLE_EQ(graphite.strain(T), g.alpha_mean(T) * (T - g.reference_temperature));
    EXPECT_DOUBLE_EQ(graphite.strain(T), graphite_free_strain(g, T));
    EXPECT_GT(graphite.strain(T), 0.0);
    EXPECT_DOUBLE_EQ(constant.strain(T), 3e-6 * (T - 293.15));
    EXPECT_EQ(none.strain(T), 0.0);
    EXPECT_EQ(die_radius(29e-6, none.strain(T)), 29e-6);
    // at the reference temperature the graphite bore is where it was made
    EXPECT_NEAR(graphite.strain(g.reference_temperature), 0.0, 1e-15);
  }
} // namespace hotpress::coupling
