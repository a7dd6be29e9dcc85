#pragma once
// The Maxwell history of the pair contacts as a structure of arrays: one
// array per field of MaxwellState (maxwell_sintering.h), indexed like the
// pair list. The contact kernel (pair_kernel.cc) reads and writes whole lanes of
// these arrays at once, which an array of MaxwellState records (48 bytes
// each, a bool among the doubles) does not let the compiler vectorise.
// Elsewhere a contact's state is read and written whole with get() / set().

#include "dem/contact/maxwell_sintering.h"

#include <cstddef>
#include <cstdint>
#include <tuple>
#include <vector>

namespace hotpress::dem
{
  struct MaxwellStore
  {
    std::vector<double>       delta_v, delta_e, neck, delta_max, neck_law; ///< as in MaxwellState
    /// MaxwellState::capped as 1 or 0: a double like the fields beside it, so
    /// that the kernel's masks are all of one width (a byte array here kept
    /// GCC 12 from vectorising the flowing bonds' loop)
    std::vector<double>       capped;

    std::size_t size() const { return delta_v.size(); }
    bool        empty() const { return delta_v.empty(); }

    /// n contacts of the fresh state (MaxwellState{}).
    void assign(const std::size_t n)
    {
      for (auto *v : doubles())
        v->assign(n, 0.0);
    }
    /// Grow or shrink to n contacts, the new ones fresh.
    void resize(const std::size_t n)
    {
      for (auto *v : doubles())
        v->resize(n, 0.0);
    }

    MaxwellState get(const std::size_t k) const
    {
      MaxwellState s;
      s.delta_v = delta_v[k], s.delta_e = delta_e[k], s.neck = neck[k];
      s.delta_max = delta_max[k], s.neck_law = neck_law[k], s.capped = capped[k] != 0.0;
      return s;
    }
    void set(const std::size_t k, const MaxwellState &s)
    {
      delta_v[k] = s.delta_v, delta_e[k] = s.delta_e, neck[k] = s.neck;
      delta_max[k] = s.delta_max, neck_law[k] = s.neck_law, capped[k] = s.capped ? 1.0 : 0.0;
    }

    /// Every member, for checkpoints (run/checkpoint.h).
    auto tie() { return std::tie(delta_v, delta_e, neck, delta_max, neck_law, capped); }

  private:
    std::vector<std::vector<double> *> doubles()
    {
      return {&delta_v, &delta_e, &neck, &delta_max, &neck_law, &capped};
    }
  };
} // namespace hotpress::dem
