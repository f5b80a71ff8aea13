#pragma once
// Errors the program reports to users. Anything the user can fix (a file, a key, a value)
// is an InputError: the command line prints its one-line message and exits with code 2.
#include <stdexcept>
#include <string>

namespace ssfsrvm {

class InputError : public std::runtime_error {
public:
  // `where` names the place: a file, "file:line", a key, a mesh element.
  InputError(std::string where, std::string problem);
  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }

private:
  std::string where_;
  std::string problem_;
};

}  // namespace ssfsrvm
