#pragma once

// The engine's one way of spreading a loop over threads: [0, n) in
// contiguous shares, one per thread (OpenMP's static schedule), and with one
// thread a plain call outside any OpenMP region. libgomp starts and ends a
// region with a futex system call even for a team of one (about 1 us; with
// 5-6 regions a step, 3-4 % of a one-thread process run), so a one-thread
// run never enters one. The loops that use it compute every item on its own
// (or reduce exactly: integer counts, maxima), so the results do not depend
// on the shares. The callers write their loop over [begin, end) inside the
// range: a per-item callable would be a call per item where the compiler
// does not inline it (it did not, for the wall contacts: 20 against 15 us a
// step).

#include <cstddef>

#include <omp.h>

namespace hotpress::dem
{
  /// Calls range(begin, end, t) for the share [begin, end) of thread t of
  /// @p threads over [0, n); with one thread range(0, n, 0), directly.
  template <class Range>
  void for_thread_shares(const int threads, const std::size_t n, const Range &range)
  {
    if (threads <= 1)
      {
        range(std::size_t(0), n, 0);
        return;
      }
#pragma omp parallel num_threads(threads)
    {
      const std::size_t t = std::size_t(omp_get_thread_num()), T = std::size_t(omp_get_num_threads());
      range(n * t / T, n * (t + 1) / T, int(t));
    }
  }
} // namespace hotpress::dem
