#pragma once
// Two history.csv tables equal as text, row by row, in every column but the
// wall clock: what "the same results" means for determinism and resume tests.
#include "common/csv.h"

#include <gtest/gtest.h>

namespace hotpress::testing
{
  inline void expect_same_history(const CsvTable &a, const CsvTable &b)
  {
    ASSERT_EQ(a.header, b.header);
    ASSERT_EQ(a.rows.size(), b.rows.size()) << "no lost or repeated rows";
    const std::size_t wall = a.column("wall_time_s");
    for (std::size_t r = 0; r < a.rows.size(); ++r)
      for (std::size_t c = 0; c < a.header.size(); ++c)
        {
          if (c == wall)
            continue;
          ASSERT_EQ(a.rows[r][c], b.rows[r][c]) << a.header[c] << ", row " << r;
        }
  }
} // namespace hotpress::testing
