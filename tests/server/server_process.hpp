// The real hyposcope-server executable as a child process, for the tests where signals, the
// process's own SIGPIPE handling and real disconnects matter: start it on a free port, connect
// raw sockets to it, wait for it to exit.
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <regex>
#include <string>
#include <thread>
#include <vector>

namespace hyposcope::testing {

struct Child {
  pid_t pid = -1;
  int out = -1;  // its stdout
  int port = 0;
};

// Starts hyposcope-server with args, stderr into `log`, and reads the port it prints.
inline Child spawnServer(const std::vector<std::string>& args, const std::filesystem::path& log) {
  Child c;
  int pipeFd[2];
  if (::pipe(pipeFd) != 0) return c;
  c.pid = ::fork();
  if (c.pid == 0) {
    ::dup2(pipeFd[1], 1);
    const int err = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(err, 2);
    ::close(pipeFd[0]);
    std::vector<std::string> argv{HYPOSCOPE_SERVER};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> raw;
    for (auto& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    ::execv(raw[0], raw.data());
    ::_exit(127);
  }
  ::close(pipeFd[1]);
  c.out = pipeFd[0];
  std::string line;
  char ch = 0;
  while (::read(c.out, &ch, 1) == 1 && ch != '\n') line += ch;
  std::smatch m;
  if (std::regex_search(line, m, std::regex(R"(http://127\.0\.0\.1:(\d+)/)"))) c.port = std::stoi(m[1]);
  return c;
}

// The exit code once it exits within `seconds` (-1: killed by a signal, -2: still running).
inline int waitExit(pid_t pid, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return -2;
}

// A connected socket (-1 when refused). receiveBuffer > 0 shrinks the socket's receive buffer
// before connecting, so a client that reads slowly makes the server wait on its writes.
inline int connectTo(int port, int receiveBuffer = 0) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (receiveBuffer > 0) ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &receiveBuffer, sizeof receiveBuffer);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// True while the child has not exited (it is not reaped here).
inline bool stillRunning(pid_t pid) {
  siginfo_t info{};
  return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == 0;
}

}  // namespace hyposcope::testing
