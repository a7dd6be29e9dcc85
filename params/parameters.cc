#include "params/parameters.h"
#include "common/text.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hotpress::parameters
{
  namespace
  {
    bool to_double(const std::string &text, double &v)
    {
      const std::string t = trim(text, " \t");
      if (t.empty())
        return false;
      char *end = nullptr;
      v         = std::strtod(t.c_str(), &end);
      return end == t.c_str() + t.size() && std::isfinite(v);
    }

    std::string num(const double v)
    {
      std::ostringstream o;
      o << v;
      return o.str();
    }

    bool split_pairs(const std::string &text, std::vector<std::pair<double, double>> &out)
    {
      out.clear();
      std::stringstream in(text);
      std::string       item;
      while (std::getline(in, item, ','))
        {
          const auto colon = item.find(':');
          if (colon == std::string::npos)
            return false;
          double x, y;
          if (!to_double(item.substr(0, colon), x) || !to_double(item.substr(colon + 1), y))
            return false;
          out.emplace_back(x, y);
        }
      return !out.empty();
    }
  } // namespace

  Number::Number(const double lower, const double upper, std::string unit, const End lower_end,
                 const End upper_end)
    : lower_(lower), upper_(upper), unit_(std::move(unit)), lower_end_(lower_end),
      upper_end_(upper_end)
  {}

  bool Number::match(const std::string &s) const
  {
    double v;
    if (!to_double(s, v))
      return false;
    const bool lo = lower_end_ == End::open ? v > lower_ : v >= lower_;
    const bool hi = upper_end_ == End::open ? v < upper_ : v <= upper_;
    return lo && hi;
  }

  std::string Number::description(const OutputStyle) const
  {
    return "a number in " + std::string(lower_end_ == End::open ? "(" : "[") + num(lower_) +
           ", " + num(upper_) + (upper_end_ == End::open ? ")" : "]") +
           (unit_.empty() ? "" : " " + unit_);
  }

  std::unique_ptr<Patterns::PatternBase> Number::clone() const
  {
    return std::make_unique<Number>(*this);
  }

  Number positive(const double upper, const std::string &unit)
  {
    return Number(0.0, upper, unit, Number::End::open, Number::End::closed);
  }

  Number non_negative(const double upper, const std::string &unit)
  {
    return Number(0.0, upper, unit);
  }

  Number in_range(const double lower, const double upper, const std::string &unit)
  {
    return Number(lower, upper, unit);
  }

  Table::Table(std::string x_name, const double x_lower, const double x_upper,
               std::string y_name, const double y_lower, const double y_upper)
    : x_name_(std::move(x_name)), y_name_(std::move(y_name)), x_lower_(x_lower),
      x_upper_(x_upper), y_lower_(y_lower), y_upper_(y_upper)
  {}

  bool Table::match(const std::string &s) const
  {
    std::vector<std::pair<double, double>> p;
    if (!split_pairs(s, p))
      return false;
    for (std::size_t k = 0; k < p.size(); ++k)
      {
        if (p[k].first < x_lower_ || p[k].first > x_upper_ || p[k].second < y_lower_ ||
            p[k].second > y_upper_)
          return false;
        if (k > 0 && !(p[k].first > p[k - 1].first))
          return false;
      }
    return true;
  }

  std::string Table::description(const OutputStyle) const
  {
    return "a table 'x:y, x:y, ...' of " + x_name_ + " in [" + num(x_lower_) + ", " +
           num(x_upper_) + "] (strictly increasing) : " + y_name_ + " in [" + num(y_lower_) +
           ", " + num(y_upper_) + "]";
  }

  std::unique_ptr<Patterns::PatternBase> Table::clone() const
  {
    return std::make_unique<Table>(*this);
  }

  PiecewiseLinear parse_table(const std::string &text, const std::string &what)
  {
    std::vector<std::pair<double, double>> p;
    if (!split_pairs(text, p))
      throw std::invalid_argument(what + ": '" + text + "' is not a table 'x:y, x:y, ...'");
    return PiecewiseLinear(std::move(p), what);
  }

  std::string table_text(const PiecewiseLinear &t)
  {
    std::string s;
    for (const auto &[x, y] : t.points())
      s += (s.empty() ? "" : ", ") + num(x) + ":" + num(y);
    return s;
  }

  KeywordOrNumber::KeywordOrNumber(std::string keyword, std::string meaning, Number number)
    : keyword_(std::move(keyword)), meaning_(std::move(meaning)), number_(std::move(number))
  {}

  bool KeywordOrNumber::match(const std::string &s) const
  {
    return trim(s, " \t") == keyword_ || number_.match(s);
  }

  std::string KeywordOrNumber::description(const OutputStyle style) const
  {
    return "'" + keyword_ + "' (" + meaning_ + ") or " + number_.description(style);
  }

  std::unique_ptr<Patterns::PatternBase> KeywordOrNumber::clone() const
  {
    return std::make_unique<KeywordOrNumber>(*this);
  }

  KeywordOrNumber DerivedOrNumber(Number number)
  {
    return KeywordOrNumber("derived", "computed from physical constants, see 'hotpress material'",
                           std::move(number));
  }

  std::optional<double> get_keyword_or_number(const std::string &text, const std::string &keyword)
  {
    const std::string s = trim(text, " \t");
    if (s == keyword)
      return std::nullopt;
    return std::stod(s);
  }

  std::optional<double> get_derived_or_number(const dealii::ParameterHandler &prm,
                                              const std::string              &entry)
  {
    return get_keyword_or_number(prm.get(entry), "derived");
  }
} // namespace hotpress::parameters
