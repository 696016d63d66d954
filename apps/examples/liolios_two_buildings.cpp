// The paper's example as a program: builds the scene of
// apps/models/liolios_two_buildings.cpp, runs the uncoupled case U0 and the
// coupled case C-H-0, and prints Table 1 next to the paper's with the influence
// coefficients c = (Qc - Qu)/Qu (apps/cli/table1.hpp). `abut example liolios`
// does this and much more (every case, convergence, plots, gap study).
//
// Sample run:  ./build/bin/liolios_two_buildings [dt [integrator]]
//   e.g.       ./build/bin/liolios_two_buildings 0.0005 newmark
#include <fmt/format.h>

#include <cstdlib>
#include <exception>
#include <iostream>

#include "apps/cli/table1.hpp"
#include "apps/models/liolios_two_buildings.hpp"
#include "lib/scene/scene_runner.hpp"

int main(int argc, char** argv) {
  using namespace abut;
  try {
    // 1. Settings: Houbolt at dt = 1 ms unless told otherwise.
    models::LioliosSettings settings;
    if (argc > 1) settings.dt = std::atof(argv[1]);
    if (argc > 2) settings.integrator = argv[2];

    // 2. The two scenes: each building alone without P-Delta (U0), and the two
    //    buildings pounding with friction, crushing and P-Delta at gap 0 (C-H-0).
    const Scene uncoupled = models::buildLioliosScene(models::lioliosCaseById("U0"), settings);
    const Scene coupled = models::buildLioliosScene(models::lioliosCaseById("C-H-0"), settings);

    // 3. Run them.
    const SceneResult u = RunScene(uncoupled);
    const SceneResult c = RunScene(coupled);

    // 4. Report: Table 1, paper and ours side by side.
    std::cout << fmt::format("Table 1 ({}, dt = {:g} ms): peak |Hx|, |Hy| [kN], |Mz| [kNm] of A and B\n\n",
                             settings.integrator, settings.dt * 1e3);
    std::cout << cli::formatTable1(models::kPaperUncoupled, cli::table1RowOf(u), models::kPaperCoupled,
                                   cli::table1RowOf(c));
    for (const auto& p : c.pairs)
      std::cout << fmt::format("pair {}: peak N = {:.1f} kN, {} impacts, {:.3f} s in contact\n", p.name, p.N.peak,
                               p.impacts, p.contact_time);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "liolios_two_buildings: " << e.what() << "\n";
    return 1;
  }
}
