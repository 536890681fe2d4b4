#pragma once
/// @file Error.h
/// The project's exception types. Core throws these for bad input and I/O; each main catches
/// once and prints what(), which must tell the user what is wrong and what to do about it.
/// Expected outcomes of an algorithm (a case it cannot solve) are status values, not exceptions.
#include <stdexcept>
#include <string>

namespace fm {

/// Base of every FragMesh error.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The input (a study, a label map, options, a workspace) is unusable as given.
class InputError : public Error {
 public:
  using Error::Error;
};

/// Reading or writing a file failed.
class IoError : public Error {
 public:
  using Error::Error;
};

/// The caller asked a long computation to stop (the viewer, on a newer option change).
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

}  // namespace fm
