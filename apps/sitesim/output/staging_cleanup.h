#pragma once
// What a terminating signal (SIGTERM, SIGINT, SIGHUP) does while an output set
// is being written: remove its staging directory, then end the
// process as the signal would have. Async-signal-safe: the handler only uses
// raw system calls on paths prepared in advance.

#include <string>

namespace sitesim::cli::cleanup {

/// Installs the handlers (once; a signal that is ignored stays ignored) and
/// names the staging directory a signal removes ("" for nothing). The lock
/// file stays: the kernel releases the lock itself.
void arm(const std::string& staging);
/// Nothing to remove any more (the handlers then just end the process).
void disarm();
/// From now on a signal is remembered instead of acted on (a commit is in progress).
void hold();
/// Ends hold(): disarms, then ends the process with a signal that came meanwhile.
void release_hold();

/// Removes the directory tree at `path` without allocating (usable in a
/// signal handler); depth is bounded (sitesim's sets are two levels deep).
void remove_tree(const char* path);

}  // namespace sitesim::cli::cleanup
