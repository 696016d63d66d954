#pragma once
// Reading a sub-command's arguments: a cursor over them that hands out the value
// after an option, and parsers for the values. Every bad value throws
// InputError("<command line>", option, value, expectation), so each message reads
//
//   <command line>: field '--dt' has value '-1'; expected a number > 0 [s]
//
// A number is the whole text read as a double (std::stod with nothing left over),
// finite, and inside its Range; an integer is the whole text read as a decimal int.
//
// Typical use (apps/cli/run_command.cpp):
//
//   for (Arguments a(args); a.Next();) {
//     if (a.current() == "--dt") dt = parsePositive(a.current(), a.Value(), "s");
//     ...
//   }
#include <limits>
#include <string>
#include <vector>

#include "apps/cli/command.hpp"

namespace abut::cli {

// The InputError source of everything read from the command line.
inline constexpr const char* kCommandLine = "<command line>";

// A cursor over a command's arguments, from args[first] on.
class Arguments {
 public:
  explicit Arguments(const Args& args, std::size_t first = 0) : args_(args), next_(first) {}

  // Moves to the next argument; false when there is none left.
  bool Next();
  // The argument the cursor is on (after a successful Next()).
  const std::string& current() const;
  // The argument after the current option, which the cursor then moves past.
  // Throws InputError(kCommandLine, option, "(missing)", "a value after OPTION") at the end.
  const std::string& Value();

 private:
  const Args& args_;
  std::size_t next_;  // index of the argument Next() moves to
  std::size_t current_ = static_cast<std::size_t>(-1);  // none before the first Next()
};

// The admissible values of a number: [min, max], either end open (excluded) or
// infinite (no bound).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  bool contains(double x) const;
  // "a number > 0", "a number in [0, 1]", "a number"; then " [unit]" if a unit is given.
  std::string expectation(const std::string& unit = "") const;
};

// (0, inf): steps, durations, ratios.
inline constexpr Range kPositive{.min = 0.0, .min_open = true};

// A number in `range`; `unit` (e.g. "s") is named in the expectation.
double parseNumber(const std::string& option, const std::string& text, const Range& range = {},
                   const std::string& unit = "");
// A number > 0.
double parsePositive(const std::string& option, const std::string& text, const std::string& unit = "");
// A decimal integer >= min.
int parseInteger(const std::string& option, const std::string& text, int min);
// A comma-separated list "X,X,..." of at least one number, each in `range`; a bad item
// is the value named in the error.
std::vector<double> parseNumberList(const std::string& option, const std::string& text, const Range& range = {},
                                    const std::string& unit = "");
// `text` if it is one of `choices` (expectation "one of a, b, c").
std::string parseChoice(const std::string& option, const std::string& text,
                               const std::vector<std::string>& choices);

}  // namespace abut::cli
