#pragma once
// Reading ground-acceleration records from files (see ../shared/ground-motions/README.md).
//
// PEER (NGA) AT2: free-text header lines, one of which holds
// "NPTS=  nnnn, DT=  .0100 SEC" (found by the regex
// NPTS\s*=\s*(\d+)\s*,\s*DT\s*=\s*([0-9.Ee+-]+), case-insensitive), then exactly NPTS
// whitespace-separated numbers (any count per line, Fortran E or F format), in g.
// Every '\r' is removed first (CR LF and CR CR LF files). The first value is at
// t = 0 unless AccelerationFileOptions::leading_zero (Chopra's convention, first
// value at t = dt).
//
// Plain files: one value per line (or several, read in order) with a sampling
// step given in the options, or two columns "t a" per line (times strictly
// increasing, at least kMinSampleStep apart, at most kMaxRecordTime). A file
// with a dt whose every line holds two values, the first increasing, is refused
// (a two-column file given a dt by mistake). Blank lines and lines starting with '#', '%' or '!' are skipped.
//
// Units: values are multiplied by g [m/s^2] when `in_g` and then by `scale`.
// Errors: InputError naming the file and the line (numbers from 1): a missing or
// bad NPTS/DT line, a non-numeric token, more values than NPTS (the line of the
// first extra value), fewer values than NPTS (truncated: the last line).
#include <memory>
#include <optional>
#include <string>

#include "lib/ground/ground_motion_tabulated_acceleration.hpp"
#include "lib/io/record_cache.hpp"

namespace abut::inline io {

// Admissible sampling steps [s] of a record (AT2 DT, a one-column file's dt, a
// table's dt) and the admissible times of a two-column file (samples at least
// kMinSampleStep apart): outside them the record is garbage (1e-300 squeezes it
// into nothing, 1e300 stretches its first sample over the analysis).
inline constexpr double kMinSampleStep = 1e-6;
inline constexpr double kMaxSampleStep = 10.0;
inline constexpr double kMaxRecordTime = 1e6;

struct AccelerationFileOptions {
  bool in_g = true;          // values are in g (AT2 always is); false: already m/s^2
  double g = 9.81;           // [m/s^2] per g (9.80665 standard gravity is the other common choice)
  double scale = 1.0;        // extra amplitude factor
  bool leading_zero = false; // prepend a zero at t = 0 (Chopra's convention)
  std::string name;          // motion name; default: the file name
};

// `cache` (optional) keeps the file's samples for the next read of the same file.
std::shared_ptr<TabulatedAcceleration> ReadAt2(const std::string& path, const AccelerationFileOptions& options = {},
                                               RecordCache* cache = nullptr);
// The samples of an AT2 file as written (in g), checked as ReadAt2 checks them.
RecordSamples ParseAt2File(const std::string& path);

struct PlainFileOptions : AccelerationFileOptions {
  // Sampling step [s] of a one-column file; std::nullopt: two columns "t a".
  std::optional<double> dt;
  PlainFileOptions() { in_g = false; }
};

std::shared_ptr<TabulatedAcceleration> ReadPlainMotion(const std::string& path, const PlainFileOptions& options);

}  // namespace abut::io
