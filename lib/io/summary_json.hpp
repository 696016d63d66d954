#pragma once
// The summary of one scene run as JSON (what `abut run` writes to summary.json):
//
//   {"scene": name, "integrator": name, "dt": s, "coupled": bool,
//    "units": {"force": "kN", "length": "m", "time": "s", "moment": "kNm", "rotation": "rad"},
//    "structures": {name: {"Hx": E, "Hy": E, "Mz": E, "Ux": E, "Uy": E, "Rz": E,
//                          "periods": [s...], "centre": [x, y, z], "mass": t}},
//    "pairs": {name: {"gap": m, "N": E, "T": E, "penetration": E, "impacts": n, "contact_time": s,
//                     "impulse": kN s, "fracture_time": s or null}},
//    "ground_motions": [{"name", "file" (a record file), "direction": [dx, dy, dz], "pga": m/s^2 (null
//                        for an analytic motion), "scaling" (scaled only): {"target": {"measure": "pga"
//                        or "sa", "value": m/s^2, "period": s, "damping", "structure" and "mode" when the
//                        period is a structure's}, "factor", "unscaled", "achieved"}}],
//    "statistics": {"steps", "substeps", "trial_steps", "lcp_solves", "lcp_iterations",
//                   "lcp_fallback": {"rescued_by": {"lemke": n, "murty": n, "bpp": n, "enum": n},
//                                    "rescued": n, "step_splits": n},
//                   "factorizations"},
//    "cpu_seconds": s}
//
// with E = {"peak": max |q|, "time": when, "max": max q, "min": min q}. Hx, Hy
// [kN] and Mz [kNm, about the structure's reference point] are the base forces
// (K u, including K_G with P-Delta), Ux, Uy [m], Rz [rad] the roof displacements
// relative to the ground; N, T [kN] the pair forces (T along the first tangent,
// on b), penetration [m] = approach - gap. "pairs" is empty for an uncoupled run.
// "lcp_fallback" says how often the LCP fallback chain was needed
// (contact/lcp_fallback_chain.hpp, lib/transient_analysis.hpp): LCP solves a
// fallback method rescued after the configured solver failed (trial steps of
// event location included), and step halvings after an LCP no method solved.
// Non-finite numbers are written as null.
#include <nlohmann/json.hpp>

#include "lib/scene/scene_runner.hpp"

namespace abut::inline io {

nlohmann::json envelopeJson(const Envelope& envelope);
nlohmann::json summaryJson(const SceneResult& result);
// One entry of "ground_motions" (above).
nlohmann::json groundMotionJson(const GroundMotionResult& motion);

}  // namespace abut::io
