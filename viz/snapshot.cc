// Where the standard picture is rendered (viz/snapshot.h): in this process
// when there is an X display, else in a second run of the hotpress
// executable under `xvfb-run -a` (a virtual X server that lives as long as
// that one picture).

#include "viz/snapshot.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

extern char **environ;

namespace hotpress::viz
{
  namespace fs = std::filesystem;

  namespace
  {
    /// Set in the environment of the re-run, so that it never re-runs itself.
    constexpr const char *child_marker = "HOTPRESS_SNAPSHOT_UNDER_XVFB";

    bool have_display()
    {
      const char *d = std::getenv("DISPLAY");
      return d && *d;
    }

    /// @p program on PATH, or "".
    std::string find_on_path(const std::string &program)
    {
      const char *path = std::getenv("PATH");
      std::string dirs = path ? path : "/usr/bin:/bin";
      std::size_t start = 0;
      while (start <= dirs.size())
        {
          const std::size_t end = std::min(dirs.find(':', start), dirs.size());
          const fs::path    f   = fs::path(dirs.substr(start, end - start)) / program;
          if (end > start && ::access(f.c_str(), X_OK) == 0)
            return f.string();
          start = end + 1;
        }
      return "";
    }

    std::string number_text(const double v)
    {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      return buf;
    }

    /// The environment of the re-run: ours, with the marker, without the
    /// variables of an MPI launcher (the re-run is a process of its own).
    std::vector<std::string> child_environment()
    {
      std::vector<std::string> env;
      for (char **e = environ; e && *e; ++e)
        {
          const std::string v = *e;
          if (v.rfind("OMPI_", 0) == 0 || v.rfind("PMIX_", 0) == 0 || v.rfind("PMI_", 0) == 0 ||
              v.rfind(std::string(child_marker) + "=", 0) == 0)
            continue;
          env.push_back(v);
        }
      env.push_back(std::string(child_marker) + "=1");
      return env;
    }

    /// Runs @p argv (argv[0] a path) and returns its exit code (-1: did not start or died).
    int run_and_wait(const std::vector<std::string> &argv)
    {
      std::vector<char *> args, envp;
      for (const auto &a : argv)
        args.push_back(const_cast<char *>(a.c_str()));
      args.push_back(nullptr);
      const std::vector<std::string> env = child_environment();
      for (const auto &e : env)
        envp.push_back(const_cast<char *>(e.c_str()));
      envp.push_back(nullptr);
      pid_t pid = 0;
      if (posix_spawn(&pid, argv[0].c_str(), nullptr, nullptr, args.data(), envp.data()) != 0)
        return -1;
      int status = 0;
      while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
          return -1;
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    std::string self_executable()
    {
      std::error_code ec;
      const fs::path  p = fs::read_symlink("/proc/self/exe", ec);
      return ec ? std::string() : p.string();
    }
  } // namespace

  SnapshotResult render_run_snapshot(const SnapshotRequest &request, const std::string &executable)
  {
    const SnapshotScene scene = prepare_snapshot(request); // a bad request fails here, in this process
    SnapshotResult      result{scene.output, scene.time_s, scene.notes};
    if (have_display())
      {
        render_snapshot(scene);
        return result;
      }
    if (std::getenv(child_marker))
      throw std::runtime_error("viz: xvfb-run started no X display (DISPLAY is still unset)");
    const std::string xvfb = find_on_path("xvfb-run");
    if (xvfb.empty())
      throw std::runtime_error("viz: no X display (DISPLAY is not set) and no xvfb-run to start one: "
                               "install the Debian packages xvfb and xauth "
                               "(scripts/install_dependencies.sh), or set DISPLAY");
    const std::string exe = executable.empty() ? self_executable() : executable;
    if (exe.empty() || fs::path(exe).filename().string().rfind("hotpress", 0) != 0)
      throw std::runtime_error("viz: no X display, and rendering under xvfb-run needs the hotpress "
                               "executable (this is '" + exe + "')");

    // the same picture, rendered by `hotpress snapshot` under a virtual X server
    std::vector<std::string> argv = {xvfb, "-a", "", "-s",
                                     "-screen 0 " + std::to_string(std::max(scene.width, 1280)) + "x" +
                                       std::to_string(std::max(scene.height, 1024)) + "x24",
                                     exe, "snapshot", request.run_dir, "--output", scene.output, "--quiet",
                                     "--size", std::to_string(scene.width) + "x" + std::to_string(scene.height)};
    if (request.time_min >= 0.0)
      argv.insert(argv.end(), {"--time", number_text(request.time_min)});
    if (!request.particle_field.empty())
      argv.insert(argv.end(), {"--field", request.particle_field});
    if (!request.tooling_field.empty())
      argv.insert(argv.end(), {"--tooling-field", request.tooling_field});
    // xvfb-run -a takes the first free display number from -n on; parallel
    // runs (the test suite) start at different numbers, and a lost race is retried
    int code = -1;
    for (int attempt = 0; attempt < 3 && code != 0; ++attempt)
      {
        argv[2] = "--server-num=" + std::to_string(100 + (::getpid() * 7 + attempt * 131) % 800);
        std::error_code ec;
        fs::remove(scene.output, ec);
        code = run_and_wait(argv);
        if (code == 0 && !fs::is_regular_file(scene.output))
          code = -1;
      }
    if (code != 0)
      throw std::runtime_error("viz: rendering '" + scene.output + "' under xvfb-run failed (exit code " +
                               std::to_string(code) + "; the messages above say why)");
    return result;
  }

  std::string snapshot_at_run_end(const std::string &run_dir)
  {
    try
      {
        SnapshotRequest q;
        q.run_dir = run_dir;
        render_run_snapshot(q);
        return "";
      }
    catch (const std::exception &e)
      {
        return std::string("no snapshot picture: ") + e.what();
      }
  }
} // namespace hotpress::viz
