#pragma once
// Temporary files that rigscope writes beside an output before renaming them into place. Their
// names are recognisable and hold the writer's process id ("out.json.rigscope-tmp-1234-Ab3xYz"),
// so that none outlives its writer: each is removed on every error path by its writer, on
// SIGINT, SIGTERM and SIGHUP by the handler installed here, and, when a writer was killed
// outright (SIGKILL, a power cut), by the next rigscope write to the same output once that
// process is gone.

#include <string>

namespace app {

// The marker between an output's file name and the writer's process id in a temporary name.
inline constexpr const char* kTempMarker = ".rigscope-tmp-";

// The folder part of `path` ("." for a bare name, "/" for a file in the root): where its
// temporary files go and whose entry a rename changes.
std::string folder_of(const std::string& path);

// Installs the handlers for SIGINT, SIGTERM and SIGHUP (remove every live temporary file, print
// "rigscope: interrupted (SIG...)" on stderr, then die of the same signal, so the shell sees it)
// and ignores SIGXFSZ and SIGPIPE, so that a file size limit or a closed pipe is a failed write
// with a reason instead of a killed process. Call once, early in main.
void install_temp_file_cleanup();

// Creates a new, empty temporary file beside `path` (same folder, so a rename can replace it),
// opened for writing, and registers it for removal on a signal. Returns the descriptor and sets
// `*temp_path`, or returns -1 and sets `*error` to a sentence naming `path`.
int create_temp_beside(const std::string& path, std::string* temp_path, std::string* error);

// Unregisters a temporary file created by create_temp_beside: after it was renamed into place,
// or after the caller removed it (remove_temp does both).
void forget_temp(const std::string& temp_path);

// Removes a temporary file and unregisters it.
void remove_temp(const std::string& temp_path);

// Removes the temporary files beside `path` that writers who are no longer running left behind
// (their process id names no live process). Others' live files and unrelated files are kept.
// Returns how many were removed.
int remove_stale_temps(const std::string& path);

}  // namespace app
