#pragma once
// A minimal JSON document builder for summary.json: objects keep insertion
// order, numbers are written to round-trip, non-finite numbers become null.

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace hotpress
{
  class Json
  {
  public:
    using Object = std::vector<std::pair<std::string, Json>>;
    using Array  = std::vector<Json>;

    Json() : value_(nullptr) {}
    Json(std::nullptr_t) : value_(nullptr) {}
    Json(bool b) : value_(b) {}
    Json(double d) : value_(d) {}
    Json(int i) : value_(static_cast<double>(i)) {}
    Json(long i) : value_(static_cast<double>(i)) {}
    Json(long long i) : value_(static_cast<double>(i)) {}
    Json(unsigned long i) : value_(static_cast<double>(i)) {}
    Json(unsigned long long i) : value_(static_cast<double>(i)) {}
    Json(unsigned i) : value_(static_cast<double>(i)) {}
    Json(const char *s) : value_(std::string(s)) {}
    Json(std::string s) : value_(std::move(s)) {}
    Json(Object o) : value_(std::move(o)) {}
    Json(Array a) : value_(std::move(a)) {}

    static Json object() { return Json(Object{}); }
    static Json array() { return Json(Array{}); }
    /// Verbatim JSON text (e.g. ParameterHandler's own JSON output).
    static Json raw(std::string text);

    /// Object member access, inserting a null member if absent.
    Json &operator[](const std::string &key);
    void  push_back(Json v);
    /// Read access (for callers of run_scene and tests): the member @p key of
    /// an object, and the value of a number (or bool, as 0/1). Both throw
    /// std::logic_error naming the key / the kind when absent or of another kind.
    const Json &at(const std::string &key) const;
    double      number() const;

    std::string dump(int indent = 2) const;

  private:
    struct Raw
    {
      std::string text;
    };
    std::variant<std::nullptr_t, bool, double, std::string, Object, Array, Raw> value_;
    void write(std::string &out, int indent, int level) const;
  };

  std::string json_escape(const std::string &s);
} // namespace hotpress
