// Errors the program reports to the user, with the exit code each kind of failure gets.
#pragma once

#include <stdexcept>
#include <string>

namespace qs::app {

enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,   // anything unexpected
  kExitBadInput = 2,  // a malformed or invalid scenario, data file or option
  kExitDiverged = 3,  // the simulation blew up (NaN, particles escaping)
  kExitCheckFailed = 4,  // quicksand validate: a check missed its tolerance (the report says which)
};

// Bad input: names the file, the key (or line) and the value, and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The simulation diverged; the message says what diverged.
class DivergedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace qs::app
