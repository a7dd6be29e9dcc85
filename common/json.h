#pragma once
// JSON for everything hotpress writes (summary.json, --version) and reads
// (summary.json for the plots, ParameterHandler's JSON listing), through one
// library: nlohmann/json (Debian 12: nlohmann-json3-dev 3.11.2).
//
// Json is nlohmann::ordered_json with the few members the project's code
// uses on top (raw text, number(), at() by value, dump() whose indent 0 means
// compact): objects keep their insertion order, so summary.json lists its
// keys in the order the code sets them. Numbers: integers as integers,
// doubles in the shortest text that reads back to the same double (e.g. 0.99,
// not 0.98999999999999999), non-finite doubles as null.
//
// Text: strings are written as UTF-8. An invalid UTF-8 sequence (e.g. a
// Latin-1 Run/title, a label in a measured-data file) is replaced by U+FFFD
// when the document is written, and in Json::raw's input before it is parsed:
// the document stays valid JSON that every reader accepts, and a run of
// hours is not lost at its last step over one character of a title (the
// original bytes stay in scene.prm).

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace hotpress
{
  class Json;
} // namespace hotpress

// declared before Json so that the library never sees Json without it
template <>
struct nlohmann::adl_serializer<hotpress::Json>
{
  static void to_json(ordered_json &j, const hotpress::Json &v);
  static void from_json(const ordered_json &j, hotpress::Json &v);
};

namespace hotpress
{
  class Json : public nlohmann::ordered_json
  {
  public:
    using Tree   = nlohmann::ordered_json;
    using Object = std::vector<std::pair<std::string, Json>>;
    using Array  = std::vector<Json>;

    using Tree::basic_json; // null, bool, numbers, strings, arrays of values ...
    Json() = default;
    Json(const Tree &t) : Tree(t) {}
    Json(Tree &&t) : Tree(std::move(t)) {}
    /// An object with the members of @p o in their order.
    Json(Object o);

    static Json object() { return Json(Tree::object()); }
    static Json array() { return Json(Tree::array()); }
    /// The document of JSON text @p text (e.g. ParameterHandler's own JSON
    /// listing), invalid UTF-8 replaced first. Throws std::runtime_error
    /// naming the offset on a syntax error.
    static Json raw(std::string text);

    /// Read access (for callers of run_scene and tests): a copy of member
    /// @p key of an object, and the value of a number (or bool, as 0/1). Both
    /// throw std::logic_error naming the key / the kind when absent or of another kind.
    Json   at(const std::string &key) const;
    double number() const;
    /// The value at a JSON pointer (e.g. "/results/steps"_json_pointer), as the library has it.
    const Tree &at(const Tree::json_pointer &p) const { return Tree::at(p); }
    /// This document as the library's tree (for its whole reading interface).
    const Tree &tree() const { return *this; }

    /// The text of the document: @p indent spaces per level (0: one line,
    /// no spaces), invalid UTF-8 replaced by U+FFFD.
    std::string dump(int indent = 2) const;
  };

  /// A JSON string literal of @p s, quotes included (invalid UTF-8 replaced).
  std::string json_escape(const std::string &s);

  /// @p s with every invalid UTF-8 sequence replaced by U+FFFD.
  std::string valid_utf8(const std::string &s);

  /// Parses @p text; throws std::runtime_error "SOURCE: JSON syntax error at
  /// byte N: ..." on a syntax error (including invalid UTF-8).
  Json parse_json(const std::string &text, const std::string &source = "JSON");

  /// Reads and parses @p filename (throws std::runtime_error naming it).
  Json read_json_file(const std::string &filename);

  /// The number at JSON pointer @p path of @p j (e.g. "/results/heating_start_s"),
  /// or @p fallback when the value is absent, null or not a number: for
  /// readers that decide themselves what is optional.
  double number_at(const Json::Tree &j, const std::string &path, double fallback);
} // namespace hotpress

/// A Json inside a library tree is its tree (without this, the library's
/// converting constructor would take a Json for a container of values).
inline void nlohmann::adl_serializer<hotpress::Json>::to_json(ordered_json &j, const hotpress::Json &v)
{
  j = static_cast<const ordered_json &>(v);
}
inline void nlohmann::adl_serializer<hotpress::Json>::from_json(const ordered_json &j, hotpress::Json &v)
{
  v = hotpress::Json(j);
}
