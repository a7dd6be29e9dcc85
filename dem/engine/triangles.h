#pragma once
// The triangles of a contact graph: three particles each pair of which
// overlaps. The mass balance (mass_conservation.cc) and the core's solid
// fraction (core_region.cc) add back the volume three spheres share
// (docs/model.md sections 4.8 and 8.6); both find the triangles here.

#include <algorithm>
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
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t e = 0; e < i.size(); ++e)
        if (keep(e))
          {
            neighbour[fill[i[e]]] = j[e], edge[fill[i[e]]++] = std::uint32_t(e);
            neighbour[fill[j[e]]] = i[e], edge[fill[j[e]]++] = std::uint32_t(e);
          }
      // sorted by neighbour, so that the triangles come in one order for any
      // order of the contacts
      std::vector<std::pair<std::uint32_t, std::uint32_t>> row;
      for (std::size_t p = 0; p < n; ++p)
        {
          row.clear();
          for (std::uint32_t e = start[p]; e < start[p + 1]; ++e)
            row.emplace_back(neighbour[e], edge[e]);
          std::sort(row.begin(), row.end());
          for (std::uint32_t e = start[p]; e < start[p + 1]; ++e)
            neighbour[e] = row[e - start[p]].first, edge[e] = row[e - start[p]].second;
        }
    }

    /// each(a, b, e_pa, e_pb, e_ab) for the triangles (p, a, b), a < b, at p;
    /// with @p smallest only those where p < a (each triangle once over all p).
    template <class Each>
    void triangles_at(const std::uint32_t p, const bool smallest, const Each &each) const
    {
      for (std::uint32_t x = start[p]; x < start[p + 1]; ++x)
        {
          const std::uint32_t a = neighbour[x];
          if (smallest && a < p)
            continue;
          // b in both rows, b > a: a merge of the two sorted rows
          std::uint32_t y = x + 1, z = start[a];
          while (y < start[p + 1] && z < start[a + 1])
            {
              if (neighbour[y] < neighbour[z])
                ++y;
              else if (neighbour[z] < neighbour[y])
                ++z;
              else
                {
                  each(a, neighbour[y], edge[x], edge[y], edge[z]);
                  ++y, ++z;
                }
            }
        }
    }
  };
} // namespace hotpress::dem
