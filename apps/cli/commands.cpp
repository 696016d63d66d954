#include <iostream>
#include <ostream>

#include "apps/cli/command.hpp"
#include "lib/core/errors.hpp"
#include "lib/core/interrupt.hpp"
#include "lib/core/logging.hpp"

namespace abut::cli {

// Each command is defined in apps/cli/<name>_command.cpp.
int RunExample(const Args&, std::ostream&, std::ostream&);
int RunSweep(const Args&, std::ostream&, std::ostream&);
int RunAccuracy(const Args&, std::ostream&, std::ostream&);
int RunRun(const Args&, std::ostream&, std::ostream&);
int RunLcp(const Args&, std::ostream&, std::ostream&);
int RunImpactCommand(const Args&, std::ostream&, std::ostream&);
int RunStudyCommand(const Args&, std::ostream&, std::ostream&);
int RunFragilityCommand(const Args&, std::ostream&, std::ostream&);
int RunDesignCommand(const Args&, std::ostream&, std::ostream&);
int RunIdaCommand(const Args&, std::ostream&, std::ostream&);
int RunSpectrumCommand(const Args&, std::ostream&, std::ostream&);

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"example", "the paper's two-building example: Table 1, all cases, plots, gap study", &RunExample},
      {"sweep", "gap study of a scene file: peaks per gap, no-contact gap vs code separation rules", &RunSweep},
      {"accuracy", "period elongation, amplitude decay, spectral radius of an integrator", &RunAccuracy},
      {"run", "run a scene file (JSON): summary.json with the peaks, history.csv", &RunRun},
      {"study", "a parameter study: every run of a study file (records x scales x gaps ...) into SQLite", &RunStudyCommand},
      {"ida", "incremental dynamic analysis by hunt and fill: each curve of a study up to its limit state", &RunIdaCommand},
      {"fragility", "a lognormal fragility fitted to a study's runs: median and beta of exceeding a limit", &RunFragilityCommand},
      {"design", "interface design over a study: the smallest gap (or law parameter) keeping a response below a limit", &RunDesignCommand},
      {"impact", "impact test of a normal law: restitution, contact time, peak force of two masses", &RunImpactCommand},
      {"spectrum", "elastic response spectrum of a record: Sa, Sv, Sd at 5 % (or any) damping, exact", &RunSpectrumCommand},
      {"lcp", "solve a linear complementarity problem from a file (Siconos .dat or plain)", &RunLcp},
  };
  return list;
}

namespace {
void PrintUsage(std::ostream& out) {
  out << "usage: abut [--log-level LEVEL] COMMAND [ARGS...]\n\ncommands:\n";
  for (const auto& c : commands()) out << "  " << c.name << std::string(12 - std::min<size_t>(11, std::string(c.name).size()), ' ') << c.summary << "\n";
  out << "\nUnits: kN, m, s, tonne. `abut COMMAND --help` describes a command.\n";
}
}  // namespace

int RunMain(const Args& args_in, std::ostream& out, std::ostream& err) {
  Args args = args_in;
  try {
    while (!args.empty() && args.front() == "--log-level") {
      if (args.size() < 2) throw InputError("<command line>", "--log-level", "", "a level after --log-level");
      SetLogLevel(args[1]);
      args.erase(args.begin(), args.begin() + 2);
    }
    if (args.empty() || args.front() == "--help" || args.front() == "-h") {
      PrintUsage(args.empty() ? err : out);
      return args.empty() ? 2 : 0;
    }
    for (const auto& c : commands())
      if (args.front() == c.name) return c.run(Args(args.begin() + 1, args.end()), out, err);
    err << "abut: unknown command '" << args.front() << "'\n";
    PrintUsage(err);
    return 2;
  } catch (const InputError& e) {
    err << "abut: error: " << e.what() << "\n";
    return 2;
  } catch (const NumericalError& e) {
    err << "abut: numerical failure: " << e.what() << "\n";
    return 1;
  } catch (const Interrupted& e) {
    err << "abut: " << e.what() << "\n";
    return 128 + e.signal();  // the shell's convention: 130 for SIGINT, 143 for SIGTERM
  } catch (const std::exception& e) {
    err << "abut: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace abut::cli
