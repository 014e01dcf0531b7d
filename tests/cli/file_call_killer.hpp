#pragma once
// Kills a program at an exact point of its writing: it runs under ptrace(2), and on entry to its
// n-th file-changing system call (write, rename, link, unlink, mkdir, fsync, truncate, an open
// that creates or truncates...) it gets SIGKILL, before that call takes effect. Stepping n over
// a run's calls reproduces every state a crash, an OOM kill or a power cut could leave on the
// way (for the kernel's view of the files). Linux x86_64 only.
#include <string>
#include <vector>

namespace roughsphere::test {

struct TracedRun {
  bool finished = false;         ///< it ran to its end (it was not killed)
  std::vector<long> file_calls;  ///< the file-changing system calls it entered, in order (numbers)
};

/// Whether system call `number` puts a file in place (rename, link and their variants).
bool is_commit_call(long number);

/// Runs `exe args...` (stdout and stderr to /dev/null) and kills it on entry to its
/// `kill_at`-th file-changing system call (counted from 1); kill_at = 0 lets it run to the end.
/// Only the program's first thread is traced; the processes it starts are not.
TracedRun run_killed_at_file_call(const std::string& exe, const std::vector<std::string>& args, int kill_at);

}  // namespace roughsphere::test
