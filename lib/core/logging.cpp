#include "lib/core/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

#include "lib/core/errors.hpp"

namespace abut {

spdlog::logger& log() {
  static std::shared_ptr<spdlog::logger> logger = [] {
    auto l = spdlog::stderr_color_mt("abut");
    l->set_pattern("[%l] %v");
    l->set_level(spdlog::level::warn);
    return l;
  }();
  return *logger;
}

void SetLogLevel(const std::string& level) {
  const auto parsed = spdlog::level::from_str(level);
  if (parsed == spdlog::level::off && level != "off")
    throw InputError("<command line>", "--log-level", level, "one of trace, debug, info, warn, error, off");
  log().set_level(parsed);
}

}  // namespace abut
