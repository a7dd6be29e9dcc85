#include "run/run_output.h"

#include <deal.II/base/config.h>
#include <deal.II/base/revision.h>

#include <vtkVersion.h>

#include <Eigen/Core>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#ifndef HOTPRESS_VERSION
#  define HOTPRESS_VERSION "unknown"
#endif
#ifndef HOTPRESS_GIT_REVISION
#  define HOTPRESS_GIT_REVISION "unknown"
#endif

namespace hotpress::run
{
  namespace fs = std::filesystem;

  void prepare_output_directory(const std::string &dir, const bool force)
  {
    if (dir.empty())
      throw std::runtime_error("the output directory name is empty");
    if (fs::exists(dir))
      {
        if (!fs::is_directory(dir))
          throw std::runtime_error("output '" + dir + "' exists and is not a directory");
        if (!fs::is_empty(dir))
          {
            const bool earlier_run = fs::exists(fs::path(dir) / "scene.prm") ||
                                     fs::exists(fs::path(dir) / "summary.json") ||
                                     fs::exists(fs::path(dir) / "history.csv") ||
                                     fs::exists(fs::path(dir) / "study.csv");
            if (!force)
              throw std::runtime_error("output directory '" + dir +
                                       "' exists and is not empty; choose another with --output, "
                                       "or pass --force to replace an earlier run");
            if (!earlier_run)
              throw std::runtime_error("output directory '" + dir +
                                       "' is not empty and holds no hotpress run; refusing to "
                                       "replace it even with --force");
            for (const auto &e : fs::directory_iterator(dir))
              fs::remove_all(e.path());
          }
      }
    fs::create_directories(dir);
  }

  void HistoryWriter::open(const std::string &filename, const std::vector<std::string> &names,
                           const bool append)
  {
    out_.open(filename, names, append);
  }

  void HistoryWriter::write_row(const std::vector<std::string> &row)
  {
    out_.write_row(row);
    ++rows_;
  }

  PhaseTimer::Scope::Scope(PhaseTimer &t, std::string name)
    : timer_(t), name_(std::move(name)), start_(std::chrono::steady_clock::now())
  {}

  PhaseTimer::Scope::~Scope()
  {
    timer_.add(name_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  }

  void PhaseTimer::add(const std::string &name, const double seconds)
  {
    for (auto &[n, s] : phases_)
      if (n == name)
        {
          s += seconds;
          return;
        }
    phases_.emplace_back(name, seconds);
  }

  double PhaseTimer::total() const
  {
    double t = 0.0;
    for (const auto &p : phases_)
      t += p.second;
    return t;
  }

  Json PhaseTimer::json() const
  {
    Json j = Json::object();
    for (const auto &[n, s] : phases_)
      j[n] = s;
    return j;
  }

  Json version_info()
  {
    Json j = Json::object();
    j["hotpress"]     = HOTPRESS_VERSION;
    j["git_revision"] = HOTPRESS_GIT_REVISION;
    j["deal.II"]      = std::string(DEAL_II_PACKAGE_VERSION);
    j["VTK"]          = std::string(vtkVersion::GetVTKVersion());
    j["Eigen"]        = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                 "." + std::to_string(EIGEN_MINOR_VERSION);
    j["compiler"] = std::string(__VERSION__);
    return j;
  }

  void write_text_file(const std::string &filename, const std::string &text)
  {
    std::ofstream out(filename);
    if (!out)
      throw std::runtime_error(filename + ": cannot open for writing");
    out << text;
    if (!out)
      throw std::runtime_error(filename + ": write failed");
  }
} // namespace hotpress::run
