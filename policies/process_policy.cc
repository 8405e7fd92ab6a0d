// External-process plug-ins: the child's stdin and stdout are one end of a socket pair, so writes
// to a dead child fail with EPIPE (MSG_NOSIGNAL) instead of killing us with SIGPIPE, and every
// read and write waits with poll() against a deadline, so a hung child is a timeout, not a hang.

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "policies/plugin_policy.h"

extern char** environ;

namespace unipoint {
namespace {

constexpr std::uint32_t kProtocolVersion = 1;
constexpr std::uint32_t kOpAct = 1, kOpReset = 2, kOpClose = 3;

using Clock = std::chrono::steady_clock;

// Why an exchange with the child failed.
struct WireFault {
  PolicyStatus status;
  std::string message;
};

std::string describe_exit(int wstatus) {
  if (WIFEXITED(wstatus)) return "exited with status " + std::to_string(WEXITSTATUS(wstatus));
  if (WIFSIGNALED(wstatus))
    return "was killed by signal " + std::to_string(WTERMSIG(wstatus)) + " (" +
           strsignal(WTERMSIG(wstatus)) + ")";
  return "stopped";
}

class ProcessPolicy final : public Policy {
 public:
  ProcessPolicy(std::vector<std::string> argv, ProcessPolicyOptions options)
      : argv_(std::move(argv)), options_(options) {
    for (const auto& a : argv_) command_ += (command_.empty() ? "" : " ") + a;
    if (auto fault = start())
      throw std::runtime_error("process plug-in '" + command_ + "': " + fault->message);
  }

  ~ProcessPolicy() override { stop(/*graceful=*/true); }

  std::string name() const override { return "process:" + command_; }
  PolicyInputs inputs() const override { return inputs_; }

  void reset(std::span<const int> env_ids) override {
    if (pid_ < 0) {
      // restart after a fault; a failure shows up as a fault on the next act()
      if (auto fault = start()) last_fault_ = fault->message;
      return;
    }
    Buffer msg;
    msg.u32(kOpReset);
    msg.u32(static_cast<std::uint32_t>(env_ids.size()));
    for (const int id : env_ids) msg.u32(static_cast<std::uint32_t>(id));
    std::uint32_t status = 0;
    if (auto fault = exchange(msg, [&]() -> std::optional<WireFault> {
          return read_exact(&status, 4);
        }))
      fail(*fault);
  }

  PolicyResult act(const Observation& obs, ActMode mode, RandomEngine*, ActionBatch* out) override {
    if (mode != ActMode::kMean)
      return {PolicyStatus::kError, "policy '" + name() + "': process plug-ins act by mean only"};
    if (pid_ < 0)
      return {PolicyStatus::kCrashed,
              "policy '" + name() + "': not running (" + last_fault_ + "); reset() restarts it"};
    try {
      obs.validate(inputs_.fields, inputs_.num_tokens);
    } catch (const std::runtime_error& e) {
      return {PolicyStatus::kError, "policy '" + name() + "': " + e.what()};
    }
    Buffer msg;
    msg.u32(kOpAct);
    msg.u32(static_cast<std::uint32_t>(obs.batch));
    for (int i = 0; i < kNumObsFields; ++i) {
      if (!(inputs_.fields & (1u << i))) continue;
      const FloatTensor& t = obs.field(static_cast<ObsField>(i));
      msg.u32(static_cast<std::uint32_t>(t.shape.size()));
      for (const std::int64_t d : t.shape) msg.u32(static_cast<std::uint32_t>(d));
      msg.bytes(t.data.data(), t.data.size() * sizeof(float));
    }
    std::uint32_t status = 0, batch = 0, dim = 0;
    std::string error;
    std::vector<float> actions;
    auto fault = exchange(msg, [&]() -> std::optional<WireFault> {
      if (auto f = read_exact(&status, 4)) return f;
      if (status != 0) {
        std::uint32_t len = 0;
        if (auto f = read_exact(&len, 4)) return f;
        if (len > 4096) return WireFault{PolicyStatus::kError, "error message too long"};
        error.resize(len);
        return read_exact(error.data(), len);
      }
      if (auto f = read_exact(&batch, 4)) return f;
      if (auto f = read_exact(&dim, 4)) return f;
      const std::uint64_t n = static_cast<std::uint64_t>(batch) * dim;
      if (n > (1u << 26)) return WireFault{PolicyStatus::kWrongShape, "reply of absurd size"};
      actions.resize(n);
      return read_exact(actions.data(), n * sizeof(float));
    });
    if (fault) return fail(*fault);
    if (status != 0)
      return {PolicyStatus::kError, "policy '" + name() + "': reported error: " + error};
    out->actions.shape = {static_cast<std::int64_t>(batch), static_cast<std::int64_t>(dim)};
    out->actions.data = std::move(actions);
    return check_actions(out->actions, obs.batch, kNumActions, name());
  }

 private:
  struct Buffer {
    std::vector<char> data;
    void u32(std::uint32_t v) { bytes(&v, 4); }  // the protocol is little-endian, as is x86/arm
    void bytes(const void* p, std::size_t n) {
      const char* c = static_cast<const char*>(p);
      data.insert(data.end(), c, c + n);
    }
  };

  // Spawns the child and reads its hello; returns a fault on failure.
  std::optional<WireFault> start() {
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
      return WireFault{PolicyStatus::kError, std::string("socketpair failed: ") + strerror(errno)};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, sv[1], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, sv[1], STDOUT_FILENO);
    std::vector<char*> args;
    for (auto& a : argv_) args.push_back(a.data());
    args.push_back(nullptr);
    pid_t pid = -1;
    const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(sv[1]);
    if (rc != 0) {
      close(sv[0]);
      return WireFault{PolicyStatus::kError, "cannot start '" + argv_[0] + "': " + strerror(rc)};
    }
    pid_ = pid;
    fd_ = sv[0];
    deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(options_.start_timeout_s));
    struct Hello {
      char magic[4];
      std::uint32_t protocol, spec, fields;
      std::int32_t num_tokens, action_dim;
    } hello{};
    static_assert(sizeof(Hello) == 24);
    if (auto f = read_exact(&hello, sizeof hello)) {
      fail(*f);
      return WireFault{f->status, "no hello message: " + f->message};
    }
    std::string bad;
    if (std::memcmp(hello.magic, "UPPL", 4) != 0) bad = "hello does not start with \"UPPL\"";
    else if (hello.protocol != kProtocolVersion)
      bad = "protocol version " + std::to_string(hello.protocol) + ", this build speaks " +
            std::to_string(kProtocolVersion);
    else if (hello.spec != kObservationSpecVersion)
      bad = "written for observation spec " + std::to_string(hello.spec) + ", this build provides " +
            std::to_string(kObservationSpecVersion);
    else if (hello.action_dim != kNumActions)
      bad = "action_dim " + std::to_string(hello.action_dim) + ", expected 23";
    else if (hello.fields & ~kAllObsFields)
      bad = "asks for unknown observation fields";
    if (!bad.empty()) {
      stop(false);
      return WireFault{PolicyStatus::kError, bad};
    }
    inputs_.fields = hello.fields;
    inputs_.num_tokens = hello.num_tokens > 0 ? hello.num_tokens : kNumTokens;
    return std::nullopt;
  }

  // Kills (or, graceful, asks to close) the child and reaps it; returns how it ended.
  std::string stop(bool graceful) {
    if (pid_ < 0) return "not running";
    if (graceful) {
      const std::uint32_t op = kOpClose;
      (void)send(fd_, &op, 4, MSG_NOSIGNAL | MSG_DONTWAIT);
    }
    close(fd_);
    fd_ = -1;
    int wstatus = 0;
    pid_t r = 0;
    // give a closing child a moment, then kill it
    for (int i = 0; i < (graceful ? 100 : 0) && r == 0; ++i) {
      r = waitpid(pid_, &wstatus, WNOHANG);
      if (r == 0) usleep(10000);
    }
    if (r == 0) {
      kill(pid_, SIGKILL);
      r = waitpid(pid_, &wstatus, 0);
    }
    pid_ = -1;
    return r > 0 ? describe_exit(wstatus) : "could not be reaped";
  }

  // Records a fault, ends the child and returns the result to report.
  PolicyResult fail(const WireFault& f) {
    std::string how;
    if (f.status == PolicyStatus::kCrashed) {
      // the pipe closed: the child is exiting; wait for it to say how
      int wstatus = 0;
      pid_t r = 0;
      for (int i = 0; i < 200 && r == 0; ++i) {
        r = waitpid(pid_, &wstatus, WNOHANG);
        if (r == 0) usleep(5000);
      }
      if (r > 0) {
        how = describe_exit(wstatus);
        close(fd_);
        fd_ = -1;
        pid_ = -1;
      }
    }
    if (pid_ >= 0) {
      const std::string ended = stop(false);
      if (how.empty()) how = ended;
    }
    last_fault_ = f.message + "; the process " + how;
    return {f.status, "policy '" + name() + "': " + last_fault_};
  }

  template <class ReadReply>
  std::optional<WireFault> exchange(const Buffer& msg, ReadReply read_reply) {
    deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(options_.act_timeout_s));
    if (auto f = write_all(msg.data.data(), msg.data.size())) return f;
    return read_reply();
  }

  int wait_ready(short events) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now());
    if (left.count() <= 0) return 0;
    pollfd p{fd_, events, 0};
    const int r = poll(&p, 1, static_cast<int>(left.count()));
    return r < 0 && errno == EINTR ? wait_ready(events) : r;
  }

  std::string timeout_message() const {
    return "no answer within " + std::to_string(options_.act_timeout_s).substr(0, 5) + " s (hang)";
  }

  std::optional<WireFault> write_all(const char* p, std::size_t n) {
    while (n > 0) {
      const int r = wait_ready(POLLOUT);
      if (r == 0) return WireFault{PolicyStatus::kTimeout, timeout_message()};
      const ssize_t w = send(fd_, p, n, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (w < 0) {
        if (errno == EAGAIN || errno == EINTR) continue;
        return WireFault{PolicyStatus::kCrashed, "its input closed (" + std::string(strerror(errno)) + ")"};
      }
      p += w;
      n -= static_cast<std::size_t>(w);
    }
    return std::nullopt;
  }

  std::optional<WireFault> read_exact(void* dst, std::size_t n) {
    char* p = static_cast<char*>(dst);
    while (n > 0) {
      const int r = wait_ready(POLLIN);
      if (r == 0) return WireFault{PolicyStatus::kTimeout, timeout_message()};
      const ssize_t got = recv(fd_, p, n, MSG_DONTWAIT);
      if (got == 0) return WireFault{PolicyStatus::kCrashed, "its output closed mid-message"};
      if (got < 0) {
        if (errno == EAGAIN || errno == EINTR) continue;
        return WireFault{PolicyStatus::kCrashed, "read failed (" + std::string(strerror(errno)) + ")"};
      }
      p += got;
      n -= static_cast<std::size_t>(got);
    }
    return std::nullopt;
  }

  std::vector<std::string> argv_;
  std::string command_;
  ProcessPolicyOptions options_;
  PolicyInputs inputs_;
  pid_t pid_ = -1;
  int fd_ = -1;
  Clock::time_point deadline_;
  std::string last_fault_;
};

}  // namespace

std::unique_ptr<Policy> open_process_policy(std::vector<std::string> argv,
                                            ProcessPolicyOptions options) {
  return std::make_unique<ProcessPolicy>(std::move(argv), options);
}

}  // namespace unipoint
