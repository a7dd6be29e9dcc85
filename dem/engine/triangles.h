#pragma once
// The triangles of a contact graph: three particles each pair of which
// overlaps. The mass balance (mass_conservation.cc) and the core's solid
// fraction (core_region.cc) add back the volume three spheres share
// (docs/model.md sections 4.8 and 8.6); both find the triangles here.

#include <cstdint>
#include <vector>

namespace hotpress::dem
{
  /// The overlapping neighbours of each particle (CSR, sorted by index) and
  /// the contact each edge is.
  struct Adjacency
  {
    std::vector<std::uint32_t> start, neighbour, edge;

    /// From the edges (i[e], j[e]) for which keep(e) holds, over n particles.
    template <class Keep>
    void build(const std::size_t n, const std::vector<std::uint32_t> &i, const std::vector<std::uint32_t> &j,
               const Keep &keep)
    {
      start.assign(n + 1, 0);
      for (std::size_t e = 0; e < i.size(); ++e)
        if (keep(e))
          ++start[i[e] + 1], ++start[j[e] + 1];
      for (std::size_t p = 0; p < n; ++p)
        start[p + 1] += start[p];
      neighbour.resize(start[n]), edge.resize(start[n]);
      fill.assign(start.begin(), start.end() - 1);
      for (std::size_t e = 0; e < i.size(); ++e)
        if (keep(e))
          {
            neighbour[fill[i[e]]] = j[e], edge[fill[i[e]]++] = std::uint32_t(e);
            neighbour[fill[j[e]]] = i[e], edge[fill[j[e]]++] = std::uint32_t(e);
          }
      // sorted by neighbour (insertion, the rows are a few long), so that the
      // triangles come in one order for any order of the contacts
      for (std::size_t p = 0; p < n; ++p)
        for (std::uint32_t x = start[p] + 1; x < start[p + 1]; ++x)
          {
            const std::uint32_t a = neighbour[x], e = edge[x];
            std::uint32_t       y = x;
            for (; y > start[p] && neighbour[y - 1] > a; --y)
              neighbour[y] = neighbour[y - 1], edge[y] = edge[y - 1];
            neighbour[y] = a, edge[y] = e;
          }
    }

    /// each(p, a, b, e_pa, e_pb, e_ab) for every triangle p < a < b, in the
    /// order of p, then a, then b: p's neighbours marked (with the edge to
    /// each), then each neighbour a > p's neighbours b > a looked up (no
    /// merge of sorted rows, whose branches the processor cannot predict).
    template <class Each>
    void each_triangle(const Each &each)
    {
      const std::size_t n = start.empty() ? 0 : start.size() - 1;
      mark.assign(n, 0);
      slot.resize(n);
      for (std::size_t p = 0; p < n; ++p)
        {
          const std::uint32_t stamp = std::uint32_t(p) + 1;
          for (std::uint32_t x = start[p]; x < start[p + 1]; ++x)
            mark[neighbour[x]] = stamp, slot[neighbour[x]] = edge[x];
          for (std::uint32_t x = start[p]; x < start[p + 1]; ++x)
            {
              const std::uint32_t a = neighbour[x];
              if (a < p)
                continue;
              for (std::uint32_t z = start[a]; z < start[a + 1]; ++z)
                {
                  const std::uint32_t b = neighbour[z];
                  if (b > a && mark[b] == stamp)
                    each(std::uint32_t(p), a, b, edge[x], slot[b], edge[z]);
                }
            }
        }
    }

  private:
    std::vector<std::uint32_t> fill;       ///< (scratch of build)
    std::vector<std::uint32_t> mark, slot; ///< (scratch of each_triangle)
  };

  /// The triangles (p, a, b), p < a < b, of an adjacency, by p (CSR): kept
  /// while the graph does not change (the mass balance's bonds with a lens
  /// change far less often than its sweeps come).
  struct TriangleList
  {
    struct Triangle
    {
      std::uint32_t a, b, e_pa, e_pb, e_ab;
    };
    std::vector<std::uint32_t> start; ///< the triangles at p: at[start[p]] .. at[start[p + 1]]
    std::vector<Triangle>      at;

    void build(Adjacency &adjacency)
    {
      const std::size_t n = adjacency.start.empty() ? 0 : adjacency.start.size() - 1;
      start.assign(n + 1, 0);
      at.clear();
      std::uint32_t next = 0; // the first particle whose start is not set
      adjacency.each_triangle([&](const std::uint32_t p, const std::uint32_t a, const std::uint32_t b,
                                  const std::uint32_t e_pa, const std::uint32_t e_pb, const std::uint32_t e_ab) {
        for (; next <= p; ++next)
          start[next] = std::uint32_t(at.size());
        at.push_back(Triangle{a, b, e_pa, e_pb, e_ab});
      });
      for (; next <= n; ++next)
        start[next] = std::uint32_t(at.size());
    }
  };
} // namespace hotpress::dem
