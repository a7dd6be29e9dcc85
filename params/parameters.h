#pragma once
// Patterns and helpers shared by every scene subsection (fem/ and coupling/):
// numbers with a unit and an open or closed range, piecewise-linear tables
// written "x:y, x:y", and entries that are either "derived" (computed from
// physics, see material/niai_material.h) or a number. Descriptions are written for
// a process engineer: they are what an error message says is allowed.

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include "common/piecewise_linear.h"

#include <memory>
#include <optional>
#include <string>

namespace hotpress::parameters
{
  namespace Patterns = dealii::Patterns;

  /// A real number with a unit, in a range whose ends may be open or closed.
  class Number : public Patterns::PatternBase
  {
  public:
    enum class End
    {
      closed,
      open
    };
    Number(double lower, double upper, std::string unit, End lower_end = End::closed,
           End upper_end = End::closed);
    bool                         match(const std::string &s) const override;
    std::string                  description(OutputStyle style = Machine) const override;
    std::unique_ptr<PatternBase> clone() const override;

  private:
    double      lower_, upper_;
    std::string unit_;
    End         lower_end_, upper_end_;
  };

  /// Shorthands: (0, upper], [0, upper], [lower, upper].
  Number positive(double upper, const std::string &unit);
  Number non_negative(double upper, const std::string &unit);
  Number in_range(double lower, double upper, const std::string &unit);

  /// "x:y, x:y, ..." with x strictly increasing and both coordinates in range.
  class Table : public Patterns::PatternBase
  {
  public:
    Table(std::string x_name, double x_lower, double x_upper, std::string y_name,
          double y_lower, double y_upper);
    bool                         match(const std::string &s) const override;
    std::string                  description(OutputStyle style = Machine) const override;
    std::unique_ptr<PatternBase> clone() const override;

  private:
    std::string x_name_, y_name_;
    double      x_lower_, x_upper_, y_lower_, y_upper_;
  };

  /// Parses a table text that matched Table; throws std::invalid_argument.
  PiecewiseLinear parse_table(const std::string &text, const std::string &what);
  /// The text form of a table (inverse of parse_table).
  std::string table_text(const PiecewiseLinear &t);

  /// A keyword (e.g. "derived", "rigid") or a number in range.
  class KeywordOrNumber : public Patterns::PatternBase
  {
  public:
    KeywordOrNumber(std::string keyword, std::string meaning, Number number);
    bool                         match(const std::string &s) const override;
    std::string                  description(OutputStyle style = Machine) const override;
    std::unique_ptr<PatternBase> clone() const override;

  private:
    std::string keyword_, meaning_;
    Number      number_;
  };

  /// "derived" (computed from physical constants) or a number in range.
  KeywordOrNumber DerivedOrNumber(Number number);

  /// nullopt for the keyword, the number otherwise.
  std::optional<double> get_keyword_or_number(const std::string &text, const std::string &keyword);
  /// nullopt for "derived", the number otherwise.
  std::optional<double> get_derived_or_number(const dealii::ParameterHandler &prm,
                                              const std::string              &entry);

  /// A choice list that drives the pattern, the help text and the parsing:
  /// each value with its meaning. Used as `Choices<Enum>{{"name", value, "doc"}, ...}`.
  template <typename Enum>
  struct Choices
  {
    struct Item
    {
      std::string name;
      Enum        value;
      std::string doc;
    };
    std::vector<Item> items;

    Patterns::Selection pattern() const
    {
      std::string s;
      for (const auto &i : items)
        s += (s.empty() ? "" : "|") + i.name;
      return Patterns::Selection(s);
    }
    std::string doc() const
    {
      std::string s;
      for (const auto &i : items)
        s += "\n  " + i.name + ": " + i.doc;
      return s;
    }
    Enum parse(const std::string &s) const
    {
      for (const auto &i : items)
        if (i.name == s)
          return i.value;
      throw std::invalid_argument("'" + s + "' is not one of the choices");
    }
    const std::string &name(const Enum e) const
    {
      for (const auto &i : items)
        if (i.value == e)
          return i.name;
      throw std::logic_error("Choices: value without a name");
    }
  };

  /// Declares a choice entry whose documentation lists the choices.
  template <typename Enum>
  void declare_choice(dealii::ParameterHandler &prm, const std::string &entry,
                      const std::string &default_value, const Choices<Enum> &choices,
                      const std::string &doc)
  {
    prm.declare_entry(entry, default_value, choices.pattern(), doc + choices.doc());
  }
} // namespace hotpress::parameters
