#include "viz/gnuplot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char **environ;

namespace hotpress::viz
{
  namespace fs = std::filesystem;

  namespace
  {
    bool is_executable(const fs::path &p)
    {
      std::error_code ec;
      return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
    }

    /// @p name itself if it contains a '/', else the first match on PATH.
    std::optional<std::string> resolve(const std::string &name)
    {
      if (name.empty())
        return std::nullopt;
      if (name.find('/') != std::string::npos)
        return is_executable(name) ? std::optional<std::string>(fs::absolute(name).string())
                                    : std::nullopt;
      const char *path = std::getenv("PATH");
      std::stringstream dirs(path ? path : "/usr/bin:/bin");
      std::string       dir;
      while (std::getline(dirs, dir, ':'))
        if (!dir.empty() && is_executable(fs::path(dir) / name))
          return (fs::path(dir) / name).string();
      return std::nullopt;
    }
  } // namespace

  std::optional<Gnuplot> Gnuplot::find()
  {
    const char *override_name = std::getenv("HOTPRESS_GNUPLOT");
    const auto  exe = resolve(override_name ? override_name : "gnuplot");
    if (!exe)
      return std::nullopt;
    return Gnuplot(*exe);
  }

  std::string Gnuplot::not_found_message()
  {
    const char *override_name = std::getenv("HOTPRESS_GNUPLOT");
    if (override_name)
      return std::string("gnuplot not found: HOTPRESS_GNUPLOT='") + override_name +
             "' is not an executable (unset it to search PATH); no plots written";
    return "gnuplot not found on PATH: install it (Debian: apt-get install gnuplot-nox) or set "
           "HOTPRESS_GNUPLOT to its path; no plots written";
  }

  Gnuplot::Result Gnuplot::run_arguments(const char *const *argv,
                                          const std::string &working_directory) const
  {
    Result r;
    // stderr into a temporary file, read back after the child exits
    std::error_code ec;
    std::string     err_name =
      (fs::temp_directory_path(ec) / "hotpress_gnuplot_XXXXXX").string();
    const int err_fd = ::mkstemp(err_name.data());
    if (err_fd < 0)
      {
        r.errors = std::string("cannot create a temporary file: ") + std::strerror(errno);
        return r;
      }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, err_fd, 2);
    posix_spawn_file_actions_addclose(&actions, err_fd);
    if (!working_directory.empty())
      posix_spawn_file_actions_addchdir_np(&actions, working_directory.c_str()); // glibc >= 2.29
    pid_t     pid = 0;
    const int rc  = ::posix_spawn(&pid, executable_.c_str(), &actions, nullptr,
                                  const_cast<char *const *>(argv), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(err_fd);
    if (rc != 0)
      r.errors = "cannot start " + executable_ + ": " + std::strerror(rc);
    else
      {
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
          ;
        if (WIFEXITED(status))
          r.exit_code = WEXITSTATUS(status);
        r.ok = WIFEXITED(status) && r.exit_code == 0;
        std::ifstream     in(err_name);
        std::stringstream ss;
        ss << in.rdbuf();
        r.errors = ss.str();
        if (WIFSIGNALED(status))
          r.errors += "gnuplot was killed by signal " + std::to_string(WTERMSIG(status)) + "\n";
      }
    ::unlink(err_name.c_str());
    return r;
  }

  Gnuplot::Result Gnuplot::run(const std::string &script_file,
                                const std::string &working_directory) const
  {
    const char *argv[] = {executable_.c_str(), script_file.c_str(), nullptr};
    return run_arguments(argv, working_directory);
  }

  bool Gnuplot::has_pngcairo() const
  {
    const char *argv[] = {executable_.c_str(), "-e", "set terminal pngcairo", nullptr};
    return run_arguments(argv, "").ok;
  }

  std::string gnuplot_quote(const std::string &text)
  {
    std::string q = "'";
    for (const char c : text)
      q += c == '\'' ? std::string("''") : std::string(1, c);
    return q + "'";
  }
} // namespace hotpress::viz
