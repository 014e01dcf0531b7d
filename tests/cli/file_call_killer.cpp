#include "file_call_killer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/ptrace.h>
#include <sys/syscall.h>
#include <sys/user.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <stdexcept>

namespace roughsphere::test {
namespace {

#if !defined(__x86_64__)
#error "file_call_killer reads x86_64 registers"
#endif

bool creates_or_truncates(unsigned long long flags) {
  return (flags & (O_CREAT | O_TRUNC | O_WRONLY | O_RDWR)) != 0;
}

// Whether a system call (number and arguments as on entry) changes files.
bool changes_files(const user_regs_struct& r) {
  switch (r.orig_rax) {
    case SYS_write: case SYS_pwrite64: case SYS_writev: case SYS_pwritev: case SYS_pwritev2:
    case SYS_rename: case SYS_renameat: case SYS_renameat2: case SYS_link: case SYS_linkat:
    case SYS_unlink: case SYS_unlinkat: case SYS_mkdir: case SYS_mkdirat: case SYS_rmdir:
    case SYS_fsync: case SYS_fdatasync: case SYS_ftruncate: case SYS_truncate: case SYS_creat:
    case SYS_fchmod: case SYS_chmod: case SYS_fchmodat:
      return true;
    case SYS_open: return creates_or_truncates(r.rsi);
    case SYS_openat: return creates_or_truncates(r.rdx);
    default: return false;
  }
}

}  // namespace

bool is_commit_call(long number) {
  return number == SYS_rename || number == SYS_renameat || number == SYS_renameat2 || number == SYS_link ||
         number == SYS_linkat;
}

TracedRun run_killed_at_file_call(const std::string& exe, const std::vector<std::string>& args, int kill_at) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, STDOUT_FILENO);
    ::dup2(devnull, STDERR_FILENO);
    // LeakSanitizer cannot run under ptrace; the sanitizer build's other checks stay on.
    const char* asan = std::getenv("ASAN_OPTIONS");
    const std::string options = std::string(asan ? asan : "") + (asan ? ":" : "") + "detect_leaks=0";
    ::setenv("ASAN_OPTIONS", options.c_str(), 1);
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::ptrace(PTRACE_TRACEME, 0, nullptr, nullptr);
    ::raise(SIGSTOP);  // the parent sets its options, then lets the exec happen
    ::execv(exe.c_str(), argv.data());
    std::_Exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid || !WIFSTOPPED(status))
    throw std::runtime_error("the traced child did not stop");
  ::ptrace(PTRACE_SETOPTIONS, pid, nullptr,
           reinterpret_cast<void*>(PTRACE_O_TRACESYSGOOD | PTRACE_O_TRACEEXEC | PTRACE_O_EXITKILL));
  TracedRun run;
  int deliver = 0;
  for (;;) {
    if (::ptrace(PTRACE_SYSCALL, pid, nullptr, reinterpret_cast<void*>(static_cast<long>(deliver))) != 0)
      throw std::runtime_error("ptrace(PTRACE_SYSCALL) failed");
    deliver = 0;
    if (::waitpid(pid, &status, 0) != pid) throw std::runtime_error("waitpid failed");
    if (WIFEXITED(status) || WIFSIGNALED(status)) {
      run.finished = true;
      return run;
    }
    if (!WIFSTOPPED(status)) continue;
    const int sig = WSTOPSIG(status);
    if (sig == (SIGTRAP | 0x80)) {  // a system-call stop: entry when rax still holds -ENOSYS
      user_regs_struct regs{};
      ::ptrace(PTRACE_GETREGS, pid, nullptr, &regs);
      const bool entry = static_cast<long long>(regs.rax) == -ENOSYS;
      if (!entry || !changes_files(regs)) continue;
      run.file_calls.push_back(static_cast<long>(regs.orig_rax));
      if (static_cast<int>(run.file_calls.size()) == kill_at) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        return run;
      }
    } else if (sig == SIGTRAP && (status >> 16) != 0) {
      // a ptrace event (the exec): nothing to deliver
    } else {
      deliver = sig;  // a real signal for the program: pass it on
    }
  }
}

}  // namespace roughsphere::test
