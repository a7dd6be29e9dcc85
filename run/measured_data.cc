#include "run/measured_data.h"

#include "common/csv.h"

#include <algorithm>
#include <cmath>

namespace hotpress::run
{
  MeasuredComparison::MeasuredComparison(const std::string &file) : file_(file)
  {
    const CsvTable t   = read_csv(file);
    const auto     th  = t.numeric_column("t_heating_min");
    const auto     rho = t.numeric_column("relative_density");
    for (std::size_t k = 0; k < th.size(); ++k)
      {
        Point p;
        p.label         = t.has_column("point") ? t.rows[k][t.column("point")] : std::to_string(k + 1);
        p.t_heating_min = th[k];
        p.measured      = rho[k];
        points_.push_back(p);
      }
    std::stable_sort(points_.begin(), points_.end(),
                     [](const Point &a, const Point &b) { return a.t_heating_min < b.t_heating_min; });
  }

  void MeasuredComparison::check(const double t, const coupling::ProcessSchedule &schedule,
                                 const std::function<double()> &model)
  {
    const double h0 = schedule.heating_start();
    if (std::isnan(h0))
      return;
    while (next_ < points_.size() && t >= h0 + 60.0 * points_[next_].t_heating_min)
      {
        points_[next_].model  = model();
        points_[next_].time_s = t;
        ++next_;
      }
  }

  double MeasuredComparison::rms_error() const
  {
    double s = 0.0;
    int    n = 0;
    for (const auto &p : points_)
      if (!std::isnan(p.model))
        s += (p.model - p.measured) * (p.model - p.measured), ++n;
    return n ? std::sqrt(s / n) : NAN;
  }

  Json MeasuredComparison::json() const
  {
    Json j      = Json::object();
    j["file"]   = file_;
    Json rows   = Json::array();
    for (const auto &p : points_)
      {
        Json r                       = Json::object();
        r["point"]                   = p.label;
        r["t_heating_min"]           = p.t_heating_min;
        r["measured_relative_density"] = p.measured;
        r["model_relative_density"]  = p.model;
        r["error"]                   = std::isnan(p.model) ? NAN : p.model - p.measured;
        rows.push_back(r);
      }
    j["points"]    = rows;
    j["rms_error"] = rms_error();
    return j;
  }
} // namespace hotpress::run
