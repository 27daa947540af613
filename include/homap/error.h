#pragma once
// Error types shared by every stage. The CLI maps InputError to exit code 2 and NumericalError to 3.
#include <stdexcept>
#include <string>

namespace homap {

/// Bad input: a file, array or argument that cannot be used. The message names the file (when there is one),
/// the element (vertex / face / edge / line) and what is wrong with it.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numerical failure on valid input (e.g. a factorization that fails). Maps to exit code 3.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace homap
