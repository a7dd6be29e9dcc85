#pragma once
// What every user of deal.II 9.4's SUNDIALS wrappers in hotpress needs: the
// KINSOL adapter (coupling/sundials_adapter.cc) and the ARKode oracle of the
// tests (tests/support/ode_oracle.cc). Private to those two: include it from
// a .cc file only (it brings deal.II's exception and vector headers, no
// finite-element header).

#include <deal.II/base/exceptions.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace hotpress::coupling::sundials_support
{
  using Vec = dealii::Vector<double>;

  /// While alive, deal.II's Assert() throws its exception instead of calling
  /// std::abort() (relevant with the debug library only). Restores the
  /// previous setting on destruction. Not thread-safe: the setting is global.
  class ThrowingAsserts
  {
  public:
    ThrowingAsserts() : previous_(dealii::deal_II_exceptions::internals::allow_abort_on_exception)
    {
      dealii::deal_II_exceptions::disable_abort_on_exception();
    }
    ~ThrowingAsserts()
    {
      if (previous_)
        dealii::deal_II_exceptions::enable_abort_on_exception();
    }
    ThrowingAsserts(const ThrowingAsserts &)            = delete;
    ThrowingAsserts &operator=(const ThrowingAsserts &) = delete;

  private:
    bool previous_;
  };

  inline void copy_in(const Vec &src, std::vector<double> &dst) { std::copy(src.begin(), src.end(), dst.begin()); }
  inline void copy_out(const std::vector<double> &src, Vec &dst) { std::copy(src.begin(), src.end(), dst.begin()); }

  /// A number in messages (6 significant digits).
  inline std::string format(const double v)
  {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
  }
} // namespace hotpress::coupling::sundials_support
