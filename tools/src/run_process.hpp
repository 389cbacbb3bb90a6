// Running a program (the C++ compiler of `furuta verify`) without a shell: its arguments go
// to it as they are, so no character of a path or option is interpreted.
#pragma once

#include <string>
#include <vector>

namespace furuta {

/// Runs argv[0] (looked up in PATH when it has no '/') with the arguments argv[1…], standard
/// output and standard error into the file `log` (created or truncated), and waits for it.
/// Returns its exit status (128 + the signal number if a signal ended it).
/// @throws std::runtime_error naming the program when it cannot be started (not found, not
///         executable) or `log` cannot be opened.
int run_process(const std::vector<std::string>& argv, const std::string& log);

/// `word` quoted for a POSIX shell ('…', with ' written as '\''), for showing a command line
/// that a user can paste.
std::string shell_quote(const std::string& word);

/// The words of argv, each quoted by shell_quote, separated by spaces.
std::string shell_command(const std::vector<std::string>& argv);

}  // namespace furuta
