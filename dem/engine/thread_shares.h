#pragma once

// The engine's one way of spreading a loop over threads: [0, n) in
// contiguous shares, one per thread (OpenMP's static schedule), and with one
// thread a plain call outside any OpenMP region. libgomp starts and ends a
// region with a futex system call even for a team of one (about 1 us; with
// the 5-6 regions a step there were, 3-4 % of a one-thread process run), so a one-thread
// run never enters one. The loops that use it compute every item on its own
// (or reduce exactly: integer counts, maxima), so the results do not depend
// on the shares. The callers write their loop over [begin, end) inside the
// range: a per-item callable would be a call per item where the compiler
// does not inline it (it did not, for the wall contacts: 20 against 15 us a
// step).

#include <cstddef>
#include <vector>

#include <omp.h>

namespace hotpress::dem
{
  /// The share [begin, end) of [0, n) that thread t of T takes (OpenMP's
  /// static schedule): n t / T to n (t + 1) / T.
  struct ThreadShare
  {
    std::size_t begin, end;
  };
  inline ThreadShare thread_share(const std::size_t n, const int t, const int T)
  {
    return {n * std::size_t(t) / std::size_t(T), n * std::size_t(t + 1) / std::size_t(T)};
  }

  /// Calls each(t, T) once on each of @p threads threads (T their number) in
  /// one OpenMP region, for several loops of one phase that need no barrier
  /// between them (each thread its share of each, thread_share); with one
  /// thread each(0, 1), directly.
  template <class Each>
  void for_each_thread(const int threads, const Each &each)
  {
    if (threads <= 1)
      {
        each(0, 1);
        return;
      }
#pragma omp parallel num_threads(threads)
    each(omp_get_thread_num(), omp_get_num_threads());
  }

  /// Calls range(begin, end, t) for the share [begin, end) of thread t of
  /// @p threads over [0, n); with one thread range(0, n, 0), directly.
  template <class Range>
  void for_thread_shares(const int threads, const std::size_t n, const Range &range)
  {
    for_each_thread(threads, [&](const int t, const int T) {
      const ThreadShare s = thread_share(n, t, T);
      range(s.begin, s.end, t);
    });
  }

  /// The values range(begin, end) returns for the shares of [0, n), combined
  /// in thread order from @p init: combine(...combine(init, v_0)..., v_T-1).
  /// For the exact reductions of the engine (counts, flags, maxima). With
  /// one thread combine(init, range(0, n)), directly; only several threads
  /// keep a value per thread.
  template <class T, class Range, class Combine>
  T reduce_thread_shares(const int threads, const std::size_t n, const T init, const Range &range,
                         const Combine &combine)
  {
    if (threads <= 1)
      return combine(init, range(std::size_t(0), n));
    std::vector<T> part(std::size_t(threads), init);
    for_thread_shares(threads, n, [&](const std::size_t begin, const std::size_t end, const int t) {
      part[std::size_t(t)] = range(begin, end);
    });
    T all = init;
    for (const T &v : part)
      all = combine(all, v);
    return all;
  }
} // namespace hotpress::dem
