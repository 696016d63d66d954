#pragma once
// Logging through spdlog. One process-wide logger named "abut"; the level is set
// from the command line (--log-level trace|debug|info|warn|error|off).
#include <spdlog/spdlog.h>

#include <string>

namespace abut {

// The library's logger (created on first use, writes to stderr).
spdlog::logger& log();

// Parses "trace", "debug", "info", "warn", "error", "off"; throws InputError otherwise.
void SetLogLevel(const std::string& level);

}  // namespace abut
