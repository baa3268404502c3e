#pragma once
/// @file
/// What must not outlive an interrupted command: its temporary output files and its child
/// processes. The registry is read by a signal handler, so it holds fixed-size slots (no
/// allocation, async-signal-safe unlink and kill only).

#include <sys/types.h>
#include <string>

namespace msa::sys {

/// Installs handlers for SIGINT, SIGTERM, SIGHUP and SIGPIPE that remove the registered temporary
/// files and kill the registered children, then end the process by the same signal (so the
/// caller's shell sees the usual status, 128 + signal). Call once, from main().
void install_cleanup_on_signals();

/// Registers a temporary file to remove on a signal; returns a slot for unregister_temporary.
/// Throws EnvironmentFailure when the path is too long or every slot is in use.
int register_temporary(const std::string& path);
void unregister_temporary(int slot);

/// Registers a child process to kill (SIGKILL) on a signal.
int register_child(pid_t pid);
void unregister_child(int slot);

}  // namespace msa::sys
