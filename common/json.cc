#include "common/json.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hotpress
{
  namespace
  {
    constexpr auto replace_invalid = Json::Tree::error_handler_t::replace;
  } // namespace

  Json::Json(Object o) : Tree(Tree::object())
  {
    for (auto &[key, value] : o)
      (*this)[key] = std::move(value);
  }

  Json Json::raw(std::string text)
  {
    return parse_json(valid_utf8(text), "Json::raw");
  }

  Json Json::at(const std::string &key) const
  {
    if (is_object())
      if (const auto it = find(key); it != end())
        return Json(*it);
    throw std::logic_error("Json: no member '" + key + "'");
  }

  double Json::number() const
  {
    if (is_number())
      return get<double>();
    if (is_boolean())
      return get<bool>() ? 1.0 : 0.0;
    throw std::logic_error("Json: number() on a value that is not a number");
  }

  std::string Json::dump(const int indent) const
  {
    // nlohmann's indent 0 still breaks lines; ours means one line (-1 there)
    return Tree::dump(indent > 0 ? indent : -1, ' ', false, replace_invalid);
  }

  std::string json_escape(const std::string &s)
  {
    return Json::Tree(s).dump(-1, ' ', false, replace_invalid);
  }

  std::string valid_utf8(const std::string &s)
  {
    // the library's own check: write the string as a literal with the
    // replacing error handler, read the literal back
    return Json::Tree::parse(json_escape(s)).get<std::string>();
  }

  Json parse_json(const std::string &text, const std::string &source)
  {
    try
      {
        return Json(Json::Tree::parse(text));
      }
    catch (const Json::Tree::parse_error &e)
      {
        // e.what(): "[json.exception.parse_error.101] parse error at line L, column C: ..."
        std::string what = e.what();
        if (const auto p = what.find("] "); p != std::string::npos)
          what = what.substr(p + 2);
        throw std::runtime_error(source + ": JSON syntax error at byte " + std::to_string(e.byte) +
                                 ": " + what);
      }
  }

  Json read_json_file(const std::string &filename)
  {
    std::ifstream in(filename, std::ios::binary);
    if (!in)
      throw std::runtime_error("cannot open '" + filename + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parse_json(ss.str(), filename);
  }

  double number_at(const Json::Tree &j, const std::string &path, const double fallback)
  {
    const Json::Tree::json_pointer p(path);
    if (!j.contains(p))
      return fallback;
    const Json::Tree &v = j.at(p);
    return v.is_number() ? v.get<double>() : fallback;
  }
} // namespace hotpress
