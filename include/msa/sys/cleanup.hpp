#pragma once
/// @file
/// What must not outlive an interrupted command: its temporary output files and its child
/// processes. The registry is read by a signal handler, so it holds fixed-size slots (no
/// allocation, async-signal-safe unlink and kill only).

#include <signal.h>
#include <sys/types.h>

#include <string>

namespace msa::sys {

/// Installs handlers for SIGINT, SIGTERM, SIGHUP, SIGPIPE and SIGQUIT that remove the registered
/// temporary files and kill the registered children, then end the process by the same signal (so
/// the caller's shell sees the usual status, 128 + signal). A signal ignored at start (nohup)
/// stays ignored. SIGXFSZ is ignored, so that a file-size limit is a write error (exit 4). Call
/// once, from main().
void install_cleanup_on_signals();

/// In a child between fork and exec: the dispositions from before install_cleanup_on_signals().
void restore_signal_dispositions();

/// Blocks the handled signals on this thread while a temporary file or a child is created and
/// registered, so that no signal can come between the two (the handler would miss it).
class BlockedSignals {
 public:
  BlockedSignals();
  ~BlockedSignals();
  BlockedSignals(const BlockedSignals&) = delete;
  BlockedSignals& operator=(const BlockedSignals&) = delete;
  void release() const;  ///< unblocks now (once)

 private:
  sigset_t previous_;
  mutable bool released_ = false;
};

/// In a child after fork: unblocks the handled signals (the mask is inherited across exec).
void unblock_signals_in_child();

/// Registers a temporary file to remove on a signal; returns a slot for unregister_temporary.
/// A directory (a staging directory that another program fills) is removed with its files.
/// Throws EnvironmentFailure when the path is too long or every slot is in use.
int register_temporary(const std::string& path);
void unregister_temporary(int slot);

/// Registers a child process to kill (SIGKILL) on a signal.
int register_child(pid_t pid);
void unregister_child(int slot);

}  // namespace msa::sys
