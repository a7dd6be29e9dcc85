#pragma once
// Runs the hotpress executable and captures exit code and output.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace hotpress::testing
{
  struct Result
  {
    int         code;
    std::string output; ///< stdout and stderr together
  };

  inline std::string shell_quote(const std::string &s)
  {
    std::string q = "'";
    for (const char c : s)
      q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  }

  /// Runs `hotpress ARGS...` from the source directory.
  inline Result run_hotpress(const std::vector<std::string> &args)
  {
    std::string cmd = std::string("cd ") + shell_quote(HOTPRESS_SOURCE_DIR) + " && " +
                      shell_quote(HOTPRESS_EXECUTABLE);
    for (const auto &a : args)
      cmd += " " + shell_quote(a);
    cmd += " 2>&1";
    FILE *p = popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf;
    while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p))
      out.append(buf.data(), n);
    const int status = pclose(p);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
  }

  /// A fresh temporary directory path (not created).
  inline std::string temp_path(const std::string &name)
  {
    const auto p = std::filesystem::temp_directory_path() /
                   ("hotpress_test_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(p);
    return p.string();
  }

  inline std::string write_scene(const std::string &name, const std::string &text)
  {
    const std::string file = temp_path(name) + ".prm";
    std::ofstream(file) << text;
    return file;
  }

  inline bool contains(const std::string &s, const std::string &what)
  {
    return s.find(what) != std::string::npos;
  }
} // namespace hotpress::testing
