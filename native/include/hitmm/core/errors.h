// Typed errors thrown by every public entry point of hitmm.
// InvalidArgument: a caller passed a value outside what is allowed (bindings: ValueError).
// FormatError: a file's content is malformed (bindings: ValueError); the message names the file.
// IoError: a file cannot be opened, read or written (bindings: RuntimeError).
// Cancelled: a progress callback asked to stop (bindings: hitmm.Cancelled, a RuntimeError).
// CommunicationError: a distributed training peer died, timed out or could not be reached.
#pragma once
#include <stdexcept>
#include <string>

namespace hitmm {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct InvalidArgument : Error {
  using Error::Error;
};
struct FormatError : Error {
  using Error::Error;
};
struct IoError : Error {
  using Error::Error;
};
struct Cancelled : Error {
  using Error::Error;
};
struct CommunicationError : Error {
  using Error::Error;
};

}  // namespace hitmm
