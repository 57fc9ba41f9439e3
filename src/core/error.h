// cohbench core — error types shared by every room.
//
// InvalidParameter: bad user input (scene key, CLI option, model Params). The message names the
// parameter, its value and the allowed range or form. The CLI maps it to exit code 2.
// NumericalFailure: a computation that could not be completed (non-finite force, root finder
// that did not bracket, ODE step size underflow). The CLI maps it to exit code 3.
#pragma once
#include <stdexcept>
#include <string>

namespace cohbench {

class InvalidParameter : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cohbench
