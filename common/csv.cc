#include "common/csv.h"
#include "common/text.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hotpress
{
  namespace
  {
    std::vector<std::string> split_fields(const std::string &line)
    {
      std::vector<std::string> out;
      for (const auto &f : split(line, ','))
        out.push_back(trim(f));
      return out;
    }
  } // namespace

  std::size_t CsvTable::column(const std::string &name) const
  {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name)
        return k;
    std::string have;
    for (const auto &h : header)
      have += (have.empty() ? "" : ", ") + h;
    throw std::runtime_error(source + ": no column '" + name + "' (columns: " + have + ")");
  }

  bool CsvTable::has_column(const std::string &name) const
  {
    for (const auto &h : header)
      if (h == name)
        return true;
    return false;
  }

  double parse_double(const std::string &text, const std::string &context)
  {
    const std::string t = trim(text);
    char             *end = nullptr;
    const double      v   = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v))
      throw std::runtime_error(context + ": '" + text + "' is not a finite number");
    return v;
  }

  std::vector<double> CsvTable::numeric_column(const std::string &name) const
  {
    const std::size_t   c = column(name);
    std::vector<double> v;
    v.reserve(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r)
      v.push_back(parse_double(rows[r][c], source + ", data row " + std::to_string(r + 1) +
                                             ", column '" + name + "'"));
    return v;
  }

  CsvTable read_csv(const std::string &filename)
  {
    std::ifstream in(filename);
    if (!in)
      throw std::runtime_error(filename + ": cannot open the file");
    CsvTable t;
    t.source = filename;
    std::string line;
    int         line_no = 0;
    while (std::getline(in, line))
      {
        ++line_no;
        const std::string s = trim(line);
        if (s.empty())
          continue;
        if (s[0] == '#')
          {
            if (t.header.empty())
              t.comments.push_back(trim(s.substr(1)));
            continue;
          }
        auto fields = split_fields(s);
        if (t.header.empty())
          t.header = std::move(fields);
        else
          {
            if (fields.size() != t.header.size())
              throw std::runtime_error(filename + ":" + std::to_string(line_no) + ": " +
                                       std::to_string(fields.size()) + " fields, but the header has " +
                                       std::to_string(t.header.size()));
            t.rows.push_back(std::move(fields));
          }
      }
    if (t.header.empty())
      throw std::runtime_error(filename + ": no header line (the file is empty or all comments)");
    return t;
  }

  CsvWriter::CsvWriter(const std::string &filename, const std::vector<std::string> &header,
                       const bool append)
  {
    open(filename, header, append);
  }

  void CsvWriter::open(const std::string &filename, const std::vector<std::string> &header,
                       const bool append)
  {
    header_ = header;
    out_.open(filename, append ? std::ios::app : std::ios::trunc);
    if (!out_)
      throw std::runtime_error(filename + ": cannot open for writing");
    if (!append)
      {
        for (std::size_t k = 0; k < header.size(); ++k)
          out_ << (k ? "," : "") << header[k];
        out_ << '\n';
      }
  }

  void CsvWriter::write_row(const std::vector<std::string> &fields)
  {
    if (fields.size() != header_.size())
      throw std::logic_error("CsvWriter: row of " + std::to_string(fields.size()) +
                             " fields for a header of " + std::to_string(header_.size()));
    for (std::size_t k = 0; k < fields.size(); ++k)
      out_ << (k ? "," : "") << fields[k];
    out_ << '\n';
  }

  std::string format_number(const double v, const int significant_digits)
  {
    if (!std::isfinite(v))
      return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*g", significant_digits, v);
    return buf;
  }
} // namespace hotpress
