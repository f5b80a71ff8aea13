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

// A numerical fault in a run (NaN or Inf in a field, a runaway blob count, an ill-conditioned
// boundary system): the run stops, keeps what it had and reports what, where (station plane, step,
// time) and what to try. Thrown by a station without the place (plane -1, step -1); the driver
// rethrows it located().
class NumericalFault : public std::runtime_error {
public:
  NumericalFault(std::string what, std::string suggestion, long plane = -1, long step = -1, double time = 0);
  const std::string& problem() const { return what_; }
  const std::string& suggestion() const { return suggestion_; }
  long plane() const { return plane_; }  // -1: the body (or not known)
  long step() const { return step_; }    // the step that failed (1 = the first), -1 not known
  double time() const { return time_; }  // s, the time of the state found faulty
  NumericalFault located(long plane, long step, double time) const {
    return NumericalFault(what_, suggestion_, plane, step, time);
  }

private:
  std::string what_, suggestion_;
  long plane_, step_;
  double time_;
};

}  // namespace ssfsrvm
