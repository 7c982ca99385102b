#include "candidate_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

extern char** environ;

namespace celldda::gate {

namespace {

using Clock = std::chrono::steady_clock;

// An owned descriptor, closed once.
class Descriptor {
 public:
  Descriptor() = default;
  ~Descriptor() { reset(); }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }
  void reset(int fd = -1) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_ = -1;
};

// Pipes are close-on-exec, so that a candidate started by another thread never inherits them
// (it would hold this candidate's input open and it would never see the end of it).
bool make_pipe(Descriptor& read_end, Descriptor& write_end) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return false;
  read_end.reset(fds[0]);
  write_end.reset(fds[1]);
  return true;
}

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>(std::min<long long>(left, 1000));
}

}  // namespace

std::string ProcessEnd::describe(double timeout_seconds) const {
  if (timed_out) {
    char text[96];
    std::snprintf(text, sizeof text, "no answer within %g s (killed)", timeout_seconds);
    return text;
  }
  if (signal != 0) return "signal " + std::to_string(signal) + " (SIG" + sigabbrev_np(signal) + ")";
  // A shell (a wrapper script, a pyenv shim) reports its child's death by signal s as 128 + s.
  if (exit_status > 128 && exit_status < 128 + NSIG)
    return "exit status " + std::to_string(exit_status) + " (signal " + std::to_string(exit_status - 128) + " (SIG" +
           sigabbrev_np(exit_status - 128) + ") in a shell)";
  return "exit status " + std::to_string(exit_status);
}

ProcessEnd run_candidate_process(const std::string& command, const std::vector<std::string>& lines,
                                 double timeout_seconds, const std::string& stderr_path, AnswerStream& answers) {
  ProcessEnd end;
  Descriptor input_read, input_write, output_read, output_write;
  if (!make_pipe(input_read, input_write) || !make_pipe(output_read, output_write)) {
    end.exit_status = 127;
    return end;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, input_read.get(), 0);
  posix_spawn_file_actions_adddup2(&actions, output_write.get(), 1);
  posix_spawn_file_actions_addopen(&actions, 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setpgroup(&attributes, 0);  // its own group: a timeout kills its children too
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, "/bin/sh", &actions, &attributes, const_cast<char**>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  input_read.reset();
  output_write.reset();
  if (spawned != 0) {
    end.exit_status = 127;
    return end;
  }

  std::string pending;
  for (const std::string& line : lines) pending += line + "\n";
  std::size_t written = 0;
  if (pending.empty()) input_write.reset();
  else fcntl(input_write.get(), F_SETFL, O_NONBLOCK);
  std::string partial;  // output after the last newline
  char buffer[1 << 16];
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_seconds));
  bool output_open = true;
  while (output_open) {
    if (Clock::now() >= deadline) {
      end.timed_out = true;
      break;
    }
    pollfd fds[2] = {{output_read.get(), POLLIN, 0}, {input_write.get(), POLLOUT, 0}};
    const nfds_t count = input_write.get() >= 0 ? 2 : 1;
    if (::poll(fds, count, remaining_ms(deadline)) < 0 && errno != EINTR) break;
    if (count == 2 && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n = ::write(input_write.get(), pending.data() + written, pending.size() - written);
      if (n > 0) written += static_cast<std::size_t>(n);
      // EPIPE: it stopped reading (or died); what it answered still counts.
      if ((n < 0 && errno != EAGAIN && errno != EINTR) || written == pending.size()) input_write.reset();
    }
    if (fds[0].revents & (POLLIN | POLLERR | POLLHUP)) {
      const ssize_t n = ::read(output_read.get(), buffer, sizeof buffer);
      if (n <= 0) {
        if (n == 0 || (errno != EINTR && errno != EAGAIN)) output_open = false;
        continue;
      }
      std::size_t start = 0;
      for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
        if (buffer[i] != '\n') continue;
        partial.append(buffer + start, i - start);
        answers.feed(partial);
        partial.clear();
        start = i + 1;
      }
      partial.append(buffer + start, static_cast<std::size_t>(n) - start);
      // A line longer than any answer line can be is garbage; keep the memory bounded.
      if (partial.size() > 4096) {
        answers.feed(partial.substr(0, 4096));
        partial.clear();
      }
    }
  }
  if (!partial.empty() && !end.timed_out) answers.feed(partial);  // a last line without newline
  input_write.reset();
  output_read.reset();
  // Its output is closed; give it until the deadline to exit, then kill the group.
  int status = 0;
  while (!end.timed_out) {
    const pid_t waited = ::waitpid(pid, &status, WNOHANG);
    if (waited == pid || (waited < 0 && errno != EINTR)) break;
    if (Clock::now() >= deadline) end.timed_out = true;
    else std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (end.timed_out) {
    ::kill(-pid, SIGKILL);  // the shell and whatever it started in its group
    ::waitpid(pid, &status, 0);
    return end;
  }
  if (WIFSIGNALED(status)) end.signal = WTERMSIG(status);
  else if (WIFEXITED(status)) end.exit_status = WEXITSTATUS(status);
  ::kill(-pid, SIGKILL);  // anything it left running in its group
  return end;
}

}  // namespace celldda::gate
