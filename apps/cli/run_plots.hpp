#pragma once
// The plots `abut run` adds to its output folder when it records a history and
// gnuplot is present (lib/io/gnuplot.hpp): roof-histories.png (Ux, Uy of every
// structure's roof against time, a row of panels per structure) and, for a coupled
// run, pair-forces.png (the normal force N of the pairs against time, the pairs
// with the largest peaks first, at most kMaxPairPanels panels).
#include "lib/io/gnuplot.hpp"
#include "lib/scene/scene_runner.hpp"

namespace abut::cli {

inline constexpr std::size_t kMaxStructureRows = 6;
inline constexpr std::size_t kMaxPairPanels = 8;

// Roof displacements [mm] of the first kMaxStructureRows structures. Needs result.history.
[[nodiscard]] Figure roofHistoryFigure(const SceneResult& result);
// Normal forces of the pairs with the largest peaks; std::nullopt when no pair closed
// (or the run is uncoupled). Needs result.history.
[[nodiscard]] std::optional<Figure> pairForceFigure(const SceneResult& result);

}  // namespace abut::cli
