#include "common/text.h"

namespace hotpress
{
  std::string trim(const std::string &s, const char *whitespace)
  {
    const auto b = s.find_first_not_of(whitespace);
    if (b == std::string::npos)
      return "";
    const auto e = s.find_last_not_of(whitespace);
    return s.substr(b, e - b + 1);
  }

  std::vector<std::string> split(const std::string &text, const char sep)
  {
    std::vector<std::string> out;
    if (text.empty())
      return out;
    std::string::size_type start = 0;
    for (;;)
      {
        const auto end = text.find(sep, start);
        out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
        if (end == std::string::npos)
          return out;
        start = end + 1;
      }
  }

  std::vector<std::string> split_list(const std::string &text, const char sep)
  {
    std::vector<std::string> out;
    for (const auto &f : split(text, sep))
      if (auto t = trim(f); !t.empty())
        out.push_back(std::move(t));
    return out;
  }
} // namespace hotpress
