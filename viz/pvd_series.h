#pragma once
// A ParaView time series: a .pvd collection (VTKFile type="Collection"),
// one DataSet entry per block and time,
//
//   <DataSet timestep="t [s]" group="" part="k" name="particles" file="particles_0003.vtp"/>
//
// ParaView's PVD reader opens every part of one time step as one block of a
// multiblock data set named by "name", and steps through the times. The
// file is built as a vtkXMLDataElement tree and printed by vtkXMLUtilities
// (attribute values escaped by VTK), and it is rewritten after every time
// step, aside and then renamed over the old index: whenever a run stops, the
// index is a complete document that lists only files already written.

#include <string>
#include <tuple>
#include <vector>

namespace hotpress::viz
{
  class PvdSeries
  {
  public:
    struct Part
    {
      std::string name; ///< block name ("tooling", "particles", ...)
      std::string file; ///< the data file (absolute, or relative to the working directory)
      auto        tie() { return std::tie(name, file); }
    };
    struct Step
    {
      double            time_s;
      std::vector<Part> parts; ///< files relative to the .pvd's directory
      auto              tie() { return std::tie(time_s, parts); }
    };

    /// The series @p pvd_file (nothing is written until write()).
    explicit PvdSeries(std::string pvd_file);

    /// The data sets of time @p time_s. Times must increase; a time equal to
    /// the last one replaces that step (e.g. a final snapshot at the instant
    /// of the last periodic one). Throws std::invalid_argument otherwise.
    void add_step(double time_s, const std::vector<Part> &parts);

    /// Writes the index (throws std::runtime_error if it cannot).
    void write() const;

    /// The steps listed in the index @p pvd_file (any .pvd: one DataSet per
    /// block and time, grouped by time in file order), the files as paths
    /// joined to the index's directory. Throws std::runtime_error if the file
    /// cannot be read or is not a VTK collection.
    static std::vector<Step> read(const std::string &pvd_file);

    const std::string       &file() const { return file_; }
    const std::vector<Step> &steps() const { return steps_; }
    /// The part index of a block name (stable: order of first appearance).
    int part_index(const std::string &name) const;

    /// Every member, for checkpoints (run/checkpoint.h).
    auto tie() { return std::tie(file_, steps_, part_names_); }

  private:
    std::string              file_;
    std::vector<Step>        steps_;
    std::vector<std::string> part_names_;
  };
} // namespace hotpress::viz
