#pragma once
// A small JSON reader for what the plots take from summary.json (the project
// writes JSON with common/json_writer.h but had no reader). It parses the
// whole RFC 8259 grammar (objects, arrays, strings with escapes including
// \uXXXX and surrogate pairs, numbers, true, false, null) into a tree, so
// that a summary written by any version is read robustly, not by pattern
// matching; lookups of absent members or of the wrong type return null
// values, so callers decide what is optional.

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace hotpress::viz
{
  class JsonValue
  {
  public:
    enum class Type
    {
      null,
      boolean,
      number,
      string,
      array,
      object
    };

    JsonValue() = default;
    Type type() const { return type_; }
    bool is_null() const { return type_ == Type::null; }
    bool is_number() const { return type_ == Type::number; }
    bool is_string() const { return type_ == Type::string; }
    bool is_array() const { return type_ == Type::array; }
    bool is_object() const { return type_ == Type::object; }

    /// The number, or @p fallback if this is not a number (null, absent, ...).
    double number(double fallback) const { return is_number() ? number_ : fallback; }
    bool   boolean(bool fallback) const { return type_ == Type::boolean ? boolean_ : fallback; }
    const std::string &string() const { return string_; }
    /// Member @p key of an object (a null value if absent or not an object).
    const JsonValue &operator[](const std::string &key) const;
    /// Element @p k of an array (a null value if out of range or not an array).
    const JsonValue &operator[](std::size_t k) const;
    std::size_t size() const { return is_array() ? array_.size() : is_object() ? object_.size() : 0; }
    /// Member names of an object, in file order.
    std::vector<std::string> keys() const;

  private:
    friend class JsonParser;
    Type                                           type_ = Type::null;
    bool                                           boolean_ = false;
    double                                         number_  = 0.0;
    std::string                                    string_;
    std::vector<JsonValue>                         array_;
    std::vector<std::pair<std::string, JsonValue>> object_;
  };

  /// Parses @p text; throws std::runtime_error with the offset and what was
  /// expected (prefixed by @p source) on a syntax error.
  JsonValue parse_json(const std::string &text, const std::string &source = "JSON");

  /// Reads and parses @p filename (throws std::runtime_error).
  JsonValue read_json_file(const std::string &filename);
} // namespace hotpress::viz
