// `abut impact`: the impact test of a normal law: two free masses meeting through it
// (lib/studies/two_mass_impact.hpp), at a step halved until the restitution is converged.
//
// Sample runs:
//   abut impact --law '{"type": "kelvin_voigt", "k": 1e6, "e": 0.6, "m": 50}' --m1 100 --m2 100 --v0 1
//   abut impact --law '{"type": "kelvin_voigt", "k": 1e6, "e": 0.6, "m": 50, "tension": true}' --m1 100 --m2 100 --v0 1
//   abut impact --law '{"type": "hertz", "kh": 2.5e7, "d_max": 0.01, "segments": 200}' --m1 100 --m2 100 --v0 1 --json
//
// Exit codes: 0 success, 1 numerical failure (not converged), 2 bad input.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <utility>

#include "apps/cli/arguments.hpp"
#include "apps/cli/command.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/law_spec.hpp"
#include "lib/studies/two_mass_impact.hpp"

namespace abut::cli {

namespace {

void PrintImpactHelp(std::ostream& out) {
  out << "usage: abut impact --law JSON --m1 M --m2 M --v0 V [--tolerance TOL] [--json]\n\n"
         "The impact test of a normal law: mass m1 [t] moving at v0 [m/s] towards mass m2 [t] at rest,\n"
         "touching at t = 0, the two free otherwise; integrated by abut's transient analysis (Newmark\n"
         "average acceleration, events located) at dt0 = t_c/200 (t_c = pi sqrt(m_r / k0), k0 the law's\n"
         "initial stiffness, m_r = m1 m2 / (m1 + m2)), dt0/2, ... until two successive runs' restitution,\n"
         "contact time and peak force differ by less than TOL relative (default 1e-4). Prints (with --json: one JSON object)\n"
         "restitution e = (v2' - v1') / v0, contact_time [s] (while the force is > 0; for a law allowing\n"
         "tension, e.g. kelvin_voigt with \"tension\": true, while the penetration is > 0), peak_force [kN],\n"
         "max_penetration [m], energy_lost [kJ] (kinetic energy before minus after), dt [s] of the\n"
         "finest run and estimated_error = |e(dt) - e(2 dt)|.\n\n"
         "  --law JSON       a normal law as a scene file's \"normal_law\" writes it, e.g.\n"
         "                   '{\"type\": \"kelvin_voigt\", \"k\": 1e6, \"c\": 500}'; laws: "
      << materials::NormalLawRegistry::instance().list() << "\n"
      << "  --m1 M, --m2 M   the masses [t], > 0\n"
         "  --v0 V           the approach speed [m/s], > 0\n"
         "  --tolerance TOL  relative change of e that stops the halving, in (0, 1) (default 1e-4)\n"
         "  --json           print the result as JSON\n\n"
         "Exit codes: 0 success, 1 numerical failure (not converged), 2 bad input. Units: kN, m, s, t.\n";
}

}  // namespace

int RunImpactCommand(const Args& args, std::ostream& out, std::ostream& /*err*/) {
  std::optional<std::string> law_text;
  std::optional<double> m1, m2, v0;
  ImpactOptions options;
  bool as_json = false;
  for (Arguments cursor(args); cursor.Next();) {
    const std::string& a = cursor.current();
    if (a == "--help" || a == "-h") {
      PrintImpactHelp(out);
      return 0;
    } else if (a == "--law") {
      law_text = cursor.Value();
    } else if (a == "--m1") {
      m1 = parsePositive(a, cursor.Value(), "t");
    } else if (a == "--m2") {
      m2 = parsePositive(a, cursor.Value(), "t");
    } else if (a == "--v0") {
      v0 = parsePositive(a, cursor.Value(), "m/s");
    } else if (a == "--tolerance") {
      options.tolerance = parseNumber(a, cursor.Value(), {.min = 0.0, .max = 1.0, .min_open = true, .max_open = true});
    } else if (a == "--json") {
      as_json = true;
    } else {
      throw InputError(kCommandLine, "argument", a, "--law, --m1, --m2, --v0, --tolerance, --json or --help");
    }
  }
  if (!law_text) throw InputError(kCommandLine, "--law", "(missing)", "a normal law: --law JSON");
  const std::pair<const char*, const std::optional<double>*> required[] = {{"--m1", &m1}, {"--m2", &m2}, {"--v0", &v0}};
  for (const auto& [name, value] : required)
    if (!*value) throw InputError(kCommandLine, name, "(missing)", fmt::format("a value > 0: {} X", name));

  nlohmann::json spec;
  try {
    spec = nlohmann::json::parse(*law_text);
  } catch (const nlohmann::json::parse_error&) {
    throw InputError(kCommandLine, "--law", *law_text, "a JSON object {\"type\": <law name>, <parameters>...}");
  }
  const auto law = createLawFromSpec(materials::NormalLawRegistry::instance(), spec, kCommandLine, "--law/");
  if (!(law->piecewise().numKinks() > 0 && law->piecewise().slope(0) > 0.0))
    throw InputError(kCommandLine, "--law", *law_text, "a law whose first segment has a stiffness > 0");

  const ImpactResult r = RunImpact(*law, *m1, *m2, *v0, options);
  if (!r.converged)
    throw NumericalError(fmt::format("the restitution did not converge to --tolerance {:g} within {} halvings "
                                     "(dts {:g} s): last change {:.3e}",
                                     options.tolerance, options.max_halvings, fmt::join(r.dts, ", "),
                                     r.estimated_error));
  if (as_json) {
    out << nlohmann::json{{"restitution", r.restitution},   {"contact_time", r.contact_time},
                          {"peak_force", r.peak_force},     {"max_penetration", r.max_penetration},
                          {"energy_lost", r.energy_lost},   {"dt", r.dt},
                          {"estimated_error", r.estimated_error}}
               .dump(2)
        << "\n";
    return 0;
  }
  out << fmt::format("impact of {} t at {:g} m/s on {} t at rest through law '{}' (reduced mass {:g} t)\n", *m1, *v0,
                     *m2, law->name(), reducedMass(*m1, *m2));
  out << fmt::format("  restitution      {:.6f}   (estimated error {:.2e}, dt = {:.3e} s after {} runs)\n",
                     r.restitution, r.estimated_error, r.dt, r.dts.size());
  out << fmt::format("  contact time     {:.6e} s\n", r.contact_time);
  out << fmt::format("  peak force       {:.6e} kN\n", r.peak_force);
  out << fmt::format("  max penetration  {:.6e} m\n", r.max_penetration);
  out << fmt::format("  energy lost      {:.6e} kJ of {:.6e} kJ\n", r.energy_lost, 0.5 * *m1 * *v0 * *v0);
  out << fmt::format("  velocities after v1' = {:.6f} m/s, v2' = {:.6f} m/s\n", r.v1_after, r.v2_after);
  return 0;
}

}  // namespace abut::cli
