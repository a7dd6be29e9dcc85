#include "common/json_writer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hotpress
{
  Json Json::raw(std::string text)
  {
    Json j;
    j.value_ = Raw{std::move(text)};
    return j;
  }

  const Json &Json::at(const std::string &key) const
  {
    if (const auto *o = std::get_if<Object>(&value_))
      for (const auto &[k, v] : *o)
        if (k == key)
          return v;
    throw std::logic_error("Json: no member '" + key + "'");
  }

  double Json::number() const
  {
    if (const auto *d = std::get_if<double>(&value_))
      return *d;
    if (const auto *b = std::get_if<bool>(&value_))
      return *b ? 1.0 : 0.0;
    throw std::logic_error("Json: number() on a value that is not a number");
  }

  Json &Json::operator[](const std::string &key)
  {
    if (std::holds_alternative<std::nullptr_t>(value_))
      value_ = Object{};
    auto *o = std::get_if<Object>(&value_);
    if (!o)
      throw std::logic_error("Json: operator[] on a non-object");
    for (auto &[k, v] : *o)
      if (k == key)
        return v;
    o->emplace_back(key, Json());
    return o->back().second;
  }

  void Json::push_back(Json v)
  {
    if (std::holds_alternative<std::nullptr_t>(value_))
      value_ = Array{};
    auto *a = std::get_if<Array>(&value_);
    if (!a)
      throw std::logic_error("Json: push_back on a non-array");
    a->push_back(std::move(v));
  }

  std::string json_escape(const std::string &s)
  {
    std::string out = "\"";
    for (const unsigned char c : s)
      switch (c)
        {
          case '"': out += "\\\""; break;
          case '\\': out += "\\\\"; break;
          case '\n': out += "\\n"; break;
          case '\r': out += "\\r"; break;
          case '\t': out += "\\t"; break;
          default:
            if (c < 0x20)
              {
                char buf[8];
                std::snprintf(buf, sizeof(buf), "\\u%04x", c);
                out += buf;
              }
            else
              out += static_cast<char>(c);
        }
    return out + "\"";
  }

  void Json::write(std::string &out, const int indent, const int level) const
  {
    const std::string pad(static_cast<std::size_t>(indent * (level + 1)), ' ');
    const std::string pad_end(static_cast<std::size_t>(indent * level), ' ');
    const char       *nl = indent > 0 ? "\n" : "";
    if (std::holds_alternative<std::nullptr_t>(value_))
      out += "null";
    else if (const auto *b = std::get_if<bool>(&value_))
      out += *b ? "true" : "false";
    else if (const auto *d = std::get_if<double>(&value_))
      {
        if (!std::isfinite(*d))
          out += "null";
        else
          {
            char buf[40];
            std::snprintf(buf, sizeof(buf), "%.17g", *d);
            out += buf;
          }
      }
    else if (const auto *s = std::get_if<std::string>(&value_))
      out += json_escape(*s);
    else if (const auto *r = std::get_if<Raw>(&value_))
      out += r->text;
    else if (const auto *o = std::get_if<Object>(&value_))
      {
        if (o->empty())
          {
            out += "{}";
            return;
          }
        out += "{";
        out += nl;
        for (std::size_t k = 0; k < o->size(); ++k)
          {
            out += pad + json_escape((*o)[k].first) + (indent > 0 ? ": " : ":");
            (*o)[k].second.write(out, indent, level + 1);
            out += (k + 1 < o->size() ? "," : "");
            out += nl;
          }
        out += pad_end + "}";
      }
    else if (const auto *a = std::get_if<Array>(&value_))
      {
        if (a->empty())
          {
            out += "[]";
            return;
          }
        out += "[";
        out += nl;
        for (std::size_t k = 0; k < a->size(); ++k)
          {
            out += pad;
            (*a)[k].write(out, indent, level + 1);
            out += (k + 1 < a->size() ? "," : "");
            out += nl;
          }
        out += pad_end + "]";
      }
  }

  std::string Json::dump(const int indent) const
  {
    std::string out;
    write(out, indent, 0);
    return out;
  }
} // namespace hotpress
