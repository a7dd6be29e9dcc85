#pragma once
// Inside the scene layer: reading ONE subsection of a parsed scene. Each
// parse() reads its own subsection through a Section and nothing else; the
// values one subsection gives another are passed in link_sections()
// (scene_file.cc), after every subsection is parsed.

#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <string>
#include <vector>

namespace hotpress::scene
{
  /// Path-based reading of one subsection (ParameterHandler's const getters).
  struct Section
  {
    const dealii::ParameterHandler &prm;
    std::vector<std::string>        path;
    std::string text(const std::string &e) const { return prm.get(path, e); }
    double      number(const std::string &e) const { return prm.get_double(path, e); }
    long        integer(const std::string &e) const { return prm.get_integer(path, e); }
    bool        flag(const std::string &e) const { return prm.get_bool(path, e); }
  };

  /// @p file relative to @p dir (the scene file's directory) unless absolute; empty stays empty.
  inline std::string resolve(const std::string &file, const std::string &dir)
  {
    if (file.empty())
      return file;
    const std::filesystem::path p(file);
    return p.is_absolute() ? p.string() : (std::filesystem::path(dir) / p).lexically_normal().string();
  }
} // namespace hotpress::scene
