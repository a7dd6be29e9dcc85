// scene::load_scene directly (tests/app/test_cli.cc checks the same layer as
// a user meets it, through the command): process-engineer units become SI,
// the values one subsection gives another arrive where they are needed
// (link_sections), --set overrides go through the same validation as the
// file, and the powder's derived values follow the scene's inputs.

#include "scene/scene.h"

#include "material/niai_material.h"
#include "material/powder_material.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using namespace hotpress;

namespace
{
  /// A scene file with @p text in a fresh temporary directory; removed at the end of the test.
  class SceneFile
  {
  public:
    explicit SceneFile(const std::string &text)
      : dir_(fs::temp_directory_path() /
             ("hotpress_scene_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++)))
    {
      fs::create_directories(dir_);
      std::ofstream(path()) << text;
    }
    ~SceneFile() { fs::remove_all(dir_); }
    std::string path() const { return (dir_ / "scene.prm").string(); }

  private:
    static inline int counter_ = 0;
    fs::path          dir_;
  };

  /// A valid DEM scene around the small reference specimen.
  std::string dem_scene(const std::string &more = "")
  {
    return "subsection Run\n  set mode = dem\nend\n"
           "subsection Specimen\n  set file = " HOTPRESS_SOURCE_DIR "/inputs/specimens/small.csv\nend\n" +
           more;
  }

  scene::Scene load(const std::string &text, const std::vector<std::string> &overrides = {})
  {
    const SceneFile f(text);
    return scene::load_scene(f.path(), overrides);
  }

  /// The InputError message of loading @p text (empty if it loads).
  std::string error_of(const std::string &text, const std::vector<std::string> &overrides = {})
  {
    try
      {
        load(text, overrides);
      }
    catch (const scene::InputError &e)
      {
        return e.what();
      }
    return "";
  }

  bool contains(const std::string &s, const std::string &part) { return s.find(part) != std::string::npos; }
} // namespace

TEST(LoadScene, ProcessEngineerUnitsBecomeSI)
{
  const auto s = load(dem_scene("subsection Process\n"
                                "  set pressure [MPa] = 30\n  set heating rate [degC/min] = 15\n"
                                "  set holding time [min] = 30\n  set sintering temperature [degC] = 1400\n"
                                "end\n"
                                "subsection Powder\n  set GB width [nm] = 0.7\n"
                                "  set GB activation enthalpy [kJ/mol] = 180\n  set bond strength [MPa] = 50\n"
                                "  set Young's modulus [GPa] = 20:200, 1000:100\nend\n"
                                "subsection Time integration\n  set neighbour skin [um] = 0.5\nend\n"
                                "subsection Pressure control\n  set maximum punch speed [um/min] = 12\nend\n"
                                "subsection Die\n  set wall Young's modulus [GPa] = 20\nend\n"
                                "subsection Tooling\n  subsection Geometry\n    set bore diameter [mm] = 20\n"
                                "    set compact height [mm] = 4\n  end\nend\n"
                                "subsection Output\n  set history interval [min] = 2\nend\n"));
  const auto &p = s.process.schedule;
  EXPECT_DOUBLE_EQ(p.pressure, 30e6);
  EXPECT_DOUBLE_EQ(p.heating_rate, 0.25); // K/s
  EXPECT_DOUBLE_EQ(p.holding_time, 1800.0);
  EXPECT_DOUBLE_EQ(p.sintering_temperature, 1673.15);
  const auto &m = s.powder.material;
  EXPECT_DOUBLE_EQ(m.gb_width, 0.7e-9);
  EXPECT_DOUBLE_EQ(m.gb_activation_enthalpy, 180e3);
  EXPECT_DOUBLE_EQ(m.bond_strength, 50e6);
  EXPECT_DOUBLE_EQ(m.E(293.15), 200e9);
  EXPECT_DOUBLE_EQ(m.E(1273.15), 100e9);
  EXPECT_DOUBLE_EQ(s.dem.dem.integration.skin, 0.5e-6);
  EXPECT_DOUBLE_EQ(s.dem.servo.max_speed, 12e-6 / 60.0);
  EXPECT_DOUBLE_EQ(s.dem.dem.die_wall.youngs_modulus, 20e9);
  EXPECT_DOUBLE_EQ(s.tooling.geometry.bore_radius, 10e-3);
  EXPECT_DOUBLE_EQ(s.tooling.geometry.compact_height, 4e-3);
  EXPECT_DOUBLE_EQ(s.output.history_interval, 120.0);
  // what the scene decides is built
  EXPECT_TRUE(s.needs_particles());
  EXPECT_FALSE(s.needs_tooling());
  EXPECT_TRUE(s.can_sinter());
}

TEST(LoadScene, DefaultsGiveThePowderMaterialDefaultsBitwise)
{
  // one source of truth: the scene's default strings and the struct's defaults
  // are the same numbers of material/niai_data.h
  const auto                      s = load(dem_scene());
  const auto                     &m = s.powder.material;
  const material::PowderMaterial d;
  ASSERT_EQ(m.youngs_modulus.points(), d.youngs_modulus.points());
  EXPECT_EQ(m.poisson_ratio_0, d.poisson_ratio_0);
  EXPECT_EQ(m.poisson_ratio_1, d.poisson_ratio_1);
  EXPECT_EQ(m.thermal_expansion, d.thermal_expansion);
  EXPECT_EQ(m.reference_temperature, d.reference_temperature);
  EXPECT_EQ(m.theoretical_density, d.theoretical_density);
  EXPECT_EQ(m.surface_energy, d.surface_energy);
  EXPECT_EQ(m.dihedral_angle, d.dihedral_angle);
  EXPECT_EQ(m.gb_diffusion_prefactor, d.gb_diffusion_prefactor);
  EXPECT_EQ(m.gb_activation_enthalpy, d.gb_activation_enthalpy);
  EXPECT_EQ(m.gb_width, d.gb_width);
  EXPECT_EQ(m.atomic_volume, d.atomic_volume);
  EXPECT_EQ(m.activation_temperature, d.activation_temperature);
  EXPECT_EQ(m.bond_strength, d.bond_strength);
  EXPECT_EQ(s.powder.derived.size(), 5u); // every 'derived' entry is derived
}

TEST(LoadScene, TheTheoreticalDensityOfTheSceneReachesTheAtomicVolume)
{
  const auto s = load(dem_scene("subsection Powder\n  set theoretical density [kg/m^3] = 6000\nend\n"));
  EXPECT_EQ(s.powder.niai_inputs.theoretical_density, 6000.0);
  // Omega = (m_Ni + m_Al) / (2 rho_theo)
  EXPECT_DOUBLE_EQ(s.powder.material.atomic_volume, (58.69 + 26.98) * 1.66e-27 / (2.0 * 6000.0));
  EXPECT_EQ(s.powder.material.atomic_volume, material::derive(s.powder.niai_inputs).atomic_volume);
  EXPECT_LT(s.powder.material.atomic_volume, material::PowderMaterial{}.atomic_volume);
  // the values that do not depend on rho_theo stay the table's
  EXPECT_EQ(s.powder.material.surface_energy, material::PowderMaterial{}.surface_energy);
}

TEST(LoadScene, AGivenNumberReplacesTheDerivedValue)
{
  const auto s = load(dem_scene("subsection Powder\n  set surface energy [J/m^2] = 1.6\n"
                                "  set dihedral angle [deg] = 120\n"
                                "  set activation temperature [degC] = 700\nend\n"));
  const auto &m = s.powder.material;
  EXPECT_EQ(m.surface_energy, 1.6);
  EXPECT_DOUBLE_EQ(m.dihedral_angle, 120.0 * M_PI / 180.0);
  EXPECT_DOUBLE_EQ(m.activation_temperature, 973.15);
  const auto &derived = s.powder.derived;
  EXPECT_EQ(std::count(derived.begin(), derived.end(), "surface energy [J/m^2]"), 0);
  EXPECT_EQ(std::count(derived.begin(), derived.end(), "atomic volume [m^3]"), 1);
}

TEST(LoadScene, CrossSectionValuesArriveWhereTheyAreNeeded)
{
  const auto s = load(dem_scene("subsection Run\n  set threads = 3\nend\n"
                                "subsection Process\n  set room temperature [degC] = 25\nend\n"
                                "subsection Die\n  set wall friction coefficient = 0.4\n"
                                "  set punch friction coefficient = 0.1\n"
                                "  set wall Young's modulus [GPa] = rigid\n"
                                "  set wall Poisson's ratio = 0.2\nend\n"));
  // Process/room temperature -> the radii's reference temperature
  EXPECT_EQ(s.process.schedule.room_temperature, 298.15);
  EXPECT_EQ(s.powder.material.reference_temperature, s.process.schedule.room_temperature);
  // Run/threads -> the DEM force loop
  EXPECT_EQ(s.run.threads, 3);
  EXPECT_EQ(s.dem.dem.integration.threads, 3);
  // Die -> the walls as the particles' contact partners
  EXPECT_EQ(s.dem.dem.die_wall.friction, 0.4);
  EXPECT_EQ(s.dem.dem.punch.friction, 0.1);
  EXPECT_TRUE(std::isinf(s.dem.dem.die_wall.youngs_modulus));
  EXPECT_TRUE(std::isinf(s.dem.dem.punch.youngs_modulus));
  EXPECT_EQ(s.dem.dem.die_wall.poisson_ratio, 0.2);
  EXPECT_EQ(s.dem.dem.punch.poisson_ratio, 0.2);
  EXPECT_EQ(s.die.die_wall.friction, s.dem.dem.die_wall.friction);

  // link_sections is the one place: it reproduces the links on a hand-made scene
  scene::Scene hand;
  hand.process.schedule.room_temperature = 300.0;
  hand.run.threads                       = 5;
  hand.die.punch.friction                = 0.7;
  scene::link_sections(hand);
  EXPECT_EQ(hand.powder.material.reference_temperature, 300.0);
  EXPECT_EQ(hand.dem.dem.integration.threads, 5);
  EXPECT_EQ(hand.dem.dem.punch.friction, 0.7);
}

TEST(LoadScene, ValidationAfterTheLinksSeesTheLinkedValues)
{
  // nu(T) = 0.307 + 1e-4 T reaches 0.5 below 2000 K: refused, naming the subsection
  const std::string e = error_of(dem_scene("subsection Powder\n  set Poisson's ratio slope [1/K] = 1e-4\nend\n"));
  EXPECT_TRUE(contains(e, "subsection Powder")) << e;
  EXPECT_TRUE(contains(e, "Poisson's ratio")) << e;
}

TEST(LoadScene, OverridesGoThroughTheSameValidation)
{
  const std::string base = dem_scene();
  // the same value in the file and with --set gives the same scene
  const auto by_file = load(dem_scene("subsection Process\n  set pressure [MPa] = 12\nend\n"));
  const auto by_set  = load(base, {"Process/pressure [MPa]=12"});
  EXPECT_EQ(by_file.process.schedule.pressure, by_set.process.schedule.pressure);
  EXPECT_EQ(by_set.process.schedule.pressure, 12e6);
  // and the override reaches the derivation like a file entry
  const auto rho = load(base, {"Powder/theoretical density [kg/m^3]=6000"});
  EXPECT_DOUBLE_EQ(rho.powder.material.atomic_volume, (58.69 + 26.98) * 1.66e-27 / 12000.0);
  // a unit with a slash stays part of the entry name
  EXPECT_DOUBLE_EQ(load(base, {"Process/heating rate [degC/min]=30"}).process.schedule.heating_rate, 0.5);
  // the scene as run records the override
  EXPECT_TRUE(contains(by_set.prm_as_run, "set pressure [MPa]")) << by_set.prm_as_run;

  // out of range, unknown subsection, unknown entry, no '=': one message naming the --set
  std::string e = error_of(base, {"Process/pressure [MPa]=-5"});
  EXPECT_TRUE(contains(e, "--set 'Process/pressure [MPa]=-5'")) << e;
  EXPECT_TRUE(contains(e, "entry 'pressure [MPa]' = '-5'")) << e;
  EXPECT_TRUE(contains(e, "MPa")) << e;
  e = error_of(base, {"Proces/pressure [MPa]=5"});
  EXPECT_TRUE(contains(e, "unknown subsection 'Proces'") && contains(e, "did you mean 'Process'")) << e;
  e = error_of(base, {"Process/presure [MPa]=5"});
  EXPECT_TRUE(contains(e, "unknown entry 'presure [MPa]'") && contains(e, "did you mean 'pressure [MPa]'")) << e;
  e = error_of(base, {"Process/pressure [MPa]"});
  EXPECT_TRUE(contains(e, "expected \"Subsection/entry=value\"")) << e;
  // the cross-subsection checks see overrides too
  e = error_of(base, {"Process/sintering temperature [degC]=10"});
  EXPECT_TRUE(contains(e, "room temperature")) << e;
}

TEST(LoadScene, FileErrorsNameTheFileTheLineAndTheEntry)
{
  const SceneFile f(dem_scene("subsection Process\n  set presure [MPa] = 30\nend\n"));
  try
    {
      scene::load_scene(f.path());
      FAIL() << "an unknown entry must be refused";
    }
  catch (const scene::InputError &e)
    {
      const std::string m = e.what();
      EXPECT_TRUE(contains(m, f.path() + ":8: in subsection Process")) << m;
      EXPECT_TRUE(contains(m, "did you mean 'pressure [MPa]'")) << m;
    }
  EXPECT_THROW(scene::load_scene("/nonexistent/scene.prm"), scene::InputError);
  // a Tooling error keeps its entry name through the scene layer
  const std::string e = error_of(
    dem_scene("subsection Tooling\n  subsection Geometry\n    set die outer diameter [mm] = 15\n  end\nend\n"));
  EXPECT_TRUE(contains(e, "Tooling/Geometry/die outer diameter [mm]")) << e;
}

TEST(ParseOverride, SplitsPathEntryAndValue)
{
  const auto o = scene::parse_override("Tooling/Geometry/bore diameter [mm] = 20");
  EXPECT_EQ(o.path, (std::vector<std::string>{"Tooling", "Geometry"}));
  EXPECT_EQ(o.entry, "bore diameter [mm]");
  EXPECT_EQ(o.value, "20");
  const auto slash = scene::parse_override("Process/heating rate [degC/min]=15");
  EXPECT_EQ(slash.path, (std::vector<std::string>{"Process"}));
  EXPECT_EQ(slash.entry, "heating rate [degC/min]");
  EXPECT_THROW(scene::parse_override("pressure=5"), scene::InputError);
  EXPECT_THROW(scene::parse_override("Process/pressure"), scene::InputError);
}
