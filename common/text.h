#pragma once
// Small text helpers shared by the CSV reader, the parameter patterns, the
// scene reader and the command line.

#include <string>
#include <vector>

namespace hotpress
{
  /// @p s without leading and trailing characters of @p whitespace.
  std::string trim(const std::string &s, const char *whitespace = " \t\r\n");

  /// The fields of @p text between the separators @p sep, as they are; a
  /// trailing separator gives a last empty field; "" gives no field.
  std::vector<std::string> split(const std::string &text, char sep);

  /// The fields of @p text between @p sep, trimmed, empty ones dropped
  /// ("a, b,,c" -> a, b, c): lists typed by users (--vary values, selections).
  std::vector<std::string> split_list(const std::string &text, char sep = ',');
} // namespace hotpress
