#pragma once
// `abut study plot DIR --y COLUMN[,COLUMN...] --x AXIS [--out FILE.png]`: peaks of a
// study's results (DIR/study.sqlite) against one numeric axis, a panel per
// column, a line per combination of the other axes' values (failed runs left out),
// drawn by gnuplot (lib/io/gnuplot.hpp).
#include <iosfwd>

#include "apps/cli/command.hpp"
#include "lib/io/gnuplot.hpp"
#include "lib/io/study_database.hpp"

namespace abut::cli {

// The figure of `y` columns against axis `x` of the database's rows; InputError
// naming the option when a column is not in the table or `x` is not a numeric axis.
[[nodiscard]] Figure studyFigure(const StudyDatabase& db, const std::vector<std::string>& y, const std::string& x);

int RunStudyPlot(const Args& args, std::ostream& out, std::ostream& err);

}  // namespace abut::cli
