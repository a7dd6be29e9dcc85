#include "viz/json_reader.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hotpress::viz
{
  namespace
  {
    const JsonValue &null_value()
    {
      static const JsonValue v;
      return v;
    }

    void append_utf8(std::string &out, const unsigned long cp)
    {
      if (cp < 0x80)
        out += static_cast<char>(cp);
      else if (cp < 0x800)
        {
          out += static_cast<char>(0xC0 | (cp >> 6));
          out += static_cast<char>(0x80 | (cp & 0x3F));
        }
      else if (cp < 0x10000)
        {
          out += static_cast<char>(0xE0 | (cp >> 12));
          out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
          out += static_cast<char>(0x80 | (cp & 0x3F));
        }
      else
        {
          out += static_cast<char>(0xF0 | (cp >> 18));
          out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
          out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
          out += static_cast<char>(0x80 | (cp & 0x3F));
        }
    }
  } // namespace

  const JsonValue &JsonValue::operator[](const std::string &key) const
  {
    if (is_object())
      for (const auto &[k, v] : object_)
        if (k == key)
          return v;
    return null_value();
  }

  const JsonValue &JsonValue::operator[](const std::size_t k) const
  {
    return is_array() && k < array_.size() ? array_[k] : null_value();
  }

  std::vector<std::string> JsonValue::keys() const
  {
    std::vector<std::string> k;
    for (const auto &m : object_)
      k.push_back(m.first);
    return k;
  }

  /// Recursive descent over the JSON grammar (RFC 8259).
  class JsonParser
  {
  public:
    JsonParser(const std::string &text, const std::string &source) : s_(text), source_(source) {}

    JsonValue document()
    {
      JsonValue v = value(0);
      skip_space();
      if (pos_ != s_.size())
        fail("end of the document");
      return v;
    }

  private:
    static constexpr int max_depth = 512;

    [[noreturn]] void fail(const std::string &expected) const
    {
      throw std::runtime_error(source_ + ": JSON syntax error at offset " + std::to_string(pos_) +
                               ": expected " + expected);
    }
    void skip_space()
    {
      while (pos_ < s_.size() &&
             (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r'))
        ++pos_;
    }
    bool consume(const char c)
    {
      skip_space();
      if (pos_ < s_.size() && s_[pos_] == c)
        return ++pos_, true;
      return false;
    }
    void literal(const char *word)
    {
      for (const char *c = word; *c; ++c, ++pos_)
        if (pos_ >= s_.size() || s_[pos_] != *c)
          fail(std::string("'") + word + "'");
    }

    JsonValue value(const int depth)
    {
      if (depth > max_depth)
        fail("less nesting");
      skip_space();
      if (pos_ >= s_.size())
        fail("a value");
      JsonValue v;
      const char c = s_[pos_];
      if (c == '{')
        {
          ++pos_;
          v.type_ = JsonValue::Type::object;
          if (consume('}'))
            return v;
          do
            {
              skip_space();
              if (pos_ >= s_.size() || s_[pos_] != '"')
                fail("a member name");
              std::string key = string();
              if (!consume(':'))
                fail("':'");
              v.object_.emplace_back(std::move(key), value(depth + 1));
            }
          while (consume(','));
          if (!consume('}'))
            fail("',' or '}'");
        }
      else if (c == '[')
        {
          ++pos_;
          v.type_ = JsonValue::Type::array;
          if (consume(']'))
            return v;
          do
            v.array_.push_back(value(depth + 1));
          while (consume(','));
          if (!consume(']'))
            fail("',' or ']'");
        }
      else if (c == '"')
        {
          v.type_   = JsonValue::Type::string;
          v.string_ = string();
        }
      else if (c == 't')
        literal("true"), v.type_ = JsonValue::Type::boolean, v.boolean_ = true;
      else if (c == 'f')
        literal("false"), v.type_ = JsonValue::Type::boolean, v.boolean_ = false;
      else if (c == 'n')
        literal("null");
      else if (c == '-' || (c >= '0' && c <= '9'))
        {
          v.type_   = JsonValue::Type::number;
          v.number_ = number();
        }
      else
        fail("a value");
      return v;
    }

    double number()
    {
      // validate the JSON number grammar, then convert with strtod
      const std::size_t start = pos_;
      auto digits = [&] {
        const std::size_t d = pos_;
        while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9')
          ++pos_;
        return pos_ > d;
      };
      if (s_[pos_] == '-')
        ++pos_;
      if (pos_ < s_.size() && s_[pos_] == '0')
        ++pos_;
      else if (!digits())
        fail("digits");
      if (pos_ < s_.size() && s_[pos_] == '.')
        {
          ++pos_;
          if (!digits())
            fail("digits after '.'");
        }
      if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E'))
        {
          ++pos_;
          if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-'))
            ++pos_;
          if (!digits())
            fail("exponent digits");
        }
      // strtod of text that matched the grammar (overflow gives +-HUGE_VAL)
      return std::strtod(s_.substr(start, pos_ - start).c_str(), nullptr);
    }

    unsigned long hex4()
    {
      if (pos_ + 4 > s_.size())
        fail("four hex digits");
      unsigned long v = 0;
      for (int k = 0; k < 4; ++k, ++pos_)
        {
          const char c = s_[pos_];
          v <<= 4;
          if (c >= '0' && c <= '9')
            v |= static_cast<unsigned long>(c - '0');
          else if (c >= 'a' && c <= 'f')
            v |= static_cast<unsigned long>(c - 'a' + 10);
          else if (c >= 'A' && c <= 'F')
            v |= static_cast<unsigned long>(c - 'A' + 10);
          else
            fail("a hex digit");
        }
      return v;
    }

    std::string string()
    {
      ++pos_; // the opening quote
      std::string out;
      for (;;)
        {
          if (pos_ >= s_.size())
            fail("'\"' closing the string");
          const char c = s_[pos_++];
          if (c == '"')
            return out;
          if (static_cast<unsigned char>(c) < 0x20)
            fail("no control character in a string");
          if (c != '\\')
            {
              out += c;
              continue;
            }
          if (pos_ >= s_.size())
            fail("an escape");
          switch (s_[pos_++])
            {
              case '"': out += '"'; break;
              case '\\': out += '\\'; break;
              case '/': out += '/'; break;
              case 'b': out += '\b'; break;
              case 'f': out += '\f'; break;
              case 'n': out += '\n'; break;
              case 'r': out += '\r'; break;
              case 't': out += '\t'; break;
              case 'u':
                {
                  unsigned long cp = hex4();
                  if (cp >= 0xD800 && cp < 0xDC00) // a surrogate pair
                    {
                      if (pos_ + 2 > s_.size() || s_[pos_] != '\\' || s_[pos_ + 1] != 'u')
                        fail("the low surrogate of a pair");
                      pos_ += 2;
                      const unsigned long lo = hex4();
                      if (lo < 0xDC00 || lo >= 0xE000)
                        fail("a low surrogate");
                      cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                    }
                  append_utf8(out, cp);
                  break;
                }
              default: fail("a valid escape");
            }
        }
    }

    const std::string &s_;
    std::string        source_;
    std::size_t        pos_ = 0;
  };

  JsonValue parse_json(const std::string &text, const std::string &source)
  {
    return JsonParser(text, source).document();
  }

  JsonValue read_json_file(const std::string &filename)
  {
    std::ifstream in(filename, std::ios::binary);
    if (!in)
      throw std::runtime_error("cannot open '" + filename + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parse_json(ss.str(), filename);
  }
} // namespace hotpress::viz
