// cohbench CLI — starting external programs without a shell (see process.h).
#include "cli/process.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

namespace cohbench::cli {

namespace fs = std::filesystem;

namespace {
bool is_executable_file(const fs::path& p) {
  struct stat st{};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}
}  // namespace

fs::path find_program(std::string_view name) {
  if (name.empty()) return {};
  if (name.find('/') != std::string_view::npos) return is_executable_file(fs::path(name)) ? fs::path(name) : fs::path();
  const char* env = std::getenv("PATH");
  const std::string path = env != nullptr ? env : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t colon = path.find(':', start);
    if (colon == std::string::npos) colon = path.size();
    const std::string dir = path.substr(start, colon - start);
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / std::string(name);
    if (is_executable_file(candidate)) return candidate;
    start = colon + 1;
  }
  return {};
}

int run_program(const fs::path& program, const std::vector<std::string>& args, const fs::path& cwd,
                const fs::path& log) {
  // Everything the child needs is prepared before fork: between fork and exec it calls only
  // async-signal-safe functions (open, dup2, chdir, execv, _exit).
  const std::string prog = program.string();
  std::vector<std::string> owned;
  owned.reserve(args.size() + 1);
  owned.push_back(prog);
  owned.insert(owned.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : owned) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string dir = cwd.string();
  const std::string out = log.empty() ? std::string("/dev/null") : log.string();
  const int flags = log.empty() ? O_WRONLY : (O_WRONLY | O_CREAT | O_TRUNC);

  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    if (in >= 0) ::dup2(in, STDIN_FILENO);
    const int fd = ::open(out.c_str(), flags, 0644);
    if (fd < 0) ::_exit(127);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    if (!dir.empty() && ::chdir(dir.c_str()) != 0) ::_exit(127);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status) == 127 ? -1 : WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

const fs::path& gnuplot_program() {
  static const fs::path p = find_program("gnuplot");
  return p;
}

bool run_gnuplot(const fs::path& dir, const std::string& script, const fs::path& log,
                 const std::vector<std::string>& before_script) {
  if (gnuplot_program().empty()) return false;
  std::vector<std::string> args = before_script;
  args.push_back(script);
  return run_program(gnuplot_program(), args, dir, log) == 0;
}

}  // namespace cohbench::cli
